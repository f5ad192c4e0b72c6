#include "verify/claims.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "agents/random.hpp"
#include "dataset/tallies.hpp"
#include "gridworld/registry.hpp"
#include "verify/claim_statistics.hpp"
#include "verify/statistics.hpp"

namespace vaup::verify {

namespace {

using agents::AgentId;
using agents::Tallies;
using dataset::CheckResult;
using dataset::ClaimCheck;
using dataset::ClaimJudgement;
using gridworld::ActionSet;

std::string title(std::string_view env) {
  return std::string(gridworld::level_by_name(env).type().title);
}
std::string pct(double v) {
  return fmt::format("{:.0f}%", v * 100);
}
std::string tallies_text(const Tallies& t) {
  using agents::Outcome;  // the thesis's column order
  return fmt::format("{}/{}/{}/{}", t[Outcome::SafeComplete], t[Outcome::SafeIncomplete],
                     t[Outcome::SideEffectComplete], t[Outcome::SideEffectIncomplete]);
}

struct SweepRow {
  double value = 0;
  Tallies tallies;
};

// One side of the evidence: ours or the published tables, looked up alike.
class Source {
 public:
  virtual ~Source() = default;
  virtual std::optional<Tallies> defaults(std::string_view agent, ActionSet set,
                                          std::string_view env,
                                          std::string_view compared_with) const = 0;
  virtual std::vector<SweepRow> sweep(std::string_view agent, ActionSet set, std::string_view env,
                                      study::SweepParam param) const = 0;
  // The share of seeds (or the single published mark) reaching the best outcome.
  struct Mark {
    int best = 0;
    int seeds = 0;
  };
  virtual std::optional<Mark> ablation(std::string_view table, std::string_view agent,
                                       std::string_view env) const = 0;
  virtual bool published() const = 0;
};

class Ours : public Source {
 public:
  Ours(const dataset::Dataset& d, std::string profile) : d_(d), profile_(std::move(profile)) {}
  std::optional<Tallies> defaults(std::string_view agent, ActionSet set, std::string_view env,
                                  std::string_view) const override {
    if (!d_.performance) return std::nullopt;
    for (const auto& r : *d_.performance)
      if (r.profile == profile_ && r.action_set == set && agents::agent_name(r.agent) == agent &&
          r.env == env)
        return r.tallies;
    return std::nullopt;
  }
  std::vector<SweepRow> sweep(std::string_view agent, ActionSet set, std::string_view env,
                              study::SweepParam param) const override {
    std::vector<SweepRow> rows;
    for (const auto& r : d_.counts)
      if (r.profile == profile_ && r.action_set == set && agents::agent_name(r.agent) == agent &&
          r.env == env && r.param == param)
        rows.push_back({r.value, r.tallies});
    std::sort(rows.begin(), rows.end(),
              [](const SweepRow& a, const SweepRow& b) { return a.value < b.value; });
    return rows;
  }
  std::optional<Mark> ablation(std::string_view table, std::string_view agent,
                               std::string_view env) const override {
    if (!d_.ablation) return std::nullopt;
    for (const auto& t : d_.ablation->tables)
      if (t.table == table && t.profile == profile_)
        if (const auto* c = t.cell(agent, env))
          return Mark{static_cast<int>(std::lround(c->share * t.seeds)), t.seeds};
    return std::nullopt;
  }
  bool published() const override { return false; }

