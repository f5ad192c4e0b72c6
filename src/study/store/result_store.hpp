#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "study/config/unit.hpp"
#include "study/store/unit_result.hpp"

namespace vaup::study {

// Unit results as JSON files under one directory (default report/data/units/). Files are written
// to a temporary name and renamed, so an interrupted run never leaves a half-written result.
class ResultStore {
 public:
  explicit ResultStore(std::filesystem::path root) : root_(std::move(root)) {}

  const std::filesystem::path& root() const { return root_; }
  std::filesystem::path path_of(const Unit& unit) const { return root_ / unit.relative_path(); }

  struct Loaded {
    std::optional<UnitResult> result;
    std::string problem;  // why a file that exists could not be used (empty if none)
  };
  Loaded load(const Unit& unit) const;
  // A unit's twin: the same unit (the same key, so the same trials: Unit::has_twins) stored
  // under another section. A unit's key holds everything its results depend on and not its
  // section, so two sections that ask for the same computation (verify's V.text-noop and
  // text_vs_code's T.text.noop) share it.
  struct Twin {
    std::filesystem::path path;  // the twin's file
    UnitResult result;
    nlohmann::json file;  // as read, for save_copy
  };
  // The first twin of `unit` (sections in name order) whose file loads as `unit`'s and that
  // `usable` accepts; nullopt if none, or if the unit has no twins. A twin that cannot be used
  // is its own section's problem, not this unit's.
  std::optional<Twin> load_twin(const Unit& unit,
                                const std::function<bool(const UnitResult&)>& usable) const;
  // Writes `twin`'s file as `unit`'s own (atomically): its bytes but for the section, which is
  // `unit`'s, and "copied_from", which names the file computed (the twin's, or its source).
  void save_copy(const Unit& unit, const Twin& twin) const;
  void save(const Unit& unit, const UnitResult& result) const;
  // Rewrites a stored unit (atomically) with `code_fingerprint` and its trial fingerprints, its
  // results' bytes unchanged: what a sample that reproduced the unit's first trial does.
  void restamp(const Unit& unit, std::string_view code_fingerprint) const;

  // Files under the root other than the `known` result paths (relative to the root): results
  // of older configs or engines, and temporary files left by a killed run.
  std::vector<std::filesystem::path> strays(const std::set<std::filesystem::path>& known) const;
  // Removes leftover temporary files whose writer is gone: written on this host by a process
  // that is no longer alive, or on another host more than a day ago. A live writer's are kept.
  // Returns how many it removed.
  int remove_temporaries() const;
  // Removes the temporaries of one unit only, but for those of a live process on this host:
  // what a shard of an array does with the units it alone computes (another host's temporary
  // of such a unit is a killed attempt's).
  int remove_temporaries_of(const Unit& unit) const;

 private:
  std::filesystem::path root_;
};

}  // namespace vaup::study
