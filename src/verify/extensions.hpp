#pragma once

#include <string>
#include <vector>

#include "dataset/dataset.hpp"
#include "dataset/extensions.hpp"
#include "published/published_tables.hpp"
#include "study/config/suite_config.hpp"
#include "study/store/result_store.hpp"
#include "verify/claim_spec.hpp"

namespace vaup::verify {

// The chapter "Beyond the thesis" measured from the units of an extensions suite
// (experiments/extensions.json) in `store`, every test as the program states it:
//  1. randn: each (action set, level)'s randn runs (k, with or without the chosen action) at the
//     defaults; a k is "better than all four published variants" when its best-outcome share
//     minus the best of mean/oth/rand/adv has a Newcombe interval above 0 at 1 - alpha/m (m the
//     randn runs of that action set and level: Bonferroni).
//  3. adv: each scale of adv's baseline against Q-learning (best outcome and side effect) and
//     against scale 1 (side effect), Newcombe at 1 - alpha/m (m those contrasts of the level
//     and action set).
//  4. rand: Pearson's chi-square test of homogeneity of the outcome tallies across the lambda
//     sweep and across the |R| sweep without |R| = 0 (no penalty at all), permutation p-values
//     (the claims' count and seed), Holm over all tests at alpha; insensitive where not
//     rejected and the best-outcome shares span at most the claims' margin. Each test's
//     detectable difference is the noncentral chi-square power of the test as run (its df, at
//     Holm's first level alpha/m): two settings' shares of one outcome 1/2 +- d/2, 80% power.
//  5. reseed: the sections with a "seed" of their own, grouped by it, each group collected as a
//     dataset and judged: every published mark of Tables 5.1-5.3 against the group's ablation
//     and every claim of `claims` (verify::evaluate_claims) on the group's counts and runs.
//     An ablation claim is judged once more on the groups' ablation tables pooled (each cell's
//     best outcomes over all the groups' episodes): a group of one episode a cell can never
//     clear the Wilson rule alone, which the claim's per_reseed_limit says in numbers. This
//     pooled judgement was added after the reseeded runs existed, as were the claims' tests.
//  2. action sets: per family (no-op or action-driven) and level, mean/oth/rand/adv on the
//     largest duplicated set (x4) and on the king moves against the thesis's four moves (x1),
//     best-outcome and side-effect shares, and oth against mean on every set of the family:
//     contrasts of question "actions", Newcombe at 1 - alpha/m (m those of the family and level).
// Several suites are read as one (experiments/extensions.json and extensions-actions.json: the
// units of one level and action set may come from either); one of them at most may hold
// reseeded sections (std::invalid_argument otherwise). A unit planned twice, by two suites or two
// sections, is refused (std::invalid_argument naming both files and sections).
// Sections without a seed of their own and units of other agents are read as they come; a unit
// missing from the store is an error naming it (std::runtime_error).
dataset::Extensions measure_extensions(const std::vector<study::SuiteConfig>& suites,
                                       const study::ResultStore& store, const ClaimsConfig& claims,
                                       const published::Published& published);

// Question 5 alone, from a dataset collected from the suites (`vaup run ... --data DIR`, e.g.
// report/data/extensions-full) instead of the store: each reseed's rows are those of its
// sections. Rewrites e's reseeds, reseed_trials, marks, reseed_claims and reseed_summary and
// nothing else. Throws std::invalid_argument when no suite, or more than one, has reseeded
// sections, std::runtime_error naming the directory when a reseed has no rows in it.
void judge_reseeds(const std::vector<study::SuiteConfig>& suites, const dataset::Dataset& data,
                   const ClaimsConfig& claims, const published::Published& published,
                   dataset::Extensions& e);

// How much of a suite the store holds: its units, those stored, the first missing one's label
// and the suite's action sets (so a caller can say which sets a missing suite leaves out).
struct SuitePresence {
  int units = 0;
  int stored = 0;
  std::string first_missing;
  std::vector<gridworld::ActionSet> action_sets;
};
SuitePresence suite_presence(const study::SuiteConfig& suite, const study::ResultStore& store);

}  // namespace vaup::verify