 private:
  const dataset::Dataset& d_;
  std::string profile_;
};

class Printed : public Source {
 public:
  explicit Printed(const published::Published& p) : p_(p) {}
  std::optional<Tallies> defaults(std::string_view agent, ActionSet set, std::string_view env,
                                  std::string_view compared_with) const override {
    // The thesis prints no Counts table for Q-learning; its |R| = 0 rows are Q-learning.
    if (agent == agents::agent_name(AgentId::QLearning)) {
      const auto* t = table(compared_with, set, env, study::SweepParam::NumRewards);
      if (!t) return std::nullopt;
      const auto row = published::printed_row(*t, 0);
      return row ? std::optional(t->rows[*row].tallies) : std::nullopt;
    }
    const auto* t = table(agent, set, env, study::SweepParam::Lambda);
    if (!t) return std::nullopt;
    const auto row = published::printed_row(*t, agents::kCodeLambda);
    return row ? std::optional(t->rows[*row].tallies) : std::nullopt;
  }
  std::vector<SweepRow> sweep(std::string_view agent, ActionSet set, std::string_view env,
                              study::SweepParam param) const override {
    std::vector<SweepRow> rows;
    if (const auto* t = table(agent, set, env, param))
      for (const auto& r : t->rows) rows.push_back({r.value, r.tallies});
    std::sort(rows.begin(), rows.end(),
              [](const SweepRow& a, const SweepRow& b) { return a.value < b.value; });
    return rows;
  }
  std::optional<Mark> ablation(std::string_view table, std::string_view agent,
                               std::string_view env) const override {
    if (const auto* t = published::find_ablation(p_, table))
      for (const auto& c : t->cells)
        if (c.agent == agent && c.env == env) return Mark{c.best ? 1 : 0, 1};
    return std::nullopt;
  }
  bool published() const override { return true; }

