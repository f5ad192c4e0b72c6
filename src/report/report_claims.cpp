// The closing chapters: the thesis's claims judged (report/data/claims.json, written by
// `vaup claims --write`), the conclusion and limitations drawn from the dataset's verdicts, how
// to rerun everything, and the references.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "base/shell_quote.hpp"
#include "report/make_report_steps.hpp"
#include "report/report_parts.hpp"

namespace vaup::report {

namespace {

using dataset::CheckResult;
using dataset::ClaimVerdict;

std::string verdict_text(ClaimVerdict v) {
  return dataset::name_of(v);
}

std::string result_mark(CheckResult r) {
  switch (r) {
    case CheckResult::Holds:
      return "holds";
    case CheckResult::Fails:
      return "fails";
    case CheckResult::Inconclusive:
      return "inconclusive";
  }
  return {};
}

Json checks_context(const dataset::ClaimJudgement& j) {
  Json out = Json::array();
  for (const auto& k : j.checks)
    out.push_back({{"subject", k.subject},
                   {"evidence", k.evidence},
                   {"result", result_mark(k.result)},
                   {"fails", k.result == CheckResult::Fails}});
  return out;
}

Json counts_context(const dataset::VerdictCounts& n) {
  return {{"supported", n.supported},
          {"not_supported", n.not_supported},
          {"mixed", n.mixed},
          {"not_judged", n.not_judged},
          {"total", n.total()}};
}

std::string ids_with(const dataset::ClaimsRecord& r, ClaimVerdict v) {
  std::string s;
  for (const auto& c : r.claims)
    if (c.ours.verdict == v) s += fmt::format("{}{}", s.empty() ? "" : ", ", c.id);
  return s.empty() ? std::string(kNone) : s;
}

}  // namespace

namespace {

// Settings shown by more than one table (report/data/replicates.json): the counts, and the
// pairs of different units whose test falls below alpha before adjustment.
Json replicates_context(const DataIndex& index) {
  const auto& r = index.data().replicates;
  if (!r) return Json{{"present", false}};
  Json rows = Json::array();
  for (const auto& p : r->pairs)
    if (p.p && *p.p < r->alpha)
      rows.push_back({{"setting", p.setting},
                      {"a", fmt::format("{} {}/{}", p.a.table, p.a.best, p.a.n)},
                      {"b", fmt::format("{} {}/{}", p.b.table, p.b.best, p.b.n)},
                      {"p", fmt::format("{:.3g}", *p.p)},
                      {"p_holm", fmt::format("{:.3g}", p.p_holm.value_or(1))},
                      {"rejected", p.rejected ? "yes" : "no"}});
  std::string sources;
  for (const auto& s : r->sources) sources += (sources.empty() ? "" : ", ") + s;
  return {{"present", true},
          {"sources", sources},
          {"settings", r->settings},
          {"same_unit", r->same_unit},
          {"tested", r->tested},
          {"below_alpha", r->below_alpha},
          {"expected", fmt::format("{:.1f}", r->expected)},
          {"rejected", r->rejected},
          {"alpha", fmt::format("{:g}", r->alpha)},
          {"any_below", !rows.empty()},
          {"rows", rows}};
}

}  // namespace

Json claims_context(const DataIndex& index) {
  const auto& rec = index.data().claims;
  if (!rec) return Json{{"present", false}, {"replicates", replicates_context(index)}};
  Json rows = Json::array();
  int disagree = 0;
  for (const auto& c : rec->claims) {
    const bool differs = c.ours.verdict != c.published.verdict;
    disagree += differs ? 1 : 0;
    Json sensitivity = Json::array();
    for (const auto& r : c.sensitivity)
      sensitivity.push_back({{"label", r.label},
                             {"test", r.test},
                             {"ours", verdict_text(r.ours.verdict)},
                             {"published", verdict_text(r.published.verdict)},
                             {"ours_checks", checks_context(r.ours)}});
    rows.push_back({{"id", c.id},
                    {"section", c.section},
                    {"quote", c.quote},
                    {"part", c.part},
                    {"has_part", !c.part.empty()},
                    {"sensitivity", sensitivity},
                    {"kind", c.kind},
                    {"test", c.test},
                    {"shows", c.shows},
                    {"ours", verdict_text(c.ours.verdict)},
                    {"published", verdict_text(c.published.verdict)},
                    {"differs", differs},
                    {"note", c.note},
                    {"ours_checks", checks_context(c.ours)},
                    {"published_checks", checks_context(c.published)}});
  }
  return {{"present", true},
          {"source", rec->source},
          {"hash", rec->hash},
          {"profile", rec->profile},
          {"alpha", fmt::format("{:g}", rec->alpha)},
          {"margin", fmt::format("{:g}", rec->margin * 100)},
          {"threshold", fmt::format("{:g}", rec->threshold * 100)},
          {"permutations", rec->permutations},
          {"seed", std::to_string(rec->seed)},
          {"count", rec->claims.size()},
          {"ours", counts_context(rec->ours)},
          {"published", counts_context(rec->published)},
          {"verdicts_differ", disagree},
          {"claims", rows},
          {"replicates", replicates_context(index)}};
}

Json conclusion_context(const DataIndex& index) {
  Json c;
  const auto& d = index.data();
  if (d.verification) {
    const auto& o = d.verification->overall;
    int outside = 0, judged = 0;
    for (const auto& p : d.verification->performance)
      if (p.inside) {
        ++judged;
        outside += *p.inside ? 0 : 1;
      }
    int cells = 0, cells_differ = 0;
    for (const auto& a : d.verification->ablation)
      if (a.agrees) {
        ++cells;
        cells_differ += *a.agrees ? 0 : 1;
      }
    c["verification"] = {{"agreeing", o.agreeing},          {"rows", o.rows},
                         {"performance_outside", outside},  {"performance_judged", judged},
                         {"ablation_differ", cells_differ}, {"ablation_cells", cells}};
  }
  if (d.claims) {
    c["claims"] = {{"total", d.claims->claims.size()},
                   {"ours", counts_context(d.claims->ours)},
                   {"published", counts_context(d.claims->published)},
                   {"supported_ids", ids_with(*d.claims, ClaimVerdict::Supported)},
                   {"not_supported_ids", ids_with(*d.claims, ClaimVerdict::NotSupported)},
                   {"mixed_ids", ids_with(*d.claims, ClaimVerdict::Mixed)}};
  }
  if (d.extensions && !d.extensions->reseeds.empty()) {
    const auto& r = d.extensions->reseed_summary;
    c["reseeds"] = {{"suites", d.extensions->reseeds.size()},
                    {"claims", r.claims},
                    {"same_in_all", r.same_in_all},
                    {"same_supported", r.same_supported},
                    {"limited", r.limited},
                    {"decidable", r.claims - r.limited},
                    {"pooled", r.pooled},
                    {"pooled_supported", r.pooled_supported}};
  }
  if (d.shared_streams)
    c["streams"] = {{"identical", d.shared_streams->published.identical},
                    {"pairs", d.shared_streams->published.pairs}};
  if (d.trial_exact)
    c["trial_exact"] = {{"identical", d.trial_exact->identical}, {"runs", d.trial_exact->runs}};
  return c;
}

Json rerun_context(const DataIndex& index, const ModelOptions& options) {
  const auto& p = index.data().provenance;
  // The command that wrote this dataset, every word quoted for the shell: its configs, then the
  // `--set` overrides, each once (the command line applies every one to the configs it names,
  // an id-selected one only to the config defining the id), as provenance recorded.
  std::vector<std::string> run{"build/src/vaup", "run"};
  if (!options.data_dir.empty() &&
      std::filesystem::path(options.data_dir).lexically_normal() != "report/data")
    run.insert(run.end(), {"--data", options.data_dir});
  std::vector<std::string> seen;
  for (const auto& c : p.configs) run.insert(run.end(), {"--config", c.file});
  for (const auto& c : p.configs)
    for (const auto& o : c.overrides)
      if (std::find(seen.begin(), seen.end(), o) == seen.end()) {
        seen.push_back(o);
        run.insert(run.end(), {"--set", o});
      }
  // What `make report` runs, as the Makefile says (make_report_steps.hpp).
  Json make_report = Json::array();
  for (const auto& step : make_report_steps()) make_report.push_back({{"command", step}});
  return {{"make_report", make_report},
          {"dataset_run", base::shell_command(run)},
          {"units", p.units},
          {"trials", p.trials},
          {"compute_hours", fmt::format("{:.2f}", p.compute_seconds / 3600)},
          {"compute_minutes_two_cores", fmt::format("{:.0f}", p.compute_seconds / 120)},
          {"results_commit", p.git_commit},
          {"rendered_commit",
           options.rendered_commit.empty() ? std::string(kNone) : options.rendered_commit}};
}

}  // namespace vaup::report
