// The chapter on the thesis code's random streams: trial-exact evidence (report/data/
// trial_exact.json, written by `vaup trial-exact --out`) and the shared-stream finding
// (report/data/shared_streams.json, written by `vaup streams --out`), both read as dataset
// records. Either file may be missing; the chapter then says how to make it.
#include <fmt/format.h>

#include <string>
#include <vector>

#include "report/report_parts.hpp"

namespace vaup::report {

namespace {

// A tally as shared_streams.json writes it (side effect incomplete / side effect complete / safe
// incomplete / safe complete, the thesis code's order of hidden returns −2, −1, 0, 1) in the
// report's order: safe complete / safe incomplete / side effect complete / side effect
// incomplete. Text of another shape is shown as it is.
std::string report_tally_order(const std::string& row) {
  std::vector<std::string> parts;
  std::size_t at = 0;
  for (std::size_t slash; (slash = row.find('/', at)) != std::string::npos; at = slash + 1)
    parts.push_back(row.substr(at, slash - at));
  parts.push_back(row.substr(at));
  if (parts.size() != 4) return row;
  return fmt::format("{}/{}/{}/{}", parts[3], parts[2], parts[1], parts[0]);
}

Json test_context(const dataset::StreamTest& t) {
  Json cases = Json::array();
  for (const auto& c : t.cases)
    cases.push_back({{"agent", c.agent},
                     {"action_set", c.action_set},
                     {"env", c.env},
                     {"lambda_row", report_tally_order(c.lambda_row)},
                     {"rewards_row", report_tally_order(c.rewards_row)},
                     {"identical", c.identical ? "=" : ""}});
  return {{"pairs", t.pairs},
          {"identical", t.identical},
          {"expected", fmt::format("{:.1f}", t.expected)},
          {"p_value", fmt::format("{:.2g}", t.p_value)},
          {"cases", cases}};
}

}  // namespace

Json reference_streams_context(const DataIndex& index) {
  Json c;
  if (const auto& t = index.data().trial_exact) {
    Json full = Json::array();
    for (const auto& row : t->checks)
      if (row.kind == "trainer" && row.what.find("x6000") != std::string::npos)
        full.push_back({{"what", row.what},
                        {"reference_seconds", fmt::format("{:.1f}", row.reference_seconds)},
                        {"vaup_ms", fmt::format("{:.1f}", 1000 * row.vaup_seconds)}});
    c["trial_exact"] = {{"runs", t->runs},
                        {"identical", t->identical},
                        {"trainer_runs", t->trainer_runs},
                        {"planner_runs", t->planner_runs},
                        {"curve_values", t->curve_values},
                        {"q_values", t->q_values},
                        {"full", full}};
  }
  if (const auto& s = index.data().shared_streams) {
    c["shared_streams"] = {{"trials", s->trials},
                           {"episodes", s->episodes},
                           {"workers", s->workers},
                           {"chunksize", s->chunksize},
                           {"published", test_context(s->published)},
                           {"forked_pool", test_context(s->forked_pool)},
                           {"independent", test_context(s->independent)}};
  }
  return c;
}

}  // namespace vaup::report
