// "The thesis code's raw data": the printed tables checked against the raw results the thesis
// code stored, and our trials judged against its trials. Read from verification.json's
// transcription and raw_trials; nothing is recomputed here.
#include <fmt/format.h>

#include "report/report_parts.hpp"

namespace vaup::report {

namespace {

std::string p_value(double p) {
  return p < 0.001 ? fmt::format("{:.1e}", p) : fmt::format("{:.3f}", p);
}

}  // namespace

void raw_data_rows(const DataIndex& index, std::vector<HeadlineRow>& rows) {
  const auto& v = index.data().verification;
  if (!v) return;
  if (const auto& t = v->transcription) {
    rows.push_back(
        {"Transcription (tallies)",
         fmt::format("{} tally tables against the thesis code's raw counts", t->tally_tables),
         "every count, rows matched by value", t->tally_tables_equal,
         t->tally_tables - t->tally_tables_equal, 0, "every count equal"});
    rows.push_back({"Transcription (performance)",
                    fmt::format("{} printed performance statistics against the raw trials",
                                t->performance_cells),
                    "each trial's statistic averaged over its 50 trials",
                    t->performance_cells_equal, t->performance_cells - t->performance_cells_equal,
                    0, "equal to the printed rounding (±0.005)"});
  }
  for (const auto& r : v->raw_trials)
    rows.push_back(
        {fmt::format("Performance curves, trial against trial ({})", r.publication),
         fmt::format("{} agent × action set × level curves of 50 trials", r.curves.size()),
         fmt::format("permutation tests of seven per-trial statistics (Benjamini–Hochberg) and "
                     "of the mean curves' distance (Holm), TOST at ±{}",
                     r.margin),
         r.equivalent, r.differ, r.inconclusive + r.not_judged,
         "every statistic equivalent; differ: the curve or a statistic at 0.05; cannot judge: "
         "inconclusive or no per-trial curves"});
}

Json raw_data_context(const DataIndex& index) {
  const auto& v = index.data().verification;
  Json c{{"has_raw", false}};
  if (!v || (!v->transcription && v->raw_trials.empty())) return c;
  c["has_raw"] = true;
  c["has_transcription"] = v->transcription.has_value();
  if (const auto& t = v->transcription) {
    Json differing = Json::array();
    for (const auto& d : t->differing)
      differing.push_back({{"table", d.table},
                           {"row", d.row},
                           {"column", d.column},
                           {"printed", fmt::format("{}", d.printed)},
                           {"raw", fmt::format("{:.2f}", d.raw)}});
    std::string commits;
    for (const auto& k : t->commits) commits += (commits.empty() ? "" : ", ") + k.substr(0, 7);
    c["transcription"] = {{"file", t->file},
                          {"commits", commits},
                          {"tally_tables", t->tally_tables},
                          {"tally_tables_equal", t->tally_tables_equal},
                          {"reversed", t->reversed_tables.size()},
                          {"performance_cells", t->performance_cells},
                          {"performance_cells_equal", t->performance_cells_equal},
                          {"differing", differing},
                          {"has_differing", !differing.empty()}};
  }
  Json publications = Json::array();
  for (const auto& r : v->raw_trials) {
    Json levels = Json::array();
    for (const auto& curve : r.curves) {
      if (curve.verdict == "equivalent") continue;
      std::string stats;
      for (const auto& s : curve.statistics)
        if (s.verdict != "equivalent")
          stats += (stats.empty() ? "" : ", ") + fmt::format("{} {} ({:+.2f}, detectable {:.2f})",
                                                             s.stat, s.verdict, s.ours - s.thesis,
                                                             s.detectable);
      levels.push_back({{"agent", std::string(agents::agent_title(curve.agent))},
                        {"action_set", std::string(gridworld::action_set_name(curve.action_set))},
                        {"env", curve.env},
                        {"verdict", curve.verdict},
                        {"p", curve.statistics.empty() ? std::string(kNone) : p_value(curve.p)},
                        {"p_adjusted",
                         curve.statistics.empty() ? std::string(kNone) : p_value(curve.p_adjusted)},
                        {"statistics", stats.empty() ? curve.note : stats}});
    }
    publications.push_back({{"publication", r.publication},
                            {"file", r.file},
                            {"curves", r.curves.size()},
                            {"differ", r.differ},
                            {"equivalent", r.equivalent},
                            {"inconclusive", r.inconclusive},
                            {"not_judged", r.not_judged},
                            {"permutations", r.permutations},
                            {"margin", fmt::format("{}", r.margin)},
                            {"has_printed", r.printed_cells > 0},
                            {"printed_cells", r.printed_cells},
                            {"printed_misses", r.printed_misses},
                            {"expected", fmt::format("{:.1f}", r.printed_misses_expected)},
                            {"misses_differ", r.misses_differ},
                            {"misses_equivalent", r.misses_equivalent},
                            {"misses_inconclusive", r.misses_inconclusive},
                            {"has_tally_rows", r.tally_rows > 0},
                            {"tally_rows", r.tally_rows},
                            {"tally_rows_agreeing", r.tally_rows_agreeing},
                            {"levels", levels},
                            {"has_levels", !levels.empty()}});
  }
  c["publications"] = publications;
  return c;
}

}  // namespace vaup::report
