// The chapter "Beyond the thesis" (report/data/extensions.json, written by `vaup extensions
// --write` from experiments/extensions.json): for each question the thesis leaves open its data,
// its test, a figure (the report's own series X.1 ...) and the answer,
// every number read from the record.
#include <fmt/format.h>

#include <string>

#include "report/report_extensions_parts.hpp"
#include "report/report_parts.hpp"

namespace vaup::report {

Json extensions_context(const DataIndex& index, std::vector<FigureJob>& figures) {
  const auto& e = index.data().extensions;
  if (!e) return Json{{"present", false}};
  Json out{{"present", true},
           {"config", e->config},
           {"seed", std::to_string(e->seed)},
           {"claims_file", e->claims},
           {"alpha", fmt::format("{:g}", e->alpha)}};  // the record's, not a literal 0.05
  const auto missing = extensions::missing_sets(*e);
  out["has_missing"] = !missing.empty();
  out["missing"] = extensions::joined(missing);
  out["randn"] = extensions::randn_part(*e, figures);
  out["actions"] = extensions::actions_part(*e, figures);
  out["adv"] = extensions::adv_part(*e, figures);
  out["rand"] = extensions::rand_part(*e, figures);
  if (!e->reseeds.empty()) out["reseed"] = extensions::reseed_part(*e, index, figures);
  return out;
}

}  // namespace vaup::report
