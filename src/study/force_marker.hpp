#pragma once

#include <filesystem>
#include <string>

#include "study/result_store.hpp"

namespace vaup::study {

// A forced run (`vaup run --force`) in progress on a store, for one selection of work (its
// configs, --only and --section): a file .vaup-force-<hash> in the store's root holding when the
// forced run first started. A forced run recomputes only the units and tables finished before
// that start, so one that was interrupted resumes when run again instead of starting over;
// the marker goes when a forced run of the selection completes.
class ForceMarker {
 public:
  // Reads the marker of `selection`, or writes one started now. Throws std::runtime_error
  // naming the file and the OS's reason when it cannot be written.
  ForceMarker(const ResultStore& store, const std::string& selection);

  // ISO 8601, UTC, as a unit's finished_at: what finished after it was redone by this force.
  const std::string& since() const { return since_; }
  // Whether the file was written after the forced run started (an ablation table's, which has
  // no finished_at): whole seconds, as since().
  bool redone(const std::filesystem::path& file) const;
  // The forced run completed: the marker goes.
  void complete() const;
  const std::filesystem::path& path() const { return path_; }
  // Whether the marker was there: this run resumes an interrupted forced run.
  bool resumed() const { return resumed_; }

 private:
  std::filesystem::path path_;
  std::string since_;
  bool resumed_ = false;
};

}  // namespace vaup::study
