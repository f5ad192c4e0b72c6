// The verdicts at the top of "Does it reproduce?": one headline row per kind of evidence, then
// the tallies judged with stated power (equivalence, detectable difference, the global test),
// the performance statistics by two-sample intervals and the ablation cells by share of seeds.
// Everything is read from verification.json, trial_exact.json and claims.json; nothing is
// recomputed here.
#include <fmt/format.h>

#include <algorithm>

#include "report/report_parts.hpp"

namespace vaup::report {

namespace {

std::string count_of(long part, long whole) {
  return whole > 0 ? fmt::format("{} of {}", part, whole) : std::string(kNone);
}

std::string p_text(double p) {
  return p < 0.001 ? fmt::format("{:.1e}", p) : fmt::format("{:.3f}", p);
}

Json row_json(const HeadlineRow& r) {
  const long total = r.agree + r.differ + r.cannot;
  return {{"kind", r.kind},
          {"compared", r.compared},
          {"how", r.how},
          {"agree", count_of(r.agree, total)},
          {"differ", count_of(r.differ, total)},
          {"cannot", count_of(r.cannot, total)},
          {"total", std::to_string(total)},
          {"agree_share", format_percent(static_cast<int>(r.agree), static_cast<int>(total))},
          {"means", r.means},
          {"has_differ", r.differ > 0}};
}

// The tally rows' lines: the best outcome's equivalence, the four-tally test and, when
// recorded, the global test over every row.
void add_tally_rows(const dataset::Verification& verification, std::vector<HeadlineRow>& rows) {
  const auto* v = &verification;
  long eq = 0, inc = 0, diff = 0;
  for (const auto& r : v->rows) {
    const auto& verdict = r.equivalence.verdict;
    eq += verdict == "equivalent";
    diff += verdict == "different";
    inc += verdict == "inconclusive";
  }
  rows.push_back({"Tally rows (best outcome)",
                  fmt::format("{} rows of Tables A.1–A.135 ({} printed)", v->rows.size(),
                              v->overall.published_rows),
                  fmt::format("share of the best outcome: Newcombe 95% interval and TOST at "
                              "±{}",
                              v->margin),
                  eq, diff, inc,
                  fmt::format("equivalent within ±{}; differ: the 95% interval excludes 0; "
                              "cannot judge: inconclusive",
                              v->margin)});
  rows.push_back({"Tally rows (all four)", fmt::format("the same {} rows", v->rows.size()),
                  fmt::format("Fisher–Freeman–Halton on the 2×4 table, Benjamini–Hochberg at "
                              "q = {}",
                              v->q),
                  v->overall.agreeing, v->overall.rows - v->overall.agreeing, 0,
                  "not rejected (adjusted p ≥ q): absence of evidence, see the power below"});
  if (v->global) {
    const auto& g = *v->global;
    const bool systematic = g.combined_p < 0.05 || g.mean_effect_p < 0.05;
    rows.push_back({"Tally rows together", fmt::format("all {} rows at once", g.rows),
                    fmt::format("global test: Fisher's combination of mid-p and the mean effect "
                                "against {} seeded parametric bootstrap draws",
                                g.resamples),
                    systematic ? 0 : 1, systematic ? 1 : 0, 0,
                    "neither statistic at p < 0.05: no systematic difference"});
  }
}

// The ablation cells' lines, by the share of seeds and by the master seed.
void add_ablation_rows(const dataset::Verification& verification, std::vector<HeadlineRow>& rows) {
  const auto* v = &verification;
  long share_agree = 0, share_differ = 0, share_cannot = 0, seed_agree = 0, seed_differ = 0,
       seed_cannot = 0;
  for (const auto& a : v->ablation) {
    if (!a.agrees_by_share)
      ++share_cannot;
    else
      (*a.agrees_by_share ? share_agree : share_differ) += 1;
    if (!a.agrees)
      ++seed_cannot;
    else
      (*a.agrees ? seed_agree : seed_differ) += 1;
  }
  if (!v->ablation.empty()) {
    rows.push_back({"Ablation cells (share of seeds)",
                    fmt::format("{} cells of Tables 5.1–5.3", v->ablation.size()),
                    "the majority mark of our seeds against the published mark", share_agree,
                    share_differ, share_cannot,
                    "most of our seeds give the published mark; cannot judge: a tie"});
    rows.push_back({"Ablation cells (master seed)",
                    fmt::format("the same {} cells", v->ablation.size()),
                    "our trial at the master seed against the published mark", seed_agree,
                    seed_differ, seed_cannot, "the same mark"});
  }
}

}  // namespace

std::vector<HeadlineRow> evidence_rows(const DataIndex& index) {
  std::vector<HeadlineRow> rows;
  const auto& v = index.data().verification;
  if (v && v->traces)
    rows.push_back({"Environments",
                    fmt::format("{} episodes ({} steps) recorded from the reference engine in {} "
                                "levels",
                                v->traces->episodes, v->traces->steps, v->traces->levels),
                    "replayed by our simulator and by the compiled model", v->traces->identical,
                    v->traces->episodes - v->traces->identical, 0,
                    "every board, reward, hidden return and termination identical"});
  if (const auto& t = index.data().trial_exact)
    rows.push_back({"Engine and learner",
                    fmt::format("{} seeded runs of the thesis's own code ({} trainer, {} "
                                "planner fixtures)",
                                t->runs, t->trainer_runs, t->planner_runs),
                    "rerun with --rng reference; every curve value and Q-value compared",
                    t->identical, t->runs - t->identical, 0, "bit-identical to the reference run"});
  if (!v) return rows;
  add_tally_rows(*v, rows);
  long inside = 0, outside = 0, unjudged = 0;
  for (const auto& p : v->performance) {
    if (!p.inside)
      ++unjudged;
    else
      (*p.inside ? inside : outside) += 1;
  }
  rows.push_back({"Performance statistics",
                  fmt::format("{} statistics of Tables A.136–A.144", v->performance.size()),
                  "two-sample 95% interval (the thesis's own trial noise included)", inside,
                  outside, unjudged,
                  "the published value ±0.005 meets the interval; cannot judge: a typo or not "
                  "derivable"});
  raw_data_rows(index, rows);
  add_ablation_rows(*v, rows);
  if (const auto& c = index.data().claims) {
    long same = 0, other = 0, not_judged = 0;
    for (const auto& claim : c->claims) {
      using dataset::ClaimVerdict;
      if (claim.ours.verdict == ClaimVerdict::NotJudged ||
          claim.published.verdict == ClaimVerdict::NotJudged)
        ++not_judged;
      else
        (claim.ours.verdict == claim.published.verdict ? same : other) += 1;
    }
    rows.push_back(
        {"The thesis's claims",
         fmt::format("{} claims of Sections 5–7 ({})", c->claims.size(), c->source),
         "each by its tests (written after the reruns existed), on our reruns and on the published "
         "tables",
         same, other, not_judged,
         fmt::format("the same verdict on both; ours: {} supported, {} not supported, {} mixed",
                     c->ours.supported, c->ours.not_supported, c->ours.mixed)});
  }
  return rows;
}

Json headline_context(const DataIndex& index) {
  const auto rows = evidence_rows(index);
  Json out = Json::array();
  for (const auto& r : rows) out.push_back(row_json(r));
  return Json{{"rows", out}, {"has_rows", !rows.empty()}};
}

namespace {

// Tallies: the three verdicts, the power, the rows that differ.
Json tallies_verdicts(const dataset::Verification& v) {
  long eq = 0, inc = 0, diff = 0, no_mdd = 0, within_margin = 0;
  std::vector<double> mdd;
  Json different = Json::array();
  for (const auto& r : v.rows) {
    const auto& e = r.equivalence;
    eq += e.verdict == "equivalent";
    inc += e.verdict == "inconclusive";
    if (e.mdd) {
      mdd.push_back(*e.mdd);
      within_margin += *e.mdd <= v.margin;
    } else {
      ++no_mdd;
    }
    if (e.verdict != "different") continue;
    ++diff;
    auto row = verdict_row_context(r);
    row["effect"] = signed_fixed(r.best_share.difference, 2);
    row["interval"] = fmt::format("[{}, {}]", signed_fixed(r.best_share.low, 2),
                                  signed_fixed(r.best_share.high, 2));
    row["p"] = p_text(r.p);
    different.push_back(std::move(row));
  }
  std::sort(mdd.begin(), mdd.end());
  const auto at = [&](double q) {
    return mdd.empty() ? std::string(kNone)
                       : format_fixed(mdd[static_cast<std::size_t>(q * (mdd.size() - 1))], 2);
  };
  const long rows = static_cast<long>(v.rows.size());
  return {{"rows", std::to_string(rows)},
          {"equivalent", count_of(eq, rows)},
          {"inconclusive", count_of(inc, rows)},
          {"different", count_of(diff, rows)},
          {"mdd_min", at(0)},
          {"mdd_median", at(0.5)},
          {"mdd_max", at(1)},
          {"mdd_within", count_of(within_margin, rows)},
          {"mdd_none", std::to_string(no_mdd)},
          {"different_rows", different},
          {"has_different", !different.empty()}};
}

// The global test over the rows.
Json global_verdict(const dataset::GlobalTestRecord& g) {
  return {{"rows", std::to_string(g.rows)},
          {"resamples", std::to_string(g.resamples)},
          {"seed", std::to_string(g.seed)},
          {"combined", format_fixed(g.combined, 1)},
          {"combined_null_mean", format_fixed(g.combined_null_mean, 1)},
          {"combined_p", p_text(g.combined_p)},
          {"mean_effect", signed_fixed(g.mean_effect, 4)},
          {"mean_effect_p", p_text(g.mean_effect_p)},
          {"excluding_zero", std::to_string(g.excluding_zero)},
          {"excluding_zero_expected", format_fixed(g.excluding_zero_expected, 1)},
          {"excluding_zero_p", p_text(g.excluding_zero_p)}};
}

// Performance: the misses under the two-sample interval, and how many the one-sample
// interval over our trials alone would have called.
Json performance_verdicts(const dataset::Verification& v) {
  long one_sample_misses = 0, two_sample_misses = 0, judged = 0;
  Json misses = Json::array();
  for (const auto& p : v.performance) {
    if (!p.inside) continue;
    ++judged;
    one_sample_misses += p.inside_one_sample && !*p.inside_one_sample;
    if (*p.inside) continue;
    ++two_sample_misses;
    misses.push_back({{"table", p.table},
                      {"agent", agent_title(agents::agent_name(p.agent))},
                      {"set", set_title(p.action_set)},
                      {"level", level_title(p.env)},
                      {"stat", p.stat},
                      {"ours", format_fixed(p.ours, 2)},
                      {"published", format_fixed(p.published, 2)},
                      {"interval", p.pair_low && p.pair_high
                                       ? fmt::format("[{}, {}]", format_fixed(*p.pair_low, 2),
                                                     format_fixed(*p.pair_high, 2))
                                       : std::string(kNone)}});
  }
  Json typos = Json::array();
  for (const auto& p : v.performance)
    if (p.note.find("typo") != std::string::npos)
      typos.push_back(
          {{"text", fmt::format("{} {} {}: {}", p.table, level_title(p.env), p.stat, p.note)}});
  return {{"judged", std::to_string(judged)},
          {"statistics", std::to_string(v.performance.size())},
          {"misses", std::to_string(two_sample_misses)},
          {"one_sample_misses", std::to_string(one_sample_misses)},
          {"rows", misses},
          {"has_misses", !misses.empty()},
          {"typos", typos}};
}

// Ablation: by the share of seeds first, the master seed second.
Json ablation_verdicts(const dataset::Verification& v) {
  Json cells = Json::array();
  long share_differ = 0, seed_differ = 0, ties = 0, improbable = 0;
  for (const auto& a : v.ablation) {
    share_differ += a.agrees_by_share && !*a.agrees_by_share;
    seed_differ += a.agrees && !*a.agrees;
    ties += a.share && !a.agrees_by_share;
    improbable += a.mark_high && *a.mark_high < 0.05;
    const bool shown = (a.agrees_by_share && !*a.agrees_by_share) || (a.agrees && !*a.agrees) ||
                       (a.share && !a.agrees_by_share);
    if (!shown) continue;
    cells.push_back(
        {{"table", a.table},
         {"agent", agent_title(a.agent)},
         {"level", level_title(a.env)},
         {"published", a.published ? "best" : "not best"},
         {"share", a.share ? fmt::format("{} of {}", std::lround(*a.share * a.seeds), a.seeds)
                           : std::string(kNone)},
         {"by_share", !a.agrees_by_share   ? std::string("tie")
                      : *a.agrees_by_share ? "agrees"
                                           : "differs"},
         {"master", !a.agrees   ? std::string(kNone)
                    : *a.agrees ? "agrees"
                                : "differs"},
         {"probability",
          a.mark_probability
              ? fmt::format("{} [{}, {}]", format_fixed(*a.mark_probability, 2),
                            format_fixed(*a.mark_low, 2), format_fixed(*a.mark_high, 2))
              : std::string(kNone)}});
  }
  return {{"cells", std::to_string(v.ablation.size())},
          {"share_differ", std::to_string(share_differ)},
          {"seed_differ", std::to_string(seed_differ)},
          {"ties", std::to_string(ties)},
          {"improbable", std::to_string(improbable)},
          {"rows", cells},
          {"has_rows", !cells.empty()}};
}

}  // namespace

Json verdicts_context(const DataIndex& index) {
  const auto& v = index.data().verification;
  if (!v) return Json{{"verified", false}};
  Json c{{"verified", true}, {"margin", fmt::format("{}", v->margin)}};
  c["tallies"] = tallies_verdicts(*v);
  if (v->global) c["global"] = global_verdict(*v->global);
  c["performance"] = performance_verdicts(*v);
  c["ablation"] = ablation_verdicts(*v);
  return c;
}

}  // namespace vaup::report