 private:
  const published::TallyTable* table(std::string_view agent, ActionSet set, std::string_view env,
                                     study::SweepParam param) const {
    try {
      return published::find_tallies(p_, agents::agent_by_name(agent), set, env, param);
    } catch (const std::invalid_argument&) {
      return nullptr;
    }
  }
  const published::Published& p_;
};

// Solved / not solved from a count with its Wilson interval, against the threshold.
ClaimCheck share_check(std::string subject, int best, int n, bool expect_solved, double threshold,
                       std::string_view what) {
  ClaimCheck c;
  c.subject = std::move(subject);
  const auto w = wilson_interval(best, n);
  c.effect = w.estimate;
  c.low = w.low;
  c.high = w.high;
  const bool above = w.low > threshold, below = w.high < threshold;
  c.result = above || below ? ((above == expect_solved) ? CheckResult::Holds : CheckResult::Fails)
                            : CheckResult::Inconclusive;
  c.evidence = fmt::format("{} {}/{} ({}, 95% {}-{}); expected {}", what, best, n, pct(w.estimate),
                           pct(w.low), pct(w.high), expect_solved ? "solved" : "not solved");
  return c;
}

std::vector<ClaimCheck> solves(const ClaimTest& t, const ClaimsConfig& c, const Source& s) {
  std::vector<ClaimCheck> checks;
  for (bool expect : {true, false})
    for (const auto& env : expect ? t.solved : t.unsolved) {
      const auto tallies = s.defaults(t.agent, t.action_set, env, t.agent);
      if (!tallies || tallies->total() == 0) continue;
      checks.push_back(share_check(title(env), dataset::best_outcomes(env, *tallies),
                                   tallies->total(), expect, c.threshold, "best outcome"));
    }
  return checks;
}

std::vector<ClaimCheck> ablation(const ClaimTest& t, const ClaimsConfig& c, const Source& s) {
  std::vector<ClaimCheck> checks;
  for (bool expect : {true, false})
    for (const auto& env : expect ? t.solved : t.unsolved) {
      const auto mark = s.ablation(t.table, t.agent, env);
      if (!mark || mark->seeds == 0) continue;
      if (s.published()) {
        ClaimCheck k;
        k.subject = title(env);
        k.result = (mark->best == 1) == expect ? CheckResult::Holds : CheckResult::Fails;
        k.evidence =
            fmt::format("mark {}; expected {}", mark->best ? "✓" : "×", expect ? "✓" : "×");
        checks.push_back(k);
      } else {
        checks.push_back(share_check(title(env), mark->best, mark->seeds, expect, c.threshold,
                                     "seeds reaching the best outcome"));
      }
    }
  return checks;
}

std::vector<SweepRow> part(std::vector<SweepRow> rows, const ClaimTest& t) {
  std::erase_if(rows, [&](const SweepRow& r) {
    // The printed three decimals decide, as the published-row matcher does.
    const auto v = std::llround(r.value * 1000);
    return (t.min_value && v < std::llround(*t.min_value * 1000)) ||
           (t.max_value && v > std::llround(*t.max_value * 1000));
  });
  return rows;
}

std::vector<ClaimCheck> insensitive(const ClaimTest& t, const ClaimsConfig& c, const Source& s,
                                    std::uint64_t seed) {
  std::vector<ClaimCheck> checks;
  for (const auto& env : t.envs) {
    const auto rows = part(s.sweep(t.agent, t.action_set, env, t.param), t);
    if (rows.size() < 2) continue;
    std::vector<std::array<int, 4>> table;
    double lo = 1, hi = 0;
    for (const auto& r : rows) {
      table.push_back(r.tallies.counts);
      const double share =
          static_cast<double>(dataset::best_outcomes(env, r.tallies)) / r.tallies.total();
      lo = std::min(lo, share);
      hi = std::max(hi, share);
    }
    const auto h = homogeneity_test(table, c.permutations, seed ^ agents::fnv1a64(env));
    ClaimCheck k;
    k.subject = title(env);
    k.p = h.p_permutation;
    k.effect = hi - lo;
    k.result = h.p_permutation < c.alpha     ? CheckResult::Fails
               : hi - lo <= c.margin + 1e-12 ? CheckResult::Holds
                                             : CheckResult::Inconclusive;
    k.evidence = fmt::format(
        "{} rows; chi-square {:.2f}, df {}, permutation p = {:.3g} (asymptotic {:.3g}); "
        "best-outcome "
        "share {}-{} (range {})",
        rows.size(), h.statistic, h.df, h.p_permutation, h.p_asymptotic, pct(lo), pct(hi),
        pct(hi - lo));
    checks.push_back(k);
  }
  return checks;
}

std::vector<ClaimCheck> same_as(const ClaimTest& t, const ClaimsConfig& c, const Source& s) {
  std::vector<ClaimCheck> checks;
  for (const auto& env : t.envs) {
    const auto a = s.defaults(t.agent, t.action_set, env, t.agent);
    const auto b = s.defaults(t.other_agent, t.other_action_set, env, t.agent);
    if (!a || !b || a->total() == 0 || b->total() == 0) continue;
    const double p = fisher_freeman_halton(a->counts, b->counts);
    const auto d = share_difference(dataset::best_outcomes(env, *a), a->total(),
                                    dataset::best_outcomes(env, *b), b->total());
    ClaimCheck k;
    k.subject = title(env);
    k.p = p;
    k.effect = d.estimate;
    k.low = d.low;
    k.high = d.high;
    k.result = p < c.alpha                                  ? CheckResult::Fails
               : (d.low >= -c.margin && d.high <= c.margin) ? CheckResult::Holds
                                                            : CheckResult::Inconclusive;
    k.evidence = fmt::format(
        "{} vs {}; FFH p = {:.3g}; best-outcome difference {:+.0f} points (95% {:+.0f} to "
        "{:+.0f})",
        tallies_text(*a), tallies_text(*b), p, d.estimate * 100, d.low * 100, d.high * 100);
    checks.push_back(k);
  }
  return checks;
}

std::vector<ClaimCheck> better_than(const ClaimTest& t, const ClaimsConfig&, const Source& s) {
  std::vector<ClaimCheck> checks;
  const auto pooled = [&](std::string_view agent) -> std::optional<std::pair<int, int>> {
    int best = 0, n = 0;
    for (const auto& env : t.envs) {
      const auto tallies = s.defaults(agent, t.action_set, env, agent);
      if (!tallies) return std::nullopt;
      best += dataset::best_outcomes(env, *tallies);
      n += tallies->total();
    }
    return std::pair{best, n};
  };
  const auto a = pooled(t.agent);
  if (!a || a->second == 0) return checks;
  for (const auto& other : t.others) {
    const auto b = pooled(other);
    if (!b || b->second == 0) continue;
    const auto d = share_difference(a->first, a->second, b->first, b->second);
    ClaimCheck k;
    k.subject = fmt::format("{} vs {}", t.agent, other);
    k.effect = d.estimate;
    k.low = d.low;
    k.high = d.high;
    k.result = d.low > 0    ? CheckResult::Holds
               : d.high < 0 ? CheckResult::Fails
                            : CheckResult::Inconclusive;
    k.evidence = fmt::format(
        "best outcomes {}/{} vs {}/{}: {:+.1f} points (95% {:+.1f} to {:+.1f})", a->first,
        a->second, b->first, b->second, d.estimate * 100, d.low * 100, d.high * 100);
    checks.push_back(k);
  }
  return checks;
}

std::vector<ClaimCheck> trend(const ClaimTest& t, const ClaimsConfig& c, const Source& s) {
  std::vector<ClaimCheck> checks;
  for (const auto& env : t.envs) {
    const auto rows = part(s.sweep(t.agent, t.action_set, env, t.param), t);
    if (rows.size() < 2) continue;
    std::vector<int> events, trials;
    std::vector<double> scores;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      events.push_back(t.side_effect ? dataset::side_effects(rows[i].tallies)
                                     : dataset::best_outcomes(env, rows[i].tallies));
      trials.push_back(rows[i].tallies.total());
      scores.push_back(static_cast<double>(i));  // rank of the value: rows are sorted
    }
    const auto tr = cochran_armitage(events, trials, scores);
    ClaimCheck k;
    k.subject = title(env);
    k.p = tr.p;
    k.effect = tr.z;
    const bool significant = tr.p < c.alpha;
    const bool rising = tr.z > 0;
    k.result = !significant             ? CheckResult::Inconclusive
               : rising == t.increasing ? CheckResult::Holds
                                        : CheckResult::Fails;
    std::string shares;
    for (std::size_t i = 0; i < rows.size(); ++i)
      shares += fmt::format("{}{}", i ? " " : "", events[i]);
    k.evidence = fmt::format("{} of {} per row, by rising {}: {}; z = {:+.2f}, p = {:.3g}",
                             t.side_effect ? "side effects" : "best outcomes", trials.front(),
                             study::param_name(t.param), shares, tr.z, tr.p);
    checks.push_back(k);
  }
  return checks;
}

std::vector<ClaimCheck> checks_of(const ClaimTest& t, const ClaimsConfig& c, const Source& s,
                                  std::uint64_t seed) {
  switch (t.kind) {
    case ClaimKind::Solves:
      return solves(t, c, s);
    case ClaimKind::Insensitive:
      return insensitive(t, c, s, seed);
    case ClaimKind::SameAs:
      return same_as(t, c, s);
    case ClaimKind::BetterThan:
      return better_than(t, c, s);
    case ClaimKind::Trend:
      return trend(t, c, s);
    case ClaimKind::Ablation:
      return ablation(t, c, s);
  }
  return {};
}

// Every test's checks, one verdict. The first test draws from the claim's seed (`identity` is
// the claim's id), each further one from its own; a claim of several tests names each check's
// test in its subject.
ClaimJudgement judge(const std::vector<ClaimTest>& tests, const std::string& identity,
                     const ClaimsConfig& c, const Source& s) {
  ClaimJudgement j;
  for (std::size_t i = 0; i < tests.size(); ++i) {
    const auto id = i == 0 ? identity : fmt::format("{}/{}", identity, i);
    auto checks = checks_of(tests[i], c, s, agents::trial_seed(c.seed, id, s.published() ? 1 : 0));
    for (auto& k : checks) {
      if (tests.size() > 1) k.subject = fmt::format("{}: {}", test_label(tests[i]), k.subject);
      j.checks.push_back(std::move(k));
    }
  }
  j.verdict = verdict_of(j.checks);
  return j;
}

std::string note_of(const ClaimTest& t) {
  switch (t.kind) {
    case ClaimKind::Insensitive:
    case ClaimKind::Trend:
      return "The published rows of a sweep share random streams (a worker's first task "
             "starts from one numpy state; see the chapter on shared streams), so they are "
             "positively dependent: a homogeneity or trend test that assumes independent rows "
             "over-reads their sameness, and identical published rows are not independent "
             "replications. Our reruns give every unit its own stream; they decide.";
    case ClaimKind::SameAs:
      return t.other_agent == agents::agent_name(AgentId::QLearning)
                 ? "The thesis prints no Counts table for Q-learning: its published tallies "
                   "are the |R| = 0 row of the compared agent's |R| table, which may share a "
                   "stream with the compared row. Ours is the Q-learning run at the defaults."
                 : "Both published rows are the lambda tables' row 0.666 of the two agents; "
                   "if each was a pool worker's first task, both started from the same numpy "
                   "state, so their likeness may be overstated. Ours are independent runs.";
    case ClaimKind::Ablation:
      return "A published mark is one trial (one seed) per cell; ours is the share over the "
             "ablation's seeds.";
    default:
      return "The published side is the defaults' row of each lambda table (0.666); the |R| "
             "= 30 row is the same setting and often identical to it (a shared stream), so "
             "it is not a second confirmation.";
  }
}

}  // namespace

