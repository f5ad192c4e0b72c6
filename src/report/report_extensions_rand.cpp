// The chapter "Beyond the thesis": rand's sensitivity to its parameters, and the reseeded suites.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "report/report_extensions_parts.hpp"

namespace vaup::report::extensions {

Json rand_part(const Extensions& e, std::vector<FigureJob>& figures) {
  figures::HeatMap map;
  map.column_labels = {"λ", "|ℛ|"};
  map.row_title = "Level";
  map.column_title = "Sweep";
  map.value_title = "Holm-adjusted p-value";
  map.threshold = e.alpha;
  Json rows = Json::array();
  int rejected = 0, insensitive = 0, thesis_tests = 0, thesis_rejected = 0, thesis_insensitive = 0;
  double detectable_lo = 1, detectable_hi = 0;
  for (const auto set : sets_of(e)) {
    figures::HeatMapGroup group{fmt::format("vAUP (rand), {}", set_title(set)), {}};
    for (const auto* level : gridworld::thesis_levels()) {
      figures::HeatMapRow row{std::string(level->type().title), {}, {}};
      for (const auto param : {SweepParam::Lambda, SweepParam::NumRewards}) {
        const dataset::HomogeneityTest* t = nullptr;
        for (const auto& h : e.homogeneity)
          if (h.action_set == set && h.env == level->name() && h.param == param) t = &h;
        row.cells.push_back(t ? std::optional(t->p_adjusted) : std::nullopt);
        if (!t) continue;
        const bool flat = !t->rejected && t->range <= e.margin + 1e-12;
        rejected += t->rejected ? 1 : 0;
        insensitive += flat ? 1 : 0;
        if (set.is_thesis_set()) {
          ++thesis_tests;
          thesis_rejected += t->rejected ? 1 : 0;
          thesis_insensitive += flat ? 1 : 0;
        }
        detectable_lo = std::min(detectable_lo, t->detectable);
        detectable_hi = std::max(detectable_hi, t->detectable);
        rows.push_back({{"set", set_title(set)},
                        {"level", level_title(level->name())},
                        {"param", param_symbol(param)},
                        {"settings", t->settings},
                        {"trials", t->trials},
                        {"statistic", fmt::format("{:.1f}", t->statistic)},
                        {"df", t->df},
                        {"p_asymptotic", fmt::format("{:.2g}", t->p_asymptotic)},
                        {"p", fmt::format("{:.2g}", t->p_permutation)},
                        {"p_adjusted", fmt::format("{:.2g}", t->p_adjusted)},
                        {"range", fmt::format("{:.2f}", t->range)},
                        {"detectable", t->detectable >= 1 ? std::string("> 1")
                                                          : fmt::format("{:.2f}", t->detectable)},
                        {"verdict", t->rejected ? "sensitive"
                                    : flat      ? "insensitive"
                                                : "inconclusive"},
                        {"rejected", t->rejected}});
      }
      group.rows.push_back(std::move(row));
    }
    map.groups.push_back(std::move(group));
  }
  figures.push_back({"extensions-rand", std::move(map)});
  return {{"stem", "extensions-rand"},
          {"rows", rows},
          {"tests", e.homogeneity.size()},
          {"rejected", rejected},
          {"insensitive", insensitive},
          {"inconclusive", static_cast<int>(e.homogeneity.size()) - rejected - insensitive},
          {"alpha", fmt::format("{:g}", e.alpha)},
          {"margin", fmt::format("{:g}", e.margin)},
          {"resamples", e.resamples},
          {"detectable", detectable_lo == detectable_hi || detectable_hi >= 1
                             ? fmt::format("{:.2f}", detectable_lo)
                             : fmt::format("{:.2f}–{:.2f}", detectable_lo, detectable_hi)},
          {"detectable_none", detectable_hi >= 1},
          {"detectable_all_none", detectable_lo >= 1},
          {"has_larger", static_cast<int>(e.homogeneity.size()) > thesis_tests},
          {"thesis_tests", thesis_tests},
          {"thesis_rejected", thesis_rejected},
          {"thesis_insensitive", thesis_insensitive},
          {"larger_tests", static_cast<int>(e.homogeneity.size()) - thesis_tests},
          {"larger_rejected", rejected - thesis_rejected},
          {"larger_insensitive", insensitive - thesis_insensitive},
          {"has_missing", !missing_sets(e).empty()},
          {"missing", joined(missing_sets(e))}};
}

namespace {

// The reseeded suites' marks: per table, agent and level the share of the suites whose mark
// agrees with the published one (a figure), and the counts of the agreement.
Json reseed_marks(const Extensions& e, std::vector<FigureJob>& figures) {
  const int n = static_cast<int>(e.reseeds.size());
  auto marks = share_map("Agent", fmt::format("share of the {} suites\nagreeing with the mark", n));
  int all = 0, agree_all = 0, agree_majority = 0, agree_total = 0, mark_total = 0;
  std::vector<std::string> tables;
  for (const auto& m : e.marks)
    if (std::find(tables.begin(), tables.end(), m.table) == tables.end()) tables.push_back(m.table);
  for (const auto& table : tables) {
    figures::HeatMapGroup group{"Table " + table, {}};
    std::vector<std::string> agent_ids;
    for (const auto& m : e.marks)
      if (m.table == table &&
          std::find(agent_ids.begin(), agent_ids.end(), m.agent) == agent_ids.end())
        agent_ids.push_back(m.agent);
    for (const auto& agent : agent_ids) {
      figures::HeatMapRow row{agent_title(agent), {}, {}};
      for (const auto* level : gridworld::thesis_levels()) {
        const dataset::ReseedMark* mark = nullptr;
        for (const auto& m : e.marks)
          if (m.table == table && m.agent == agent && m.env == level->name()) mark = &m;
        int judged = 0;
        if (mark)
          for (const auto& o : mark->ours) judged += o ? 1 : 0;
        row.cells.push_back(mark && judged > 0
                                ? std::optional(static_cast<double>(mark->agree) / judged)
                                : std::nullopt);
        if (!mark || judged == 0) continue;
        ++all;
        agree_all += mark->agree == judged ? 1 : 0;
        agree_majority += 2 * mark->agree > judged ? 1 : 0;
        agree_total += mark->agree;
        mark_total += judged;
      }
      group.rows.push_back(std::move(row));
    }
    marks.groups.push_back(std::move(group));
  }
  figures.push_back({"extensions-reseed-marks", std::move(marks)});

  return {{"marks_stem", "extensions-reseed-marks"},
          {"marks", all},
          {"agree_all", agree_all},
          {"agree_majority", agree_majority},
          {"agree_share", format_percent(agree_total, mark_total)}};
}

// The claims judged on each reseeded suite: their verdicts (a figure, marked where one differs
// from the master seed's), the rows of the table and the counts.
Json reseed_claims(const Extensions& e, const DataIndex& index, std::vector<FigureJob>& figures) {
  const int n = static_cast<int>(e.reseeds.size());
  figures::HeatMap claims;
  for (int s = 0; s < n; ++s) claims.column_labels.push_back(std::to_string(s + 1));
  claims.row_title = "Claim";
  claims.column_title = "Reseeded suite";
  claims.value_title = "1 supported, 0.5 mixed,\n0 not supported";
  claims.sequential = true;  // supported dark, mixed middle, not supported pale
  claims.mark_title = "verdict differs from\nthe master seed's";
  figures::HeatMapGroup group{"claims.json", {}};
  Json claim_rows = Json::array();
  int stable = 0, compared = 0, stable_unsupported = 0, supported_any = 0;
  std::string limited_ids, limit, pooled_ids;
  Json pooled_checks = Json::array();
  for (const auto& c : e.reseed_claims) {
    figures::HeatMapRow row{c.id, {}, {}};
    std::optional<dataset::ClaimVerdict> master;
    if (const auto& record = index.data().claims)
      for (const auto& r : record->claims)
        if (r.id == c.id) master = r.ours.verdict;
    int same = 0;
    for (const auto v : c.verdicts) {
      using dataset::ClaimVerdict;
      row.cells.push_back(v == ClaimVerdict::Supported      ? std::optional(1.0)
                          : v == ClaimVerdict::Mixed        ? std::optional(0.5)
                          : v == ClaimVerdict::NotSupported ? std::optional(0.0)
                                                            : std::nullopt);
      row.marked.push_back(master && v != *master);
      same += master && v == *master ? 1 : 0;
    }
    if (master) {
      ++compared;
      stable += same == n ? 1 : 0;
      stable_unsupported += same == n && *master != dataset::ClaimVerdict::Supported ? 1 : 0;
    }
    supported_any += c.supported;
    group.rows.push_back(std::move(row));
    claim_rows.push_back(
        {{"id", c.id},
         {"section", c.section},
         {"supported", c.supported},
         {"main", master ? std::string(dataset::kClaimVerdicts.name(*master)) : std::string(kNone)},
         {"same", master ? std::to_string(same) : std::string(kNone)},
         {"pooled",
          c.pooled ? std::string(dataset::kClaimVerdicts.name(*c.pooled)) : std::string(kNone)},
         {"limited", !c.per_reseed_limit.empty()}});
    if (!c.per_reseed_limit.empty()) {
      limited_ids += (limited_ids.empty() ? "" : ", ") + c.id;
      if (limit.empty()) limit = c.per_reseed_limit;
    }
    if (c.pooled) {
      pooled_ids += (pooled_ids.empty() ? "" : ", ") + c.id;
      for (const auto& k : c.pooled_checks)
        pooled_checks.push_back({{"claim", c.id},
                                 {"subject", k.subject},
                                 {"evidence", k.evidence},
                                 {"result", std::string(dataset::kCheckResults.name(k.result))}});
    }
  }
  claims.groups.push_back(std::move(group));
  figures.push_back({"extensions-reseed-claims", std::move(claims)});
  return {{"claims_stem", "extensions-reseed-claims"},
          {"claims", claim_rows},
          {"claim_count", e.reseed_claims.size()},
          {"has_main", compared > 0},
          {"stable", stable},
          {"stable_unsupported", stable_unsupported},
          {"none_supported", supported_any == 0 && !e.reseed_claims.empty()},
          {"supported_any", supported_any},
          {"verdicts", static_cast<int>(e.reseed_claims.size()) * n},
          {"compared", compared},
          {"has_limited", !limited_ids.empty()},
          {"limited_ids", limited_ids},
          {"limit", limit},
          {"has_pooled", !pooled_ids.empty()},
          {"pooled_ids", pooled_ids},
          {"pooled", e.reseed_summary.pooled},
          {"pooled_supported", e.reseed_summary.pooled_supported},
          {"pooled_checks", pooled_checks}};
}

}  // namespace

Json reseed_part(const Extensions& e, const DataIndex& index, std::vector<FigureJob>& figures) {
  std::string seeds;
  if (!e.reseeds.empty()) seeds = fmt::format("{}–{}", e.reseeds.front(), e.reseeds.back());
  Json out{{"suites", static_cast<int>(e.reseeds.size())},
           {"seeds", seeds},
           {"trials", e.reseed_trials}};
  out.update(reseed_marks(e, figures));
  out.update(reseed_claims(e, index, figures));
  return out;
}

}  // namespace vaup::report::extensions
