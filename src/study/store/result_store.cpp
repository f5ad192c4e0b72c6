#include "study/store/result_store.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "base/atomic_file.hpp"
#include "study/build_info.hpp"
#include "study/code_fingerprint.hpp"
#include "study/store/unit_result.hpp"

namespace vaup::study {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& what, const fs::path& path, int error) {
  throw std::runtime_error(
      fmt::format("cannot {} {}: {}", what, path.string(), std::strerror(error)));
}

// The writer of a temporary of the store (a unit file's: "<key>.json.tmp.…"), or nullopt.
std::optional<base::TempOwner> temporary_owner(const std::string& name) {
  if (name.find(".json.tmp.") == std::string::npos) return std::nullopt;
  return base::temp_owner(name);
}

}  // namespace

namespace {

// `path` read as `unit`'s result (ResultStore::load's rules); its JSON kept in `file` if given.
ResultStore::Loaded load_file(const fs::path& path, const Unit& unit,
                              nlohmann::json* file = nullptr) {
  using Loaded = ResultStore::Loaded;
  std::ifstream in(path);
  // Missing is not a problem; unreadable is, with the OS's reason.
  if (!in)
    return errno == ENOENT ? Loaded{}
                           : Loaded{std::nullopt, fmt::format("{}: cannot be read: {}",
                                                              path.string(), std::strerror(errno))};
  std::stringstream text;
  text << in.rdbuf();
  try {
    auto j = nlohmann::json::parse(text.str());
    auto result = from_json(j, unit);
    // A unit of this very code must hold the aggregates this code makes of its trials (one of
    // other code is sampled instead: study/store/staleness.hpp).
    if (result.code_fingerprint == code_fingerprint() && !aggregates_agree(result))
      return {std::nullopt, path.string() +
                                ": inconsistent: its tallies, mean or std are not those of its "
                                "stored trials"};
    if (file) *file = std::move(j);
    return {std::move(result), ""};
  } catch (const nlohmann::json::parse_error&) {
    return {std::nullopt, path.string() + ": corrupt (not valid JSON)"};
  } catch (const std::exception& e) {
    return {std::nullopt, path.string() + ": " + e.what()};
  }
}

}  // namespace

ResultStore::Loaded ResultStore::load(const Unit& unit) const {
  return load_file(path_of(unit), unit);
}

std::optional<ResultStore::Twin> ResultStore::load_twin(
    const Unit& unit, const std::function<bool(const UnitResult&)>& usable) const {
  if (!unit.has_twins()) return std::nullopt;
  // The unit's path is section/study/action set/agent/level/file: a twin's differs in the
  // first part only.
  const fs::path own = unit.relative_path();
  const fs::path rest = own.lexically_relative(*own.begin());
  std::error_code ec;
  std::vector<fs::path> candidates;
  for (const auto& entry : fs::directory_iterator(root_, ec))
    if (entry.path().filename() != *own.begin() && fs::is_regular_file(entry.path() / rest, ec))
      candidates.push_back(entry.path() / rest);
  std::sort(candidates.begin(), candidates.end());
  for (const auto& path : candidates) {
    Twin twin{path, {}, {}};
    if (auto loaded = load_file(path, unit, &twin.file); loaded.result && usable(*loaded.result)) {
      twin.result = std::move(*loaded.result);
      return twin;
    }
  }
  return std::nullopt;
}

void ResultStore::save_copy(const Unit& unit, const Twin& twin) const {
  auto j = twin.file;
  j["unit"]["section"] = unit.section;
  // Its "build" stays the one that computed the trials.
  j["copied_from"] = twin.result.copied_from.empty()
                         ? fs::relative(twin.path, root_).generic_string()
                         : twin.result.copied_from;  // a copy's copy names the computed file
  base::write_file_atomically(path_of(unit), j.dump() + "\n", base::Dirs::Create);
}

void ResultStore::save(const Unit& unit, const UnitResult& result) const {
  auto j = to_json(unit, result);
  // Which build wrote it (build_info.hpp); not read back, so files without it load the same.
  j["build"] = this_build();
  base::write_file_atomically(path_of(unit), j.dump() + "\n", base::Dirs::Create);
}

void ResultStore::restamp(const Unit& unit, std::string_view code_fingerprint) const {
  const fs::path path = path_of(unit);
  std::ifstream in(path);
  if (!in) fail("read", path, errno);
  auto j = nlohmann::json::parse(in);
  // The result as it is stored (so its bytes stay), with the fingerprints it lacked.
  const auto r = from_json(j, unit);
  nlohmann::json fingerprints = nlohmann::json::array();
  for (std::size_t t = 0; t < r.curves.size(); ++t)
    fingerprints.push_back(trial_fingerprint(r.final[t], r.curves[t]));
  j["trial_fingerprints"] = fingerprints;
  j["code_fingerprint"] = code_fingerprint;
  // "build" stays that of the build that computed the trials (this one only re-checked them).
  base::write_file_atomically(path, j.dump() + "\n", base::Dirs::Create);
}

std::vector<fs::path> ResultStore::strays(const std::set<fs::path>& known) const {
  std::vector<fs::path> out;
  if (!fs::exists(root_)) return out;
  std::error_code ec;
  for (const auto& entry : fs::recursive_directory_iterator(root_)) {
    // A link is no result of this store's, and its path is its own (not its target's).
    if (entry.symlink_status(ec).type() != fs::file_type::regular) continue;
    const auto rel = entry.path().lexically_relative(root_);
    // The store's own files (its lock, the staleness record) are not results.
    if (rel.parent_path().empty() && rel.filename().string().starts_with(".vaup-")) continue;
    if (!known.count(rel)) out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

int ResultStore::remove_temporaries() const {
  int removed = 0;
  if (!fs::exists(root_)) return 0;
  std::vector<fs::path> doomed;
  std::error_code ec;
  for (const auto& entry : fs::recursive_directory_iterator(root_)) {
    // Only a temporary file itself: never a link, whatever it is named.
    if (entry.symlink_status(ec).type() != fs::file_type::regular) continue;
    const auto name = entry.path().filename().string();
    if (const auto owner = temporary_owner(name);
        owner && base::temp_owner_gone(entry.path(), *owner))
      doomed.push_back(entry.path());
  }
  for (const auto& p : doomed) removed += fs::remove(p, ec) ? 1 : 0;
  return removed;
}

int ResultStore::remove_temporaries_of(const Unit& unit) const {
  const fs::path path = path_of(unit);
  const std::string prefix = path.filename().string() + ".tmp.";
  std::error_code ec;
  std::vector<fs::path> doomed;
  for (const auto& entry : fs::directory_iterator(path.parent_path(), ec)) {
    const auto name = entry.path().filename().string();
    // The unit is this shard's alone: a temporary of it is a leftover unless its writer is a
    // live process here (another shard given the same unit twice).
    if (name.starts_with(prefix) && entry.symlink_status(ec).type() == fs::file_type::regular &&
        !base::alive_here(*temporary_owner(name)))
      doomed.push_back(entry.path());
  }
  int removed = 0;
  for (const auto& p : doomed) removed += fs::remove(p, ec) ? 1 : 0;
  return removed;
}

}  // namespace vaup::study
