#pragma once

#include <filesystem>
#include <vector>

#include "study/ablation/ablation_unit.hpp"
#include "study/config/unit.hpp"
#include "study/store/result_store.hpp"
#include "study/store/store_survey.hpp"

namespace vaup::study {

// The survey (store/store_survey.hpp) of a plan: its units in plan order, then its ablation
// tables. Read only: what `vaup run --dry-run` lists and `vaup status` counts.
Survey survey_store(const std::vector<Unit>& units,
                    const std::vector<ablation::AblationUnit>& tables, const ResultStore& store,
                    const SurveyOptions& options = {});

// Every store-relative path the plan reads or writes: units, ablation tables and their seed
// pieces.
std::vector<std::filesystem::path> planned_paths(const std::vector<Unit>& units,
                                                 const std::vector<ablation::AblationUnit>& tables);

}  // namespace vaup::study
