#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "study/store/result_store.hpp"

namespace vaup::study {

// A forced run (`vaup run --force`) in progress on a store: the file .vaup-force in the store's
// root, holding the selection of work it forces (its configs, --set overrides, --only and
// --section; selection_text) and when it first started, to the nanosecond. A forced run
// recomputes only the units and tables finished before that start, so one that was interrupted
// resumes when run again with the same selection instead of starting over; the marker goes
// when the forced run completes. A store has one marker: a forced run of another selection
// replaces it (the interrupted one is then not resumed), and readers of another selection
// (`vaup status`, the dry run) ignore it.
class ForceMarker {
 public:
  // The selection as markers hold it: "config=<file>;...;set=<key=json>;...;only=<kind>;
  // section=<id>", from the config files read (their canonical paths), the overrides as
  // provenance records them.
  static std::string selection_text(const std::vector<std::string>& configs,
                                    const std::vector<std::string>& overrides,
                                    const std::string& only, const std::string& section);

  // The store's marker, if there is one that reads; nothing is written.
  static std::optional<ForceMarker> read(const ResultStore& store);

  // A forced run of `selection` begins: the store's marker of the same selection is resumed;
  // else a marker started now is written, replacing one of another selection (replaced() then
  // names it). Throws std::runtime_error naming the file and the OS's reason when it cannot be
  // written.
  static ForceMarker begin(const ResultStore& store, const std::string& selection);

  const std::string& selection() const { return selection_; }
  // ISO 8601, UTC, whole seconds (as a unit's finished_at): when the forced run started.
  const std::string& since() const { return since_; }
  // Whether this forced run already redid a stored file: written after the marker's start, to
  // the file time's resolution (nanoseconds), and, for a unit, with a finished_at no earlier
  // than since() (a store copied without its file times keeps none). A file written within the
  // same clock tick as the start counts as not redone (it is redone again: never one finished
  // before the start kept).
  bool redone(const std::filesystem::path& file, const std::string& finished_at = "") const;
  // The forced run completed: the marker goes.
  void complete() const;
  const std::filesystem::path& path() const { return path_; }
  // Whether the marker was there: this run resumes an interrupted forced run.
  bool resumed() const { return resumed_; }
  // The selection of the marker this one replaced (an interrupted forced run of other work),
  // or empty.
  const std::string& replaced() const { return replaced_; }

  static std::filesystem::path file_of(const std::filesystem::path& root) {
    return root / ".vaup-force";
  }

 private:
  std::filesystem::path path_;
  std::string selection_;
  std::string since_;
  std::int64_t since_ns_ = 0;  // nanoseconds since 1970, UTC
  bool resumed_ = false;
  std::string replaced_;
};

}  // namespace vaup::study
