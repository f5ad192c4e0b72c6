#pragma once

#include "dataset/differences.hpp"
#include "study/config/suite_config.hpp"
#include "study/store/result_store.hpp"

namespace vaup::verify {

// Each text-versus-code difference on its own: for every section of `suite` with exactly one
// switch, every performance agent and level, the run with the switch beside the run of the
// section with the same profile and action set and no switch (which the suite must hold), and
// the best-outcome share's difference with Newcombe's 95% interval. Throws std::runtime_error
// naming the unit when a result is missing from the store, std::invalid_argument naming the
// section when it has no base section or more than one switch.
dataset::Differences measure_differences(const study::SuiteConfig& suite,
                                         const study::ResultStore& store);

}  // namespace vaup::verify
