#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace vaup::study {

// Which build of vaup this is, fixed when it was built (build_info.cmake writes it before every
// build and rewrites it only when it changes): the CMake project VERSION, the git commit of the
// source tree and whether tracked files differed from it. Stored in every unit file and in
// provenance.json to say which code wrote them; never part of a unit's key, identity or the code
// fingerprint, so a commit leaves the stored units current.
struct BuildInfo {
  std::string version;
  std::string git_commit;  // 12 hex digits; empty when built outside a git work tree
  bool git_dirty = false;  // tracked files differed from git_commit
  friend bool operator==(const BuildInfo&, const BuildInfo&) = default;
};

const BuildInfo& this_build();

// "abc123def456", "abc123def456-dirty", or "unknown" when built outside git.
std::string commit_text(const BuildInfo& build);
// What `vaup --version` prints: "vaup 0.1.0\ngit commit abc123def456 (...)\n".
std::string version_text(const BuildInfo& build);

// {"version": "0.1.0", "git_commit": "abc123def456" or null, "git_dirty": false}
void to_json(nlohmann::json& j, const BuildInfo& b);
// Throws nlohmann::json::exception for a document not of that shape.
void from_json(const nlohmann::json& j, BuildInfo& b);

}  // namespace vaup::study
