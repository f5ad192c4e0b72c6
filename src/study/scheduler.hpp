#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "study/result_store.hpp"
#include "study/unit.hpp"

namespace vaup::study {

struct RunOptions {
  int jobs = 0;                             // threads; 0: all cores
  bool force = false;                       // recompute finished units
  bool quiet = false;                       // no progress lines
  const std::atomic<bool>* stop = nullptr;  // set by a signal handler to stop early
  // Other processes write to the store at the same time (shards of an array): remove only the
  // leftover temporaries of the units run here, not every one in the store.
  bool shared_store = false;
};

struct RunSummary {
  int units = 0;
  int cached = 0;    // finished before, loaded
  int computed = 0;  // computed and stored now
  long trials = 0;   // trials computed now
  double seconds = 0;
  bool interrupted = false;
  std::vector<std::string> problems;  // corrupt or foreign files, recomputed
};

// Runs every unit not yet in the store (all of them with `force`), spreading units and their
// trials over the cores; each finished unit is stored at once, so a stopped run loses only the
// units in flight and the next run resumes. Results do not depend on jobs or order.
RunSummary run_units(const std::vector<Unit>& units, const ResultStore& store,
                     const RunOptions& options);

}  // namespace vaup::study
