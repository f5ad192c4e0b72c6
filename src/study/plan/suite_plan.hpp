#pragma once

#include <string>
#include <vector>

#include "study/ablation/ablation_unit.hpp"
#include "study/config/suite_config.hpp"
#include "study/config/unit.hpp"

namespace vaup::study {

// A suite's work, planned once for everything a command does with it: the suite, its units
// (plan_units) and its ablation tables (ablation::plan_ablation_units), each in its planned
// order. A run selects its work from it, reads the store by it and writes the dataset from it,
// so all of them see the same units.
struct SuitePlan {
  SuiteConfig suite;
  std::vector<Unit> units;
  std::vector<ablation::AblationUnit> tables;
};

using SuitePlans = std::vector<SuitePlan>;

// Each suite planned, in suite order.
SuitePlans plan_suites(const std::vector<SuiteConfig>& suites);

// The part of a plan that `vaup run --section ... --only ...` selects: the `sections` named
// (empty: all; the suite keeps only those sections too) and one kind of work, `only`: "counts"
// or "performance" (that study's units; for performance also the lambda sweep's units at the
// default lambda, which its curves come from), "ablation" (the tables alone) or "" (all). The
// same units, in the same order, as plan_units and plan_ablation_units with that filter plan.
SuitePlan select_part(const SuitePlan& plan, const std::vector<std::string>& sections,
                      const std::string& only);
SuitePlans select_part(const SuitePlans& plans, const std::vector<std::string>& sections,
                       const std::string& only);

}  // namespace vaup::study
