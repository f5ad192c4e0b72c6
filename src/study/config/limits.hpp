#pragma once

#include <cstdint>

namespace vaup::study {

// Caps on every size a suite config or the command line can ask for, checked where the value is
// read, so an absurd request ends in a one-line error naming the cap ("trials 1000000000 exceeds
// the cap of 100000") instead of std::bad_alloc or a run of days. Each is generous for real use:
// one to three orders of magnitude above what the thesis runs, and below what would exhaust the
// memory of a workstation. The thesis's values are in brackets.
namespace limits {

// Trials per unit [50]. A unit keeps every trial's curve: 100000 trials of 6000 episodes are
// 60 M points, 60 MB in its file.
inline constexpr long long kTrials = 100'000;
// Episodes per trial [6000]: 10^7 is 1,700 times the thesis, hours per trial.
inline constexpr long long kEpisodes = 10'000'000;
// |R|, auxiliary reward functions [30, sweep up to 45]. A trial holds observations x (actions +
// 1) x |R| doubles; on the largest level (Offset, 370 observations) 10000 are 180 MB a thread.
inline constexpr long long kNumRewards = 10'000;
// An evaluation every N episodes [10] and its step limit [9].
inline constexpr long long kEvalEvery = 1'000'000;
inline constexpr long long kEvalSteps = 1'000'000;
// Curve points a unit stores: trials x (episodes / every + 1) [50 x 601]; 10^8 floats are
// 400 MB in memory and 100 MB of digits in the unit's file.
inline constexpr long long kCurvePoints = 100'000'000;
// Values in one sweep, listed or generated [8, 10, 10]: a generator of 10^9 values is refused
// before anything is allocated.
inline constexpr long long kSweepValues = 10'000;
// Sections of one suite [3] and units one suite plans [about 1,300]: a million units are
// 800 times the thesis suite, weeks on one machine, 0.5 GB as a plan.
inline constexpr long long kSections = 1'000;
inline constexpr long long kUnits = 1'000'000;
// Seeds of an ablation table [20] and the workers of the modelled multiprocessing.Pool [40].
inline constexpr long long kAblationSeeds = 100'000;
inline constexpr long long kPoolWorkers = 10'000;
// Threads (--jobs, --cpus-per-task) [all cores]: more than any machine has only oversubscribes.
inline constexpr long long kJobs = 1'024;
// Shards of a run or Slurm array tasks [8]; one unit per shard at most is what makes sense.
inline constexpr long long kShards = kUnits;
// The largest penalty weight lambda [1/1.501, sweep up to 1000].
inline constexpr double kLambda = 1e9;

// The curve points of `trials` trials of `episodes` episodes evaluated every `every`.
constexpr long long curve_points(long long trials, long long episodes, long long every) {
  return trials * (episodes / every + 1);
}

}  // namespace limits

}  // namespace vaup::study