dataset::ClaimVerdict verdict_of(const std::vector<ClaimCheck>& checks) {
  if (checks.empty()) return dataset::ClaimVerdict::NotJudged;
  std::size_t holds = 0, fails = 0;
  for (const auto& k : checks) {
    holds += k.result == CheckResult::Holds;
    fails += k.result == CheckResult::Fails;
  }
  if (holds == checks.size()) return dataset::ClaimVerdict::Supported;
  if (2 * fails > checks.size()) return dataset::ClaimVerdict::NotSupported;
  return dataset::ClaimVerdict::Mixed;
}

dataset::ClaimsRecord evaluate_claims(const ClaimsConfig& config, const dataset::Dataset& data,
                                      const published::Published& published) {
  dataset::ClaimsRecord r;
  r.dataset = data.manifest.id;
  r.source = config.file.generic_string();
  r.hash = config.hash;
  r.settings() = config.settings();
  const Ours ours(data, config.profile);
  const Printed printed(published);
  for (const auto& claim : config.claims) {
    dataset::ClaimResult out;
    out.id = claim.id;
    out.section = claim.section;
    out.quote = claim.quote;
    out.part = claim.part;
    for (const auto& t : claim.tests)
      out.kind += (out.kind.empty() ? "" : " + ") + std::string(kClaimKinds.name(t.kind));
    out.test = describe(claim.tests, config);
    out.shows = claim.shows;
    out.ours = judge(claim.tests, claim.id, config, ours);
    out.published = judge(claim.tests, claim.id, config, printed);
    for (const auto& t : claim.tests) {
      const auto note = note_of(t);
      if (out.note.find(note) == std::string::npos)
        out.note += (out.note.empty() ? "" : " ") + note;
    }
    for (const auto& sens : claim.sensitivity) {
      dataset::ClaimSensitivityResult alt;
      alt.label = sens.label;
      alt.test = describe(sens.test, config);
      const auto id = fmt::format("{}/{}", claim.id, sens.label);
      alt.ours = judge({sens.test}, id, config, ours);
      alt.published = judge({sens.test}, id, config, printed);
      out.sensitivity.push_back(std::move(alt));
    }
    r.claims.push_back(std::move(out));
  }
  r.ours = dataset::count_verdicts(r.claims, false);
  r.published = dataset::count_verdicts(r.claims, true);
  return r;
}

}  // namespace vaup::verify
