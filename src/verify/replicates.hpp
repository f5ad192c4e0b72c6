#pragma once

#include <string>
#include <vector>

#include "dataset/dataset.hpp"
#include "dataset/replicates.hpp"

namespace vaup::verify {

// A dataset read for settings shown more than once, with the name its runs are shown under.
struct ReplicateSource {
  std::string name;  // "thesis", "extensions-full"
  const dataset::Dataset* data = nullptr;
};

// Every setting that more than one table of `sources` shows, paired run by run:
//  - counts and performance rows whose settings (every field but the unit's key), profile,
//    action set, agent, level and trials agree, at a master seed of the first source (the
//    reseeded suites are other settings: their seed differs);
//  - ablation cells of one agent, level, action set, profile, master seed, seeds and episodes
//    in two tables (Table 5.1's model-free AUP and Q-learning again in Table 5.2).
// Two rows of one unit key are one run shown twice (same_unit, not tested). Two units are
// tested by the Fisher-Freeman-Halton exact test of their four outcomes (an ablation cell's
// best outcome or not), Holm's adjustment over all tested pairs at `alpha`. The reason given is
// what differs in the runs' seed identities (study::Unit::seed_identity: the study and the
// sweep position; an ablation seed's names its table), so each draws its own streams.
dataset::Replicates measure_replicates(const std::vector<ReplicateSource>& sources, double alpha);

}  // namespace vaup::verify
