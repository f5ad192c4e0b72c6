#pragma once

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "study/unit.hpp"
#include "study/unit_result.hpp"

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
  void save(const Unit& unit, const UnitResult& result) const;

  // Files under the root other than the `known` result paths (relative to the root): results
  // of older configs or engines, and temporary files left by a killed run.
  std::vector<std::filesystem::path> strays(const std::set<std::filesystem::path>& known) const;
  // Removes leftover temporary files; returns how many.
  int remove_temporaries() const;
  // Removes the leftover temporary files of one unit only: what a process sharing the store
  // with others (a shard of an array) may do without deleting their files in flight.
  int remove_temporaries_of(const Unit& unit) const;

 private:
  std::filesystem::path root_;
};

// Writes `text` to `path` through a temporary file in the same directory and a rename. The
// temporary's name holds the host and the process id, so processes on several machines sharing
// a store never write the same temporary.
void write_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace vaup::study
