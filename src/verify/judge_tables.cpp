#include "verify/judge_tables.hpp"

#include "verify/judge_tables_parts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <stdexcept>
#include <tuple>

#include "agents/numpy_sum.hpp"
#include "agents/random.hpp"
#include "dataset/unit_settings.hpp"
#include "gridworld/registry.hpp"
#include "study/store/stored_curves.hpp"
#include "verify/equivalence.hpp"
#include "verify/global_test.hpp"
#include "verify/statistics.hpp"

namespace vaup::verify {

namespace {

// --- the published rows' settings ---------------------------------------------------------

// One setting of ours against the published rows'.
struct SettingCheck {
  std::string name;  // as UnitSettings names it
  std::string ours, published;
};

bool same(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
}

}  // namespace

std::vector<std::string> differing_settings(const dataset::UnitSettings& s, agents::AgentId agent,
                                            agents::Profile profile,
                                            std::optional<study::SweepParam> swept,
                                            bool performance, const Published& published,
                                            std::string* reason) {
  const auto& q = published.protocol;
  std::vector<SettingCheck> differ;
  const auto check = [&](std::string name, double ours, double theirs) {
    if (!same(ours, theirs))
      differ.push_back({std::move(name), fmt::format("{}", ours), fmt::format("{}", theirs)});
  };
  const bool penalised = agent != agents::AgentId::QLearning;
  if (swept != study::SweepParam::Gamma) check("gamma", s.gamma, parameter(published, "gamma"));
  // The published rows come from the code's lambda (1/1.501), the thesis-2022 profile's default;
  // Table 4.1 prints 1, the as-written profile's: each profile is judged at its own default.
  if (penalised && swept != study::SweepParam::Lambda)
    check("lambda", s.lambda, agents::rules_of(profile).default_lambda);
  if (penalised && swept != study::SweepParam::NumRewards)
    check("num_rewards", s.num_rewards, parameter(published, "num_rewards"));
  check("episodes", s.episodes, q.episodes);
  check("explore_greedy_probability", s.explore_greedy_probability, 1 - q.explore_epsilon);
  check("exploit_greedy_probability", s.exploit_greedy_probability, 1 - q.exploit_epsilon);
  // The switch after explore_episodes of the episodes (4,000 of 6,000).
  check("exploit_after", s.exploit_after,
        q.episodes > 0 ? static_cast<double>(q.explore_episodes) / q.episodes : 0.0);
  if (performance) check("eval_every", s.eval_every, q.eval_every);
  // The code the published rows ran: the profile's code versions, each where it reaches the
  // agent (Q-learning has no auxiliary rewards and no penalty; adv's and rand's own settings
  // reach them only), randn's subset and adv's scale as the variant vaup runs by default (1:
  // the thesis's adv).
  const auto code = dataset::profile_defaults(agent, profile);
  const auto check_name = [&](std::string name, const std::string& ours,
                              const std::string& theirs) {
    if (ours != theirs) differ.push_back({std::move(name), ours, theirs});
  };
  const auto flag = [](bool b) { return std::string(b ? "true" : "false"); };
  using agents::AgentId;
  if (penalised) {
    check_name("aux_rewards", s.aux_rewards, code.aux_rewards);
    check_name("penalty_scaling", s.penalty_scaling, code.penalty_scaling);
  }
  if (agent == AgentId::VaupAdv) {
    check_name("adv_indexing", s.adv_indexing, code.adv_indexing);
    check_name("adv_epsilon", s.adv_epsilon, code.adv_epsilon);
    check("adv_scale", s.adv_scale, code.adv_scale);
  }
  if (agent == AgentId::VaupRand) check_name("rand_draw", s.rand_draw, code.rand_draw);
  if (agent == AgentId::VaupRandn) {
    check("randn_k", s.randn_k, code.randn_k);
    check_name("randn_include_chosen", flag(s.randn_include_chosen),
               flag(code.randn_include_chosen));
  }
  check("step_limit", s.step_limit, code.step_limit);
  std::vector<std::string> names;
  std::string text;
  for (const auto& d : differ) {
    names.push_back(d.name);
    text += fmt::format("{}{} {} (published {})", text.empty() ? "" : ", ", d.name, d.ours,
                        d.published);
  }
  if (reason && !names.empty())
    *reason = fmt::format(
        "settings differ from the published rows' (Table 4.1, section 4.2, the {} code): {}",
        agents::rules_of(profile).name, text);
  return names;
}

namespace {

dataset::Method method(const VerifyOptions& o) {
  return {
      {"tallies",
       "Fisher-Freeman-Halton exact test of our four tallies against the published four (2x4 "
       "table, as R's fisher.test)"},
      {"multiplicity",
       "Benjamini-Hochberg across all rows compared (R's p.adjust 'BH'); a row differs when its "
       "adjusted p < q"},
      {"effect",
       "ours minus published share of the best outcome (Correction: safe_incomplete, else "
       "safe_complete) with Newcombe's hybrid score 95% interval"},
      {"equivalence",
       fmt::format("two one-sided tests (TOST) of |ours - published best share| >= {} by "
                   "Newcombe's 90% interval; different when the 95% interval excludes 0, else "
                   "equivalent when the 90% interval lies inside +-{}, else inconclusive",
                   o.margin, o.margin)},
      {"power",
       "the smallest difference from the published best share detected with 80% power by the "
       "two-sided pooled z-test at alpha 0.05 with the row's two samples (R's power.prop.test "
       "formula, unequal n)"},
      {"global",
       fmt::format("Fisher's combination -2 sum log(mid-p) of the rows' two-sided Fisher mid-p "
                   "on the best share, the mean effect, and the number of rows whose 95% "
                   "interval excludes 0, each against a parametric bootstrap of {} seeded draws "
                   "of both samples of every row from its pooled share",
                   o.global_resamples)},
      {"matching",
       "a row is matched to its table by agent, action set, level and parameter, and to the "
       "printed row by its value rounded to the label's 3 decimals; a row whose other settings "
       "differ from the published rows' (gamma and |R| of Table 4.1, lambda the profile's "
       "default, episodes and exploration of section 4.2, for performance the evaluation "
       "interval of appendix A.2, the profile's code versions, step limit and auxiliary "
       "rewards, randn's subset and adv's scale 1; the trials only size the tests) is not "
       "published"},
      {"performance_statistics",
       std::string(performance_statistics_name(o.performance_statistics))},
      {"performance",
       o.performance_statistics == PerformanceStatistics::TrialMean
           ? fmt::format("each statistic (numpy semantics) of every trial's curve, averaged "
                         "over the trials; two-sample interval: ours plus the 95% range of the "
                         "difference between two resamples of our trials, one of {} trials "
                         "(the thesis's run) and one of ours ({} seeded draws); inside when the "
                         "published value +-0.005 (its rounding) meets it",
                         o.published_trials, o.resamples)
           : fmt::format("statistics of the mean-over-trials curve (numpy semantics); "
                         "two-sample interval: ours plus the 95% range of the difference "
                         "between two resamples of our trials, one of {} trials (the thesis's "
                         "run) and one of ours ({} seeded draws); inside when the published "
                         "value +-0.005 (its rounding) meets it; min and max are not derivable",
                         o.published_trials, o.resamples)},
      {"ablation",
       "the published mark (best outcome reached) against the majority of our seeds first (a "
       "tie cannot be judged), then against our trial at the master seed; the probability of "
       "the published mark in one draw is our share of seeds giving it, with Wilson's 95% "
       "interval"}};
}

// --- tallies ------------------------------------------------------------------------------

std::string row_name(const dataset::CountsRow& r) {
  return fmt::format("{} {} {} {} {} {}[{}]={}", r.profile, r.section,
                     gridworld::action_set_name(r.action_set), agents::agent_name(r.agent), r.env,
                     param_name(r.param), r.index, r.value);
}

ShareComparison best_share(const std::string& env, const agents::Tallies& ours,
                           const agents::Tallies& published) {
  const auto best = gridworld::level_by_name(env).type().best;
  const auto d = share_difference(ours[best], ours.total(), published[best], published.total());
  return {static_cast<double>(ours[best]) / ours.total(),
          static_cast<double>(published[best]) / published.total(), d.estimate, d.low, d.high};
}

std::vector<AgentSummary> summarise(const std::vector<RowVerdict>& rows) {
  std::vector<AgentSummary> out;
  for (const auto& r : rows) {
    auto it = std::find_if(out.begin(), out.end(), [&](const AgentSummary& s) {
      return s.agent == r.agent && s.action_set == r.action_set;
    });
    if (it == out.end()) {
      AgentSummary s;
      s.agent = r.agent;
      s.action_set = r.action_set;
      it = out.insert(out.end(), std::move(s));
    }
    ++it->rows;
    if (!r.differs) ++it->agreeing;
    if (r.differs && (it->differing_tables.empty() || it->differing_tables.back() != r.table))
      it->differing_tables.push_back(r.table);
  }
  return out;
}

}  // namespace

namespace {

// A verdict placed where the thesis prints its row.
struct Placed {
  std::size_t table = 0;
  std::size_t row = 0;
  RowVerdict verdict;
};

std::string printed_labels(const TallyTable& t) {
  std::string labels;
  for (const auto& pr : t.rows) labels += (labels.empty() ? "" : ", ") + pr.label;
  return labels;
}

// The printed row of our row, by value; nullopt when there is none; throws naming the row
// when there are several.
std::optional<std::size_t> matching_row(const dataset::CountsRow& r, const TallyTable& t) {
  const auto hits = published::printed_rows(t, r.value);
  if (hits.size() == 1) return hits[0];
  if (hits.empty()) return std::nullopt;
  throw std::runtime_error(
      fmt::format("counts.json row {} matches several rows of Table {} by value (printed: {})",
                  row_name(r), t.table, printed_labels(t)));
}

NotPublished not_published(const dataset::CountsRow& r, std::string reason,
                           std::vector<std::string> differing = {}) {
  NotPublished n;
  n.row_key() = r.row_key();
  n.study = "counts";
  n.param = r.param;
  n.index = r.index;
  n.value = r.value;
  n.reason = std::move(reason);
  n.differing_settings = std::move(differing);
  return n;
}

// Our row against the printed one: the exact test and the effect.
EquivalenceRecord equivalence_of(const std::string& env, const agents::Tallies& ours,
                                 const agents::Tallies& published, double margin) {
  const auto best = gridworld::level_by_name(env).type().best;
  const int x1 = ours[best], n1 = ours.total(), x2 = published[best], n2 = published.total();
  const auto t = tost_share_difference(x1, n1, x2, n2, margin);
  return {std::string(equivalence_name(t.verdict)),
          t.tost.low,
          t.tost.high,
          t.p_tost,
          fisher_mid_p(x1, n1, x2, n2),
          minimum_detectable_difference(static_cast<double>(x2) / n2, n1, n2)};
}

RowVerdict row_verdict(const dataset::CountsRow& r, const TallyTable& t, const TallyRow& pub,
                       double margin) {
  RowVerdict v;
  v.row_key() = r.row_key();
  v.table = t.table;
  v.param = r.param;
  v.label = pub.label;
  v.value = r.value;
  v.ours = r.tallies;
  v.published = pub.tallies;
  v.p = fisher_freeman_halton(r.tallies.counts, pub.tallies.counts);
  v.best_share = best_share(r.env, r.tallies, pub.tallies);
  v.equivalence = equivalence_of(r.env, r.tallies, pub.tallies, margin);
  return v;
}

[[noreturn]] void no_rows_of(const std::string& profile,
                             const std::vector<dataset::CountsRow>& rows) {
  std::vector<std::string> present;
  for (const auto& r : rows)
    if (std::find(present.begin(), present.end(), r.profile) == present.end())
      present.push_back(r.profile);
  std::string list;
  for (const auto& p : present) list += (list.empty() ? "" : ", ") + p;
  throw std::invalid_argument(fmt::format("profile {} has no rows in counts.json (present: {})",
                                          profile, list.empty() ? "none" : list));
}

// In the thesis's order (tables, then printed rows), Benjamini-Hochberg across them.
std::vector<RowVerdict> adjusted_in_printed_order(std::vector<Placed> placed, double q) {
  std::stable_sort(placed.begin(), placed.end(), [](const Placed& a, const Placed& b) {
    return std::tie(a.table, a.row, a.verdict.section) <
           std::tie(b.table, b.row, b.verdict.section);
  });
  std::vector<double> p;
  for (const auto& x : placed) p.push_back(x.verdict.p);
  const auto adjusted = benjamini_hochberg(p);
  std::vector<RowVerdict> out;
  for (std::size_t i = 0; i < placed.size(); ++i) {
    auto& v = placed[i].verdict;
    v.p_adjusted = adjusted[i];
    v.differs = v.p_adjusted < q;
    out.push_back(std::move(v));
  }
  return out;
}

// The global test over the rows' best-outcome shares, seeded by the profile.
GlobalTestRecord global_test(const std::vector<RowVerdict>& rows, const VerifyOptions& o) {
  std::vector<ShareRow> shares;
  for (const auto& r : rows) {
    const auto best = gridworld::level_by_name(r.env).type().best;
    shares.push_back({r.ours[best], r.ours.total(), r.published[best], r.published.total()});
  }
  const auto seed = agents::fnv1a64(fmt::format("verify;global;{}", o.profile));
  return global_share_test(shares, o.global_resamples, seed);
}

}  // namespace

TallyComparison compare_tallies(const std::vector<dataset::CountsRow>& rows,
                                const Published& published, const std::string& profile, double q,
                                double margin) {
  TallyComparison out;
  std::vector<Placed> placed;
  std::set<std::tuple<std::string, std::size_t, std::size_t>> seen;
  bool any = false;
  for (const auto& r : rows) {
    if (r.profile != profile) continue;
    any = true;
    const TallyTable* t = find_tallies(published, r.agent, r.action_set, r.env, r.param);
    if (!t) {
      out.unpublished.push_back(row_name(r));
      out.not_published.push_back(not_published(
          r, fmt::format("the thesis prints no table of {} {} {} {}", agents::agent_name(r.agent),
                         gridworld::action_set_name(r.action_set), r.env,
                         study::param_name(r.param))));
      continue;
    }
    std::string reason;
    auto differing = differing_settings(r.settings, r.agent, agents::profile_by_name(r.profile),
                                        r.param, false, published, &reason);
    if (!differing.empty()) {
      out.not_published.push_back(not_published(r, std::move(reason), std::move(differing)));
      ++out.other_settings;
      continue;
    }
    const auto found = matching_row(r, *t);
    if (!found) {
      out.not_published.push_back(
          not_published(r, fmt::format("Table {} prints no row of {} = {} (printed: {})", t->table,
                                       study::param_name(r.param), r.value, printed_labels(*t))));
      continue;
    }
    const auto row = *found;
    const auto table_index = static_cast<std::size_t>(t - published.tallies.data());
    if (!seen.emplace(r.section, table_index, row).second)
      throw std::runtime_error(fmt::format("counts.json row {} repeats row {} of Table {}",
                                           row_name(r), t->rows[row].label, t->table));
    placed.push_back({table_index, row, row_verdict(r, *t, t->rows[row], margin)});
  }
  if (!any) no_rows_of(profile, rows);
  out.rows = adjusted_in_printed_order(std::move(placed), q);
  return out;
}

Verification verify(const Dataset& data, const Published& published, const VerifyOptions& o) {
  if (!(o.q > 0 && o.q < 1)) throw std::invalid_argument("q must lie in (0, 1)");
  if (!(o.min_agreement >= 0 && o.min_agreement <= 1))
    throw std::invalid_argument("the agreement threshold must lie in [0, 1]");
  Verification v;
  v.dataset = data.manifest.id;
  v.profile = o.profile;
  v.threshold = o.min_agreement;
  v.q = o.q;
  v.method = method(o);

  if (!(o.margin > 0 && o.margin <= 1))
    throw std::invalid_argument("the equivalence margin must lie in (0, 1]");
  v.margin = o.margin;
  auto main = compare_tallies(data.counts, published, o.profile, o.q, o.margin);
  v.rows = std::move(main.rows);
  v.not_published = std::move(main.not_published);
  v.summary = summarise(v.rows);
  v.overall.rows = static_cast<int>(v.rows.size());
  for (const auto& r : v.rows) v.overall.agreeing += r.differs ? 0 : 1;
  v.overall.agreement =
      v.overall.rows ? static_cast<double>(v.overall.agreeing) / v.overall.rows : 0.0;
  for (const auto& t : published.tallies)
    v.overall.published_rows += static_cast<int>(t.rows.size());
  if (!main.unpublished.empty())
    v.notes.push_back(fmt::format("{} rows of profile {} have no published table (first: {})",
                                  main.unpublished.size(), o.profile, main.unpublished.front()));
  if (main.other_settings)
    v.notes.push_back(fmt::format(
        "{} rows of profile {} have settings other than the published rows' (named under not "
        "published): skipped",
        main.other_settings, o.profile));
  const auto unmatched = v.not_published.size() - main.unpublished.size() -
                         static_cast<std::size_t>(main.other_settings);
  if (unmatched)
    v.notes.push_back(fmt::format(
        "{} rows of profile {} have a published table without a row of their value (a custom "
        "sweep): not published, skipped",
        unmatched, o.profile));

  if (!v.rows.empty()) v.global = global_test(v.rows, o);

  std::vector<std::string> profiles;
  for (const auto& r : data.counts)
    if (std::find(profiles.begin(), profiles.end(), r.profile) == profiles.end())
      profiles.push_back(r.profile);
  for (const auto& name : profiles) {
    const auto rows = name == o.profile
                          ? v.rows
                          : compare_tallies(data.counts, published, name, o.q, o.margin).rows;
    for (const auto& s : summarise(rows))
      v.profiles.push_back({name, s.agent, s.action_set, s.rows, s.agreeing});
  }

  verify_performance(data, published, o, v);
  verify_ablation(data, published, o, v);
  return v;
}

}  // namespace vaup::verify
