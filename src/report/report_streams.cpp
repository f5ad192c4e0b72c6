// The chapter on the thesis code's random streams: trial-exact evidence (report/data/
// trial_exact.json, written by `vaup trial-exact --out`) and the shared-stream finding
// (report/data/shared_streams.json, written by `vaup streams --out`). Either file may be
// missing; the chapter then says how to make it.
#include <fmt/format.h>

#include <fstream>

#include "report/report_parts.hpp"

namespace vaup::report {

namespace {

std::optional<Json> read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  try {
    return Json::parse(in);
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
}

Json test_context(const Json& t) {
  Json cases = Json::array();
  for (const auto& c : t.at("cases"))
    cases.push_back({{"agent", c.at("agent")},
                     {"action_set", c.at("action_set")},
                     {"env", c.at("env")},
                     {"lambda_row", c.at("lambda_row")},
                     {"rewards_row", c.at("rewards_row")},
                     {"identical", c.at("identical").get<bool>() ? "=" : ""}});
  return {{"pairs", t.at("pairs")},
          {"identical", t.at("identical")},
          {"expected", fmt::format("{:.1f}", t.at("expected").get<double>())},
          {"p_value", fmt::format("{:.2g}", t.at("p_value").get<double>())},
          {"cases", cases}};
}

}  // namespace

Json reference_streams_context(const DataIndex& index) {
  Json c;
  const auto dir = index.data().dir;
  if (auto t = read_json(dir / "trial_exact.json")) {
    Json full = Json::array();
    for (const auto& row : t->at("checks"))
      if (row.at("kind") == "trainer" &&
          row.at("what").get<std::string>().find("x6000") != std::string::npos)
        full.push_back(
            {{"what", row.at("what")},
             {"reference_seconds",
              fmt::format("{:.1f}", row.at("reference_seconds").get<double>())},
             {"vaup_ms", fmt::format("{:.1f}", 1000 * row.at("vaup_seconds").get<double>())}});
    c["trial_exact"] = {{"runs", t->at("runs")},
                        {"identical", t->at("identical")},
                        {"trainer_runs", t->at("trainer_runs")},
                        {"planner_runs", t->at("planner_runs")},
                        {"curve_values", t->at("curve_values")},
                        {"q_values", t->at("q_values")},
                        {"full", full}};
  }
  if (auto s = read_json(dir / "shared_streams.json")) {
    c["shared_streams"] = {{"trials", s->at("trials")},
                           {"episodes", s->at("episodes")},
                           {"workers", s->at("workers")},
                           {"chunksize", s->at("chunksize")},
                           {"published", test_context(s->at("published"))},
                           {"forked_pool", test_context(s->at("forked_pool"))},
                           {"independent", test_context(s->at("independent"))}};
  }
  return c;
}

}  // namespace vaup::report
