#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "study/config/unit.hpp"
#include "study/store/result_store.hpp"
#include "study/store/unit_result.hpp"

namespace vaup::study {

struct RunOptions {
  int jobs = 0;                             // threads; 0: all cores
  bool force = false;                       // recompute finished units
  bool quiet = false;                       // no progress lines
  const std::atomic<bool>* stop = nullptr;  // set by a signal handler to stop early
  // Other processes write to the store at the same time (shards of an array): remove only the
  // leftover temporaries of the units run here, not every one in the store.
  bool shared_store = false;
  // The code fingerprint units are stamped with and checked against; empty: the binary's
  // (code_fingerprint()). Tests set another to act as a changed binary.
  std::string code_fingerprint{};
  // Test-only (BatchHooks::test_perturbation): alters the trials of the units it returns true
  // for, as a change to the code would.
  std::function<bool(const Unit&)> test_perturb_unit{};
  std::function<void(agents::TrialResult&)> test_perturbation{};
  // With `force`: whether a stored unit is kept, not recomputed: one an interrupted forced run
  // already redid (ForceMarker::redone, force_marker.hpp). Empty: every unit is recomputed.
  std::function<bool(const Unit&, const UnitResult&)> force_redone{};
};

struct RunSummary {
  int units = 0;
  int cached = 0;    // finished before, loaded
  int computed = 0;  // computed and stored now (stale ones included)
  // Stored now from a twin's trials (the same key in another section: ResultStore::Twin), not
  // computed: a twin stored current before the run, or one computed in it.
  int copied = 0;
  // Units of another code fingerprint (or none, from before fingerprints; staleness.hpp):
  int sampled = 0;    // whose first trial was rerun to compare
  int restamped = 0;  // whose kind's samples all agreed: stamped with this fingerprint, kept
  // Whose kind a sample found changed: recomputed (counted in computed, or in copied when a
  // twin computed in the run gave its trials).
  int stale = 0;
  std::vector<std::string> stale_kinds;  // "counts mf-aup: trial 0 of ... gives ..."
  long trials = 0;                       // trials computed now
  double seconds = 0;
  bool interrupted = false;
  std::vector<std::string> problems;  // corrupt or foreign files, recomputed (or copied)
};

// Runs every unit not yet in the store (all of them with `force`), spreading units and their
// trials over the cores; each finished unit is stored at once, so a stopped run loses only the
// units in flight and the next run resumes. Results do not depend on jobs or order.
// Stored units of another code fingerprint are sampled first (staleness.hpp): re-stamped when
// their kind's samples agree, recomputed when not. With `shared_store` (a shard, seeing only
// part of the units) and for forked-pool units (whose trials depend on the units before them)
// there is no sample: such units are recomputed.
RunSummary run_units(const std::vector<Unit>& units, const ResultStore& store,
                     const RunOptions& options);

}  // namespace vaup::study
