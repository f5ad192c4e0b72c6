#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "study/ablation/ablation_unit.hpp"
#include "study/config/unit.hpp"
#include "study/plan/plan_survey.hpp"
#include "study/store/force_marker.hpp"
#include "study/store/result_store.hpp"
#include "study/store/store_survey.hpp"

namespace vaup::cli {

// The survey itself is the study's (study/store/store_survey.hpp, study/plan/plan_survey.hpp);
// the commands name it as their own.
using study::item_json;
using study::item_line;
using study::ItemState;
using study::state_name;
using study::Survey;
using study::survey_store;
using study::SurveyItem;
using study::SurveyOptions;

// The store's forced-run marker (force_marker.hpp) when it is of `selection`. One of another
// selection is ignored, and a line on stderr says so and what `then` happens to it.
std::optional<study::ForceMarker> marker_of(const study::ResultStore& store,
                                            const std::string& selection, std::string_view then);

// Every file of the store the plan reads or writes (units, ablation tables and their seed
// pieces), refused with a UsageError (exit 2) naming the first that vaup could not have written
// there: a directory, a device, fifo or socket, or a symbolic link that leads out of the store.
// Called before anything is computed, so such a path stops a run at the start, not midway.
void check_store_paths(const std::vector<study::Unit>& units,
                       const std::vector<study::ablation::AblationUnit>& tables,
                       const study::ResultStore& store);

}  // namespace vaup::cli
