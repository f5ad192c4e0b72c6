#include "study/plan/suite_plan.hpp"

#include <algorithm>

namespace vaup::study {

SuitePlans plan_suites(const std::vector<SuiteConfig>& suites) {
  SuitePlans plans;
  plans.reserve(suites.size());
  for (const auto& s : suites)
    plans.push_back({s, plan_units(s), ablation::plan_ablation_units(s)});
  return plans;
}

SuitePlan select_part(const SuitePlan& plan, const std::vector<std::string>& sections,
                      const std::string& only) {
  const auto in_sections = [&](const std::string& id) {
    return sections.empty() || std::find(sections.begin(), sections.end(), id) != sections.end();
  };
  SuitePlan part{plan.suite, {}, {}};
  std::erase_if(part.suite.sections, [&](const Section& sec) { return !in_sections(sec.id); });
  const auto kept = [&](const Unit& u) {
    if (only == "ablation") return false;
    if (only == "counts") return u.study == StudyKind::Counts;
    if (only == "performance")
      return u.study == StudyKind::Performance ||
             (u.param == SweepParam::Lambda && u.value == plan.suite.lambda);
    return true;
  };
  for (const auto& u : plan.units)
    if (in_sections(u.section) && kept(u)) part.units.push_back(u);
  if (only.empty() || only == "ablation")
    for (const auto& t : plan.tables)
      if (in_sections(t.section)) part.tables.push_back(t);
  return part;
}

SuitePlans select_part(const SuitePlans& plans, const std::vector<std::string>& sections,
                       const std::string& only) {
  SuitePlans parts;
  parts.reserve(plans.size());
  for (const auto& p : plans) parts.push_back(select_part(p, sections, only));
  return parts;
}

}  // namespace vaup::study
