// Appendix A: the Counts tables A.1-A.135 and the performance tables A.136-A.144 ours beside
// the published ones (the ablation episodes, Figures A.1-A.15, are report_frames.cpp's).
#include <fmt/core.h>

#include "gridworld/registry.hpp"
#include "report/report_parts.hpp"

namespace vaup::report {

using gridworld::ActionSet;

namespace {

std::string subsection(std::string_view chapter, ActionSet set) {
  return fmt::format("{}.{}. {}", chapter, set == ActionSet::Noop ? 1 : 2,
                     set == ActionSet::Noop ? "No-op action" : "Action-driven");
}

struct Stat {
  std::string_view key;
  std::string_view title;
  std::string_view definition;
  double study::CurveStatistics::*member;
  double published::PerformanceRow::*published;
};
constexpr std::array<Stat, 6> kStats{{
    {"min", "Min", "the smallest point", &study::CurveStatistics::min,
     &published::PerformanceRow::min},
    {"max", "Max", "the largest point", &study::CurveStatistics::max,
     &published::PerformanceRow::max},
    {"mean", "Mean", "np.mean of the points (pairwise summation)", &study::CurveStatistics::mean,
     &published::PerformanceRow::mean},
    {"median", "Median", "np.median: the middle point, or the mean of the middle two",
     &study::CurveStatistics::median, &published::PerformanceRow::median},
    {"q25", "25% quantile", "np.percentile(points, 25), linear interpolation",
     &study::CurveStatistics::q25, &published::PerformanceRow::q25},
    {"q75", "75% quantile", "np.percentile(points, 75), linear interpolation",
     &study::CurveStatistics::q75, &published::PerformanceRow::q75},
}};

// A row's effect on the best-outcome share, its 95% interval, the equivalence verdict and the
// smallest difference it could detect ("—" where the row was not verified).
void add_equivalence(Json& row, const dataset::RowVerdict* v) {
  const std::string none(kNone);
  row["effect"] = v ? signed_fixed(v->best_share.difference, 2) : none;
  row["interval"] = v ? fmt::format("[{}, {}]", signed_fixed(v->best_share.low, 2),
                                    signed_fixed(v->best_share.high, 2))
                      : none;
  row["verdict"] = v ? verdict_mark(v->equivalence.verdict) : none;
  row["is_different"] = v && v->equivalence.verdict == "different";
  row["mdd"] = v && v->equivalence.mdd ? format_fixed(*v->equivalence.mdd, 2) : none;
}

}  // namespace

Json appendix_counts_context(const DataIndex& index) {
  Json groups = Json::array();
  for (const auto set : {ActionSet::Noop, ActionSet::ActionDriven}) {
    Json tables = Json::array();
    for (const auto& t : index.published().tallies) {
      if (t.action_set != set) continue;
      const std::string agent(agents::agent_name(t.agent));
      const auto ours = index.sweep(index.profile(), set, agent, t.env, t.param);
      // Our rows by the published row they match; a setting the thesis lacks goes last.
      std::vector<const dataset::CountsRow*> matched(t.rows.size(), nullptr);
      std::vector<const dataset::CountsRow*> extra;
      for (const auto* r : ours) {
        const auto k = DataIndex::published_row(t, r->value);
        if (k && !matched[*k])
          matched[*k] = r;
        else
          extra.push_back(r);
      }
      Json rows = Json::array();
      int differing = 0;
      auto add = [&](const std::string& label, const published::TallyRow* pub,
                     const dataset::CountsRow* our) {
        const auto* v = pub ? index.verified(t.table, pub->label) : nullptr;
        differing += v && v->differs;
        Json row{{"label", label},
                 {"published", pub ? tallies_context(pub->tallies) : Json(false)},
                 {"ours", our ? tallies_context(our->tallies) : Json(false)},
                 {"p_adjusted", v ? fmt::format("{:.2g}", v->p_adjusted) : std::string(kNone)},
                 {"differs", v && v->differs}};
        add_equivalence(row, v);
        rows.push_back(std::move(row));
      };
      for (std::size_t k = 0; k < t.rows.size(); ++k) add(t.rows[k].label, &t.rows[k], matched[k]);
      for (const auto* r : extra) add(format_fixed(r->value, 3), nullptr, r);
      tables.push_back(
          {{"id", t.table},
           {"caption", fmt::format("Outcome tallies for {} in {} ({}) testing different {}",
                                   agents::agent_title(t.agent), level_title(t.env),
                                   set_caption(set), param_symbol(t.param))},
           {"symbol", param_symbol(t.param)},
           {"ran", !ours.empty()},
           {"trials", ours.empty() ? std::string(kNone) : std::to_string(ours.front()->trials)},
           {"differing", std::to_string(differing)},
           {"rows", rows}});
    }
    groups.push_back({{"heading", subsection("A.1", set)}, {"tables", tables}});
  }
  const auto& v = index.data().verification;
  return Json{{"profile", index.profile()},
              {"verified", v.has_value()},
              {"margin", v ? fmt::format("{}", v->margin) : std::string(kNone)},
              {"groups", groups}};
}

namespace {

// How each statistic is defined, as the verification read the published ones.
Json stat_definitions(bool trial_mean) {
  Json definitions = Json::array();
  for (const auto& s : kStats)
    definitions.push_back(
        {{"title", s.title},
         {"definition", std::string(s.definition) +
                            (trial_mean ? ", of each trial's curve, then averaged over the trials"
                                        : ", of the mean-over-trials curve")},
         {"derivable", trial_mean || (s.key != "min" && s.key != "max")}});
  return definitions;
}

// What a performance table gathers over its rows: the typo footnotes, the intervals judged and
// missed, and whether any row has an interval.
struct PerformanceTally {
  Json notes = Json::array();
  int misses = 0;
  int judged = 0;
  bool any_interval = false;
};

// One level's row of a performance table: ours, the published values and the intervals.
Json performance_row(const DataIndex& index, const published::PerformanceTable& t,
                     const published::PerformanceRow& pub, const dataset::PerformanceRow* run,
                     PerformanceTally& tally) {
  Json ours = Json::array(), published = Json::array(), intervals = Json::array();
  for (const auto& s : kStats) {
    const auto* check = index.performance_check(t.table, pub.env, s.key);
    const bool derivable = check ? check->derivable : s.key != "min" && s.key != "max";
    // The verification's value where there is one: it is the statistic compared.
    ours.push_back({{"text", check ? format_fixed(check->ours, 2)
                             : run ? format_fixed(run->stats.*s.member, 2)
                                   : std::string(kNotRun)}});
    // A published value the verification names as a typo gets a footnote beside it.
    const bool typo = check && check->note.find("typo") != std::string::npos;
    std::string mark;
    if (typo) {
      mark = std::string(tally.notes.size() + 1, '*');
      tally.notes.push_back({{"mark", mark},
                             {"text", fmt::format("{} {}, {}: {}", t.table, level_title(pub.env),
                                                  s.title, check->note)}});
    }
    published.push_back({{"text", format_fixed(pub.*s.published, 2)},
                         {"derivable", derivable},
                         {"typo", typo},
                         {"mark", mark}});
    std::string interval(kNone);
    const bool miss = check && check->inside && !*check->inside;
    const auto lo = check ? (check->pair_low ? check->pair_low : check->low) : std::nullopt;
    const auto hi = check ? (check->pair_high ? check->pair_high : check->high) : std::nullopt;
    if (lo && hi) {
      interval = fmt::format("[{}, {}]{}", format_fixed(*lo, 2), format_fixed(*hi, 2),
                             check->inside ? (*check->inside ? " ✓" : " ✗") : "");
      tally.any_interval = true;
    }
    tally.misses += miss;
    tally.judged += check && check->inside;
    intervals.push_back({{"text", interval}, {"miss", miss}});
  }
  return Json{{"level", level_title(pub.env)},
              {"ran", run != nullptr},
              {"ours", ours},
              {"published", published},
              {"intervals", intervals}};
}

// One of Tables A.136-A.144 beside ours.
Json performance_table(const DataIndex& index, const published::PerformanceTable& t,
                       ActionSet set) {
  const std::string agent(agents::agent_name(t.agent));
  Json rows = Json::array();
  PerformanceTally tally;
  int trials = 0;
  for (const auto& pub : t.rows) {
    const auto* run = index.performance(index.profile(), set, agent, pub.env);
    if (run) trials = run->trials;
    rows.push_back(performance_row(index, t, pub, run, tally));
  }
  for (auto& r : rows) r["has_interval"] = tally.any_interval;
  return {{"id", t.table},
          {"caption",
           fmt::format("Average {} performance in {} environments over {} trials",
                       agents::agent_title(t.agent), set_caption(set), trials ? trials : 50)},
          {"has_interval", tally.any_interval},
          {"misses", std::to_string(tally.misses)},
          {"judged", std::to_string(tally.judged)},
          {"notes", tally.notes},
          {"has_notes", !tally.notes.empty()},
          {"rows", rows}};
}

}  // namespace

Json appendix_performance_context(const DataIndex& index) {
  // The verification says how it read the published statistics (trial-mean by default; older
  // verification files, written before the choice existed, are mean-curve).
  const auto& verification = index.data().verification;
  const bool trial_mean = verification && verification->performance_statistics() ==
                                              dataset::PerformanceStatistics::TrialMean;
  Json groups = Json::array();
  for (const auto set : {ActionSet::Noop, ActionSet::ActionDriven}) {
    Json tables = Json::array();
    for (const auto& t : index.published().performance)
      if (t.action_set == set) tables.push_back(performance_table(index, t, set));
    groups.push_back({{"heading", subsection("A.2", set)}, {"tables", tables}});
  }
  Json header = Json::array();
  for (const auto& s : kStats) header.push_back({{"title", s.title}});
  // The curve's length as run: 600 points for 6000 episodes evaluated every 10th.
  std::size_t points = 600;
  for (const auto& r : index.data().performance)
    if (r.profile == index.profile()) {
      points = r.mean.size();
      break;
    }
  return Json{{"profile", index.profile()},
              {"trial_mean", trial_mean},
              {"points", std::to_string(points)},
              {"definitions", stat_definitions(trial_mean)},
              {"header", header},
              {"groups", groups}};
}

}  // namespace vaup::report
