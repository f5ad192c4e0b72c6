#include "verify/raw_trials.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <numeric>
#include <optional>
#include <stdexcept>

#include "agents/random.hpp"
#include "study/statistics/curve_statistics.hpp"
#include "verify/judge_tables.hpp"
#include "verify/statistics.hpp"

namespace vaup::verify {

namespace {

constexpr std::array<const char*, 7> kTrialStats{"min", "max", "mean", "median",
                                                 "q25", "q75", "final"};
constexpr std::size_t kStatCount = kTrialStats.size();

// Each trial's seven statistics.
std::array<double, kStatCount> trial_statistics(const std::vector<double>& curve) {
  const auto s = study::describe(curve);
  return {s.min, s.max, s.mean, s.median, s.q25, s.q75, curve.back()};
}

double mean_of(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

double variance_of(const std::vector<double>& v) {
  if (v.size() < 2) return 0;
  const double m = mean_of(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return s / static_cast<double>(v.size() - 1);
}

// Welch's interval of mean(x) - mean(y) at `level`, and the standard error.
struct Welch {
  double low = 0, high = 0, se = 0;
};
Welch welch(const std::vector<double>& x, const std::vector<double>& y, double level) {
  const double nx = static_cast<double>(x.size()), ny = static_cast<double>(y.size());
  const double ax = variance_of(x) / nx, ay = variance_of(y) / ny;
  const double d = mean_of(x) - mean_of(y);
  const double se = std::sqrt(ax + ay);
  if (se == 0) return {d, d, 0};
  const double df = (ax + ay) * (ax + ay) / (ax * ax / (nx - 1) + ay * ay / (ny - 1));
  const double t = boost::math::quantile(boost::math::students_t(df), 1 - (1 - level) / 2);
  return {d - t * se, d + t * se, se};
}

std::string trial_verdict(bool differs, bool equivalent) {
  return differs ? "differs" : equivalent ? "equivalent" : "inconclusive";
}

// The mean squared difference between the mean curves of the trials picked first (n1 of them)
// and the rest, from the sums of the curves.
double curve_distance(const std::vector<double>& sum_first, const std::vector<double>& total,
                      double n1, double n2) {
  double d = 0;
  for (std::size_t k = 0; k < total.size(); ++k) {
    const double diff = sum_first[k] / n1 - (total[k] - sum_first[k]) / n2;
    d += diff * diff;
  }
  return d / static_cast<double>(total.size());
}

}  // namespace

published::Published published_from_raw(const published::RawResults& raw,
                                        const published::Published& printed) {
  published::Published p;
  p.source = printed.source;
  p.protocol = printed.protocol;
  p.parameters = printed.parameters;
  for (const auto& c : raw.counts) {
    published::TallyTable t;
    const auto* shown = published::find_tallies(printed, c.agent, c.action_set, c.env, c.param);
    t.table = shown ? shown->table
                    : fmt::format("{} {} {} {}", agents::agent_name(c.agent),
                                  gridworld::action_set_name(c.action_set), c.env,
                                  study::param_name(c.param));
    t.agent = c.agent;
    t.action_set = c.action_set;
    t.env = c.env;
    t.param = c.param;
    for (std::size_t i = 0; i < c.rows.size(); ++i) {
      published::TallyRow row;
      row.value = c.values[i];
      row.label = c.param == study::SweepParam::NumRewards ? fmt::format("{}", c.values[i])
                                                           : fmt::format("{:.3f}", c.values[i]);
      for (std::size_t k = 0; k < published::kRawCountColumns.size(); ++k)
        for (std::size_t o = 0; o < agents::kOutcomeKeys.size(); ++o)
          if (agents::kOutcomeKeys[o] == published::kRawCountColumns[k])
            row.tallies.counts[o] = c.rows[i][k];
      t.rows.push_back(std::move(row));
    }
    p.tallies.push_back(std::move(t));
  }
  return p;
}

namespace {

// The trials of both sets pooled, ours first, with each trial's statistics, the pooled sums
// and the observed differences the permutations are measured against.
struct Pool {
  std::vector<const std::vector<double>*> curves;
  std::size_t points = 0, n1 = 0, n = 0;
  double dn1 = 0, dn2 = 0;
  std::vector<std::array<double, kStatCount>> stats;
  std::vector<double> total;
  std::array<double, kStatCount> stat_total{}, observed{};
  double observed_distance = 0;
};

Pool pool_trials(const std::vector<std::vector<double>>& ours,
                 const std::vector<std::vector<double>>& theirs) {
  if (ours.size() < 2 || theirs.size() < 2)
    throw std::invalid_argument("compare_curves: fewer than two trials in a set");
  Pool pool;
  pool.points = ours.front().size();
  const std::size_t points = pool.points;
  auto& pooled = pool.curves;
  for (const auto& c : ours) pooled.push_back(&c);
  for (const auto& c : theirs) pooled.push_back(&c);
  for (const auto* c : pooled)
    if (c->size() != points || points == 0)
      throw std::invalid_argument("compare_curves: curves of different lengths");
  pool.n1 = ours.size();
  pool.n = pooled.size();
  const std::size_t n1 = pool.n1, n = pool.n;

  // Per trial statistics, and the pooled curves' sum.
  auto& stats = pool.stats;
  stats.resize(n);
  for (std::size_t i = 0; i < n; ++i) stats[i] = trial_statistics(*pooled[i]);
  pool.total.assign(points, 0.0);
  std::vector<double> first(points, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < points; ++k) pool.total[k] += (*pooled[i])[k];
  for (std::size_t i = 0; i < n1; ++i)
    for (std::size_t k = 0; k < points; ++k) first[k] += (*pooled[i])[k];
  pool.dn1 = static_cast<double>(n1);
  pool.dn2 = static_cast<double>(n - n1);
  const double dn1 = pool.dn1, dn2 = pool.dn2;

  for (std::size_t s = 0; s < kStatCount; ++s) {
    double a = 0;
    for (std::size_t i = 0; i < n; ++i) pool.stat_total[s] += stats[i][s];
    for (std::size_t i = 0; i < n1; ++i) a += stats[i][s];
    pool.observed[s] = std::abs(a / dn1 - (pool.stat_total[s] - a) / dn2);
  }
  pool.observed_distance = curve_distance(first, pool.total, dn1, dn2);
  return pool;
}

// How many permutations give a difference at least as large as the observed one, per
// statistic and for the curve.
struct AsExtreme {
  std::array<int, kStatCount> stats{};
  int curve = 0;
};

// Seeded permutations shared by the statistics and the curve: a Fisher-Yates shuffle of the
// pooled trials, the first n1 taken as ours.
AsExtreme permute(const Pool& pool, std::uint64_t seed, int permutations) {
  constexpr double kTie = 1e-12;
  const std::size_t n1 = pool.n1, n = pool.n, points = pool.points;
  const double dn1 = pool.dn1, dn2 = pool.dn2;
  agents::Rng rng(seed);
  std::vector<std::size_t> index(n);
  std::iota(index.begin(), index.end(), std::size_t{0});
  std::vector<double> first(points, 0.0);
  AsExtreme out;
  for (int r = 0; r < permutations; ++r) {
    for (std::size_t i = n - 1; i > 0; --i)
      std::swap(index[i], index[rng.below(static_cast<std::uint32_t>(i + 1))]);
    for (std::size_t s = 0; s < kStatCount; ++s) {
      double a = 0;
      for (std::size_t i = 0; i < n1; ++i) a += pool.stats[index[i]][s];
      out.stats[s] += std::abs(a / dn1 - (pool.stat_total[s] - a) / dn2) >= pool.observed[s] - kTie;
    }
    std::fill(first.begin(), first.end(), 0.0);
    for (std::size_t i = 0; i < n1; ++i) {
      const auto& c = *pool.curves[index[i]];
      for (std::size_t k = 0; k < points; ++k) first[k] += c[k];
    }
    out.curve += curve_distance(first, pool.total, dn1, dn2) >= pool.observed_distance - kTie;
  }
  return out;
}

// One statistic: Welch's 90% interval of the difference of the means, its permutation p and
// the difference detectable with 80% power.
dataset::StatisticComparison compare_statistic(const Pool& pool, std::size_t s, int as_extreme,
                                               double denominator, double z) {
  std::vector<double> x, y;
  for (std::size_t i = 0; i < pool.n; ++i) (i < pool.n1 ? x : y).push_back(pool.stats[i][s]);
  const auto w = welch(x, y, 0.90);
  dataset::StatisticComparison sc;
  sc.stat = kTrialStats[s];
  sc.ours = mean_of(x);
  sc.thesis = mean_of(y);
  sc.low = w.low;
  sc.high = w.high;
  sc.p = sc.p_adjusted = (1 + as_extreme) / denominator;
  sc.detectable = z * w.se;
  return sc;
}

}  // namespace

dataset::CurveComparison compare_curves(const std::vector<std::vector<double>>& ours,
                                        const std::vector<std::vector<double>>& theirs,
                                        std::uint64_t seed, const RawTrialOptions& o) {
  const Pool pool = pool_trials(ours, theirs);
  const AsExtreme as_extreme = permute(pool, seed, o.permutations);
  const double denominator = o.permutations + 1.0;

  dataset::CurveComparison c;
  c.ours_trials = static_cast<int>(pool.n1);
  c.thesis_trials = static_cast<int>(pool.n - pool.n1);
  c.distance = pool.observed_distance;
  c.p = c.p_adjusted = (1 + as_extreme.curve) / denominator;
  const double z = boost::math::quantile(boost::math::normal(), 0.975) +
                   boost::math::quantile(boost::math::normal(), 0.8);
  bool any_differs = c.p_adjusted < o.alpha, all_equivalent = true;
  for (std::size_t s = 0; s < kStatCount; ++s) {
    auto sc = compare_statistic(pool, s, as_extreme.stats[s], denominator, z);
    const bool differs = sc.p_adjusted < o.alpha;
    const bool equivalent = !differs && sc.low >= -o.margin && sc.high <= o.margin;
    sc.verdict = trial_verdict(differs, equivalent);
    any_differs = any_differs || differs;
    all_equivalent = all_equivalent && equivalent;
    c.statistics.push_back(std::move(sc));
  }
  c.verdict = trial_verdict(any_differs, all_equivalent);
  return c;
}

namespace {

// Our performance row of `profile` at the block's published settings, if any.
const dataset::PerformanceRow* row_of(const dataset::Dataset& data,
                                      const published::Published& printed,
                                      const published::RawPerformance& block,
                                      const std::string& profile) {
  if (!data.performance) return nullptr;
  for (const auto& e : *data.performance)
    if (e.profile == profile && e.agent == block.agent && e.action_set == block.action_set &&
        e.env == block.env &&
        differing_settings(e.settings, e.agent, agents::profile_by_name(e.profile), std::nullopt,
                           true, printed)
            .empty())
      return &e;
  return nullptr;
}

// One block of the thesis's raw curves against our trials' curves of the same row, with the
// printed tables' verdicts on its statistics; "not judged", saying why, without our curves.
dataset::CurveComparison compare_block(
    const published::RawPerformance& block, const dataset::Dataset& data,
    const published::Published& printed, const published::RawResults& raw,
    const std::vector<dataset::PerformanceVerdict>& printed_verdicts,
    const std::function<study::StoredCurves(const dataset::PerformanceRow&)>& curves_of,
    const RawTrialOptions& o) {
  dataset::CurveComparison c;
  c.agent = block.agent;
  c.action_set = block.action_set;
  c.env = block.env;
  c.thesis_trials = static_cast<int>(block.trials.size());
  c.profile = raw.publication;
  const auto* e = row_of(data, printed, block, c.profile);
  if (!e && block.agent == agents::AgentId::QLearning && c.profile != "thesis-2022") {
    c.profile = "thesis-2022";
    e = row_of(data, printed, block, c.profile);
  }
  study::StoredCurves found;
  if (e) found = curves_of(*e);
  if (!e) {
    c.verdict = "not judged";
    c.note = fmt::format("no performance row of profile {} at the published settings", c.profile);
  } else if (found.curves.empty()) {
    c.verdict = "not judged";
    c.source = e->source;
    c.ours_trials = e->trials;
    c.note = fmt::format("no per-trial curves: {}",
                         found.problem.empty() ? "no unit store given" : found.problem);
  } else {
    std::vector<std::vector<double>> ours, theirs;
    for (const auto& curve : found.curves) ours.emplace_back(curve.begin(), curve.end());
    for (const auto& curve : block.trials) theirs.emplace_back(curve.begin(), curve.end());
    if (ours.front().size() != theirs.front().size()) {
      c.verdict = "not judged";
      c.source = e->source;
      c.note = fmt::format("our curves have {} points, the thesis's {}", ours.front().size(),
                           theirs.front().size());
    } else {
      const auto seed = agents::fnv1a64(
          fmt::format("verify;raw;{};{};{};{}", raw.publication, agents::agent_name(block.agent),
                      gridworld::action_set_name(block.action_set), block.env));
      auto judged = compare_curves(ours, theirs, seed, o);
      judged.agent = c.agent;
      judged.action_set = c.action_set;
      judged.env = c.env;
      judged.profile = c.profile;
      judged.source = e->source;
      if (c.profile != raw.publication)
        judged.note =
            fmt::format("our rows of profile {}: Q-learning's code is the same in both", c.profile);
      c = std::move(judged);
      const auto* table = published::find_performance(printed, c.agent, c.action_set);
      for (auto& s : c.statistics)
        for (const auto& pv : printed_verdicts)
          if (table && pv.table == table->table && pv.env == c.env && pv.stat == s.stat &&
              pv.agent == c.agent && pv.action_set == c.action_set)
            s.printed_inside = pv.inside;
    }
  }
  return c;
}

// Multiplicity across the publication: Holm over the curves, BH over every statistic; then
// each curve's and statistic's verdict and the counts.
void judge_across_publication(dataset::TrialComparison& t, const RawTrialOptions& o) {
  std::vector<double> curve_p, stat_p;
  for (const auto& c : t.curves) {
    if (c.statistics.empty()) continue;
    curve_p.push_back(c.p);
    for (const auto& s : c.statistics) stat_p.push_back(s.p);
  }
  const auto curve_adjusted = holm(curve_p);
  const auto stat_adjusted = benjamini_hochberg(stat_p);
  std::size_t ci = 0, si = 0;
  for (auto& c : t.curves) {
    if (c.statistics.empty()) {
      ++t.not_judged;
      continue;
    }
    c.p_adjusted = curve_adjusted[ci++];
    bool any_differs = c.p_adjusted < o.alpha, all_equivalent = true;
    for (auto& s : c.statistics) {
      s.p_adjusted = stat_adjusted[si++];
      const bool differs = s.p_adjusted < o.alpha;
      const bool equivalent = !differs && s.low >= -o.margin && s.high <= o.margin;
      s.verdict = trial_verdict(differs, equivalent);
      any_differs = any_differs || differs;
      all_equivalent = all_equivalent && equivalent;
    }
    c.verdict = trial_verdict(any_differs, all_equivalent);
    t.differ += c.verdict == "differs";
    t.equivalent += c.verdict == "equivalent";
    t.inconclusive += c.verdict == "inconclusive";
    for (const auto& s : c.statistics) {
      if (!s.printed_inside) continue;
      ++t.printed_cells;
      if (*s.printed_inside) continue;
      ++t.printed_misses;
      t.misses_differ += s.verdict == "differs";
      t.misses_equivalent += s.verdict == "equivalent";
      t.misses_inconclusive += s.verdict == "inconclusive";
    }
  }
  t.printed_misses_expected = 0.05 * t.printed_cells;
}

// Our tally rows against the raw counts, by the printed tables' test.
void compare_raw_tallies(const dataset::Dataset& data, const published::Published& printed,
                         const published::RawResults& raw, const RawTrialOptions& o,
                         dataset::TrialComparison& t) {
  if (std::any_of(data.counts.begin(), data.counts.end(),
                  [&](const dataset::CountsRow& r) { return r.profile == raw.publication; })) {
    const auto judged =
        compare_tallies(data.counts, published_from_raw(raw, printed), raw.publication, o.alpha);
    for (const auto& r : judged.rows) {
      ++t.tally_rows;
      if (!r.differs)
        ++t.tally_rows_agreeing;
      else
        t.tally_rows_differing.push_back(fmt::format(
            "{} {} {} {} {} {}", r.table, agents::agent_name(r.agent),
            gridworld::action_set_name(r.action_set), r.env, study::param_name(r.param), r.label));
    }
  }
}

}  // namespace

dataset::TrialComparison compare_raw_trials(
    const dataset::Dataset& data, const published::Published& printed,
    const published::RawResults& raw, const std::string& file,
    const std::vector<dataset::PerformanceVerdict>& printed_verdicts,
    const std::function<study::StoredCurves(const dataset::PerformanceRow&)>& curves_of,
    const RawTrialOptions& o) {
  dataset::TrialComparison t;
  t.file = file;
  t.publication = raw.publication;
  t.alpha = o.alpha;
  t.margin = o.margin;
  t.permutations = o.permutations;

  for (const auto& block : raw.performance)
    t.curves.push_back(compare_block(block, data, printed, raw, printed_verdicts, curves_of, o));
  judge_across_publication(t, o);
  compare_raw_tallies(data, printed, raw, o, t);
  return t;
}

}  // namespace vaup::verify
