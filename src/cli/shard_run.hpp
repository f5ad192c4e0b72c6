#pragma once

#include <string>
#include <vector>

#include "study/ablation/ablation_unit.hpp"
#include "study/config/unit.hpp"
#include "study/schedule/scheduler.hpp"
#include "study/store/result_store.hpp"

namespace vaup::cli {

// `vaup run --shard K/N`: one task of an array runs its shard of the plan of these units and
// tables (units and ablation seeds) into a store other tasks fill at the same time, and writes
// no dataset: a later `vaup run` (everything cached) does. Throws UsageError for a bad K/N and
// CommandExit(130) when stopped; prints one summary line unless quiet.
void run_shard(const std::string& spec, const std::vector<study::Unit>& units,
               const std::vector<study::ablation::AblationUnit>& tables,
               const study::ResultStore& store, study::RunOptions options);

}  // namespace vaup::cli
