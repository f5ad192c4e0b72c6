#pragma once

#include <filesystem>
#include <map>
#include <vector>

#include "study/config/unit.hpp"
#include "study/store/result_store.hpp"

namespace vaup::study {

// The stored results of a list of units, each file read once and the files read on all cores:
// what the dataset and a run's check that its suites are complete read, instead of a file read
// per question (a unit file is parsed whole, trial curves and all, which is most of the time of
// writing a dataset). Each result is held without its trial curves, which the dataset does not
// take (the store keeps them).
class StoreSnapshot {
 public:
  // Read on `jobs` threads (0: all cores). `store` must outlive the snapshot.
  StoreSnapshot(const ResultStore& store, const std::vector<Unit>& units, int jobs = 0);
  StoreSnapshot(ResultStore&&, const std::vector<Unit>&, int = 0) = delete;

  const ResultStore& store() const { return *store_; }
  // Whether the unit whose file is `relative_path` (in the store) is one of the snapshot's.
  bool holds(const std::filesystem::path& relative_path) const {
    return loaded_.count(relative_path) > 0;
  }
  // What ResultStore::load said of the unit's file, curves dropped. Throws std::logic_error for
  // a unit that was not in the list.
  const ResultStore::Loaded& at(const Unit& unit) const;
  // The unit's result; throws std::runtime_error naming the unit, the store and why there is
  // none ("missing", or the file's problem) for a unit without one.
  const UnitResult& result(const Unit& unit) const;

 private:
  const ResultStore* store_;
  std::map<std::filesystem::path, ResultStore::Loaded> loaded_;  // by path in the store
};

}  // namespace vaup::study
