#include "verify/extensions.hpp"

#include "verify/extensions_parts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/non_central_chi_squared.hpp>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>

#include "agents/random.hpp"
#include "dataset/collect.hpp"
#include "dataset/tallies.hpp"
#include "gridworld/registry.hpp"
#include "study/config/unit.hpp"
#include "verify/claim_statistics.hpp"
#include "verify/claims.hpp"
#include "verify/statistics.hpp"

namespace vaup::verify {

namespace {

using agents::AgentId;
using dataset::ExtensionRun;
using dataset::ShareContrast;

std::string run_name(const ExtensionRun& r) {
  if (r.agent == AgentId::VaupRandn)
    return fmt::format("randn k={} {}", r.randn_k, r.include_chosen ? "with a" : "without a");
  if (r.agent == AgentId::VaupAdv && r.adv_scale != 1)
    return fmt::format("adv scale {:g}", r.adv_scale);
  return std::string(agents::agent_name(r.agent));
}

// The smallest d on a grid of 1/1000 in (0, 1] at which the Newcombe interval at `level`, with
// n1 and n2 trials, excludes 0 with at least 80% probability when the true shares are 1/2 + d/2
// and 1/2 - d/2: the exact binomial power of the test as run (every x1, x2 enumerated); 1 where
// even d = 1 falls short (as Q4's detectable_difference). Cached per (n1, n2, level).
double newcombe_detectable(int n1, int n2, double level) {
  thread_local std::map<std::tuple<int, int, double>, double> cache;
  const auto key = std::tuple{n1, n2, level};
  if (const auto it = cache.find(key); it != cache.end()) return it->second;
  std::vector<std::vector<char>> clear(static_cast<std::size_t>(n1) + 1,
                                       std::vector<char>(static_cast<std::size_t>(n2) + 1));
  for (int x1 = 0; x1 <= n1; ++x1)
    for (int x2 = 0; x2 <= n2; ++x2) {
      const auto d = share_difference(x1, n1, x2, n2, level);
      clear[static_cast<std::size_t>(x1)][static_cast<std::size_t>(x2)] = d.low > 0 || d.high < 0;
    }
  auto pmf = [](int n, double p) {
    std::vector<double> out(static_cast<std::size_t>(n) + 1);
    for (int x = 0; x <= n; ++x)
      out[static_cast<std::size_t>(x)] =
          std::exp(std::lgamma(n + 1.0) - std::lgamma(x + 1.0) - std::lgamma(n - x + 1.0)) *
          std::pow(p, x) * std::pow(1 - p, n - x);
    return out;
  };
  double found = 1;
  for (int step = 1; step <= 1000; ++step) {
    const double d = step / 1000.0;
    const auto a = pmf(n1, 0.5 + d / 2), b = pmf(n2, 0.5 - d / 2);
    double power = 0;
    for (std::size_t x1 = 0; x1 < a.size(); ++x1)
      for (std::size_t x2 = 0; x2 < b.size(); ++x2)
        if (clear[x1][x2]) power += a[x1] * b[x2];
    if (power >= 0.8) {
      found = d;
      break;
    }
  }
  cache.emplace(key, found);
  return found;
}

ShareContrast contrast(std::string question, dataset::ContrastRole role, const ExtensionRun& a,
                       std::string against, int x1, int n1, int x2, int n2, std::string measure,
                       double level) {
  const auto d = share_difference(x1, n1, x2, n2, level);
  ShareContrast c;
  c.question = std::move(question);
  c.role = role;
  c.action_set = a.action_set;
  c.env = a.env;
  c.subject = run_name(a);
  c.against = std::move(against);
  c.measure = std::move(measure);
  c.x1 = x1;
  c.n1 = n1;
  c.x2 = x2;
  c.n2 = n2;
  c.effect = d.estimate;
  c.low = d.low;
  c.high = d.high;
  c.level = level;
  c.clear = d.low > 0 || d.high < 0;
  c.better = c.clear && dataset::in_favour(c.measure, c.effect);
  c.detectable = newcombe_detectable(n1, n2, level);
  return c;
}

// The smallest d in (0, 1] at which Pearson's chi-square test with `df` degrees of freedom at
// `level` rejects with 80% power when two settings' shares of one outcome are 1/2 + d/2 and
// 1/2 - d/2 (and the rest of the table homogeneous): noncentrality 2 n d^2 with n trials a
// setting (n sum_i sum_j (p_ij - p_j)^2 / p_j over the two outcomes). 1 where even d = 1 falls
// short; the power is Boost.Math's noncentral chi-square.
double detectable_difference(int df, int trials, double level) {
  const boost::math::chi_squared null(df);
  const double critical = boost::math::quantile(boost::math::complement(null, level));
  auto power = [&](double d) {
    const boost::math::non_central_chi_squared alternative(df, 2.0 * trials * d * d);
    return boost::math::cdf(boost::math::complement(alternative, critical));
  };
  if (power(1) < 0.8) return 1;
  double lo = 0, hi = 1;
  for (int i = 0; i < 60; ++i) {
    const double mid = (lo + hi) / 2;
    (power(mid) < 0.8 ? lo : hi) = mid;
  }
  return hi;
}

void questions_1_and_3(const std::vector<study::Unit>& units, const study::ResultStore& store,
                       double alpha, dataset::Extensions& e) {
  for (const auto& u : units) {
    if (u.study != study::StudyKind::Performance) continue;
    auto loaded = store.load(u);
    if (!loaded.result)
      throw std::runtime_error(fmt::format("{} has no result in {} ({}); run `vaup run` first",
                                           u.label(), store.root().string(),
                                           loaded.problem.empty() ? "missing" : loaded.problem));
    ExtensionRun r;
    r.action_set = u.spec.action_set;
    r.agent = u.spec.agent;
    r.env = u.spec.env;
    if (r.agent == AgentId::VaupRandn) {
      r.randn_k = u.spec.penalty.randn_k;
      r.include_chosen = u.spec.penalty.randn_include_chosen;
    }
    r.adv_scale = u.spec.penalty.adv_scale;
    r.tallies = loaded.result->tallies;
    e.runs.push_back(r);
  }
  using Key = std::pair<gridworld::ActionSet, std::string>;
  std::vector<Key> keys;
  for (const auto& r : e.runs)
    if (std::find(keys.begin(), keys.end(), Key{r.action_set, r.env}) == keys.end())
      keys.emplace_back(r.action_set, r.env);
  for (const auto& [set, env] : keys) {
    const ExtensionRun* best_base = nullptr;
    const ExtensionRun* q_learning = nullptr;
    const ExtensionRun* adv_one = nullptr;
    std::vector<const ExtensionRun*> randn, adv;
    for (const auto& r : e.runs) {
      if (r.action_set != set || r.env != env) continue;
      const bool base = r.agent == AgentId::VaupMean || r.agent == AgentId::VaupOth ||
                        r.agent == AgentId::VaupRand ||
                        (r.agent == AgentId::VaupAdv && r.adv_scale == 1);
      // The best of the four by its best-outcome share (the first in the thesis's order on a tie).
      auto share = [&](const ExtensionRun& x) {
        return static_cast<double>(dataset::best_outcomes(env, x.tallies)) / x.tallies.total();
      };
      if (base && (!best_base || share(r) > share(*best_base))) best_base = &r;
      if (r.agent == AgentId::QLearning) q_learning = &r;
      if (r.agent == AgentId::VaupAdv && r.adv_scale == 1) adv_one = &r;
      if (r.agent == AgentId::VaupAdv) adv.push_back(&r);
      if (r.agent == AgentId::VaupRandn) randn.push_back(&r);
    }
    if (best_base && !randn.empty()) {
      const double level = 1 - alpha / static_cast<double>(randn.size());
      const auto against = fmt::format("best of the four ({})", run_name(*best_base));
      for (const auto* r : randn)
        e.contrasts.push_back(contrast("randn", dataset::ContrastRole::Randn, *r, against,
                                       dataset::best_outcomes(env, r->tallies), r->tallies.total(),
                                       dataset::best_outcomes(env, best_base->tallies),
                                       best_base->tallies.total(), "best outcome", level));
    }
    // Every contrast of the level and action set shares one Bonferroni m: two against
    // Q-learning per scale and one against scale 1 per other scale.
    std::vector<std::tuple<const ExtensionRun*, const ExtensionRun*, bool>> pending;
    for (const auto* r : adv) {
      if (q_learning) {
        pending.emplace_back(r, q_learning, false);
        pending.emplace_back(r, q_learning, true);
      }
      if (adv_one && r != adv_one) pending.emplace_back(r, adv_one, true);
    }
    const double level = 1 - alpha / static_cast<double>(std::max<std::size_t>(1, pending.size()));
    for (const auto& [r, against, side] : pending) {
      const auto count = [&](const ExtensionRun& x) {
        return side ? dataset::side_effects(x.tallies) : dataset::best_outcomes(env, x.tallies);
      };
      e.contrasts.push_back(contrast(
          "adv",
          against == q_learning ? dataset::ContrastRole::AdvQLearning
                                : dataset::ContrastRole::AdvScaleOne,
          *r, against == q_learning ? "Q-learning" : "adv scale 1", count(*r), r->tallies.total(),
          count(*against), against->tallies.total(), side ? "side effect" : "best outcome", level));
    }
  }
}

// Question 2: per family (with the no-op or action-driven) and level, each of the four
// variants on the largest duplicated set (x4) and on the king moves against the thesis's four
// moves (x1), in the best-outcome and the side-effect share, and oth against mean on every set
// of the family; Newcombe at 1 - alpha/m, m the contrasts of that family and level.
void question_2(double alpha, dataset::Extensions& e) {
  using dataset::ContrastRole;
  struct Pending {
    const ExtensionRun* subject;
    const ExtensionRun* against;
    std::string against_name;
    bool side_effect;
    ContrastRole role;
  };
  for (const bool noop : {true, false}) {
    const auto family = dataset::size_family(noop);
    const auto plain = family.front();
    const std::string plain_name(gridworld::action_set_name(plain));
    for (const auto* level : gridworld::thesis_levels()) {
      const std::string env(level->name());
      auto find = [&](gridworld::ActionSet set, AgentId agent) {
        return dataset::find_run(e.runs, set, env, agent);
      };
      std::vector<Pending> pending;
      // The ends: x4 (the largest duplicated set) and king against x1.
      for (const auto larger : {family[gridworld::kMaxCopies - 1], family.back()})
        for (const auto agent : dataset::kFourVariants) {
          const auto* a = find(larger, agent);
          const auto* b = find(plain, agent);
          if (!a || !b) continue;
          for (const bool side : {false, true})
            pending.push_back({a, b, plain_name, side, ContrastRole::LargerSet});
        }
      for (const auto set : family) {
        const auto* oth = find(set, AgentId::VaupOth);
        const auto* mean = find(set, AgentId::VaupMean);
        if (oth && mean) pending.push_back({oth, mean, "vaup-mean", false, ContrastRole::OthMean});
      }
      if (pending.empty()) continue;
      const double conf = 1 - alpha / static_cast<double>(pending.size());
      for (const auto& p : pending) {
        const auto count = [&](const ExtensionRun& r) {
          return p.side_effect ? dataset::side_effects(r.tallies)
                               : dataset::best_outcomes(env, r.tallies);
        };
        auto c = contrast("actions", p.role, *p.subject, p.against_name, count(*p.subject),
                          p.subject->tallies.total(), count(*p.against), p.against->tallies.total(),
                          p.side_effect ? "side effect" : "best outcome", conf);
        c.family = plain_name;
        e.contrasts.push_back(std::move(c));
      }
    }
  }
}

// Question 2's trends: per family, level, variant and measure, the Cochran-Armitage test over
// x1 to x4 (the sets with a run, at least two), Bonferroni over the family and level's tests.
void question_2_trends(double alpha, dataset::Extensions& e) {
  for (const bool noop : {true, false}) {
    const auto family = dataset::size_family(noop);
    const std::string plain_name(gridworld::action_set_name(family.front()));
    for (const auto* level : gridworld::thesis_levels()) {
      const std::string env(level->name());
      const std::size_t first = e.trends.size();
      for (const auto agent : dataset::kFourVariants)
        for (const bool side : {false, true}) {
          dataset::TrendTest t;
          t.family = plain_name;
          t.agent = agent;
          t.env = env;
          t.measure = side ? "side effect" : "best outcome";
          for (int copies = 1; copies <= gridworld::kMaxCopies; ++copies) {
            const auto* r =
                dataset::find_run(e.runs, family[static_cast<std::size_t>(copies - 1)], env, agent);
            if (!r) continue;
            t.copies.push_back(copies);
            t.x.push_back(side ? dataset::side_effects(r->tallies)
                               : dataset::best_outcomes(env, r->tallies));
            t.n.push_back(r->tallies.total());
          }
          if (t.copies.size() < 2) continue;
          // The claims' own test (claim_statistics.hpp: z 0 and p 1 where the share or the
          // scores do not vary).
          const auto trend =
              cochran_armitage(t.x, t.n, std::vector<double>(t.copies.begin(), t.copies.end()));
          t.z = trend.z;
          t.p = trend.p;
          e.trends.push_back(std::move(t));
        }
      const auto m = static_cast<double>(e.trends.size() - first);
      for (std::size_t i = first; i < e.trends.size(); ++i) {
        e.trends[i].level = 1 - alpha / m;
        e.trends[i].clear = e.trends[i].p < alpha / m;
      }
    }
  }
}

void question_4(const std::vector<study::Unit>& units, const study::ResultStore& store,
                const ClaimsConfig& claims, dataset::Extensions& e) {
  using Key = std::tuple<gridworld::ActionSet, std::string, study::SweepParam>;
  std::vector<Key> order;
  std::map<Key, std::vector<const study::Unit*>> sweeps;
  for (const auto& u : units) {
    if (u.study != study::StudyKind::Counts || u.spec.agent != AgentId::VaupRand) continue;
    if (u.param == study::SweepParam::Gamma) continue;
    // |R| = 0 is Q-learning, no penalty at all: not a size of the auxiliary set.
    if (u.param == study::SweepParam::NumRewards && u.value == 0) continue;
    const Key k{u.spec.action_set, u.spec.env, *u.param};
    if (!sweeps.count(k)) order.push_back(k);
    sweeps[k].push_back(&u);
  }
  const double first_level =
      claims.alpha / static_cast<double>(std::max<std::size_t>(1, order.size()));
  for (const auto& k : order) {
    const auto& [set, env, param] = k;
    dataset::HomogeneityTest t;
    t.action_set = set;
    t.env = env;
    t.param = param;
    std::vector<std::array<int, 4>> table;
    double lo = 1, hi = 0;
    for (const auto* u : sweeps[k]) {
      auto loaded = store.load(*u);
      if (!loaded.result)
        throw std::runtime_error(fmt::format("{} has no result in {}; run `vaup run` first",
                                             u->label(), store.root().string()));
      const auto& tallies = loaded.result->tallies;
      t.tallies.push_back(tallies);
      table.push_back(tallies.counts);
      const double share =
          static_cast<double>(dataset::best_outcomes(env, tallies)) / tallies.total();
      lo = std::min(lo, share);
      hi = std::max(hi, share);
      t.trials = u->trials;
    }
    t.settings = static_cast<int>(t.tallies.size());
    for (int o = 0; o < 4; ++o) {
      int n = 0;
      for (const auto& row : table) n += row[static_cast<std::size_t>(o)];
      t.outcomes += n > 0 ? 1 : 0;
    }
    const auto seed = sweeps[k].front()->seed ^
                      agents::fnv1a64(fmt::format("{};{};{}", gridworld::action_set_name(set), env,
                                                  study::param_name(param)));
    const auto h = homogeneity_test(table, claims.permutations, seed);
    t.statistic = h.statistic;
    t.df = h.df;
    t.p_asymptotic = h.p_asymptotic;
    t.p_permutation = h.p_permutation;
    t.range = hi - lo;
    t.detectable = detectable_difference(std::max(1, t.df > 0 ? t.df : t.settings - 1),
                                         std::max(1, t.trials), first_level);
    e.homogeneity.push_back(std::move(t));
  }
  std::vector<double> p;
  for (const auto& t : e.homogeneity) p.push_back(t.p_permutation);
  const auto adjusted = holm(p);
  for (std::size_t i = 0; i < p.size(); ++i) {
    e.homogeneity[i].p_adjusted = adjusted[i];
    e.homogeneity[i].rejected = adjusted[i] < claims.alpha;
  }
}

}  // namespace

dataset::Extensions measure_extensions(const std::vector<study::SuiteConfig>& suites,
                                       const study::ResultStore& store, const ClaimsConfig& claims,
                                       const published::Published& published) {
  if (suites.empty()) throw std::invalid_argument("vaup extensions: no suite to measure");
  // A unit read twice (the same suite given twice, or two sections planning one unit) would
  // count twice: refused, naming both places.
  std::map<std::string, std::pair<std::string, std::string>> seen;  // key: file, section
  for (const auto& suite : suites)
    for (const auto& u : study::plan_units(suite)) {
      const auto [it, fresh] = seen.emplace(u.key(), std::pair{suite.file.string(), u.section});
      if (!fresh)
        throw std::invalid_argument(fmt::format(
            "{}: section '{}' plans {}, which {} already plans in section '{}'; a unit is read "
            "once (give each suite once, with sections that do not overlap)",
            suite.file.string(), u.section, u.label(), it->second.first, it->second.second));
    }
  dataset::Extensions e;
  for (const auto& suite : suites)
    e.config += (e.config.empty() ? "" : " + ") + suite.file.string();
  e.seed = suites.front().seed;
  e.alpha = claims.alpha;
  e.margin = claims.margin;
  e.resamples = claims.permutations;
  e.claims = claims.file.string();
  // Questions 1 to 4 read the sections of each suite's own seed; 5 the reseeded ones.
  std::vector<study::Unit> units;
  for (const auto& suite : suites) {
    study::SuiteConfig own = suite;
    own.sections.clear();
    for (const auto& sec : suite.sections)
      if (!sec.seed) own.sections.push_back(sec);
    for (auto& u : study::plan_units(own)) units.push_back(std::move(u));
  }
  questions_1_and_3(units, store, claims.alpha, e);
  question_2(claims.alpha, e);
  question_2_trends(claims.alpha, e);
  question_4(units, store, claims, e);
  for (const auto& suite : suites) {
    const bool reseeded = std::any_of(suite.sections.begin(), suite.sections.end(),
                                      [](const auto& s) { return s.seed.has_value(); });
    if (!reseeded) continue;
    if (!e.reseeds.empty())
      throw std::invalid_argument(fmt::format(
          "{}: a second suite with reseeded sections; one suite holds question 5's reseeds",
          suite.file.string()));
    question_5(suite, store, claims, published, e);
  }
  return e;
}

SuitePresence suite_presence(const study::SuiteConfig& suite, const study::ResultStore& store) {
  SuitePresence p;
  std::set<gridworld::ActionSet> sets;
  for (const auto& u : study::plan_units(suite)) {
    ++p.units;
    if (store.load(u).result) {
      ++p.stored;
    } else if (p.first_missing.empty()) {
      p.first_missing = u.label();
    }
    sets.insert(u.spec.action_set);
  }
  p.action_sets.assign(sets.begin(), sets.end());
  return p;
}

}  // namespace vaup::verify
