#include "study/build_info.hpp"

#include <fmt/core.h>

namespace vaup::study {

std::string commit_text(const BuildInfo& build) {
  if (build.git_commit.empty()) return "unknown";
  return build.git_commit + (build.git_dirty ? "-dirty" : "");
}

std::string version_text(const BuildInfo& build) {
  if (build.git_commit.empty())
    return fmt::format("vaup {}\nbuilt outside a git work tree: no commit recorded", build.version);
  return fmt::format("vaup {}\ngit commit {}{}", build.version, build.git_commit,
                     build.git_dirty ? " with uncommitted changes to tracked files (dirty)" : "");
}

void to_json(nlohmann::json& j, const BuildInfo& b) {
  j = nlohmann::json{
      {"version", b.version},
      {"git_commit", b.git_commit.empty() ? nlohmann::json() : nlohmann::json(b.git_commit)},
      {"git_dirty", b.git_dirty}};
}

void from_json(const nlohmann::json& j, BuildInfo& b) {
  b.version = j.at("version").get<std::string>();
  const auto& commit = j.at("git_commit");
  b.git_commit = commit.is_null() ? std::string() : commit.get<std::string>();
  b.git_dirty = j.at("git_dirty").get<bool>();
}

}  // namespace vaup::study
