#include "verify/transcription.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "study/statistics/curve_statistics.hpp"

namespace vaup::verify {

namespace {

using published::kRawCountColumns;

// The printed statistics have two decimals: a raw value rounds to the printed one when it lies
// within half a unit of the last (the small slack absorbs the binary representation of both).
constexpr double kTolerance = 0.005;
constexpr double kSlack = 1e-9;

std::string location(const published::TallyTable& t) {
  return fmt::format("{} ({} {} {} {})", t.table, agents::agent_name(t.agent),
                     gridworld::action_set_name(t.action_set), t.env, study::param_name(t.param));
}

// The printed row's counts in the code's stored order.
std::array<int, 4> stored_order(const published::TallyRow& row) {
  std::array<int, 4> a{};
  for (std::size_t k = 0; k < kRawCountColumns.size(); ++k)
    for (std::size_t o = 0; o < agents::kOutcomeKeys.size(); ++o)
      if (agents::kOutcomeKeys[o] == kRawCountColumns[k]) a[k] = row.tallies.counts[o];
  return a;
}

}  // namespace

study::CurveStatistics raw_trial_mean_statistics(const published::RawPerformance& p) {
  if (p.trials.empty()) throw std::invalid_argument("a raw performance block without trials");
  study::CurveStatistics sum;
  for (const auto& trial : p.trials) {
    const auto s = study::describe(std::vector<double>(trial.begin(), trial.end()));
    sum.min += s.min, sum.max += s.max, sum.mean += s.mean;
    sum.median += s.median, sum.q25 += s.q25, sum.q75 += s.q75;
  }
  const double n = static_cast<double>(p.trials.size());
  return {sum.min / n, sum.max / n, sum.mean / n, sum.median / n, sum.q25 / n, sum.q75 / n};
}

dataset::Transcription check_transcription(const published::Published& printed,
                                           const published::RawResults& raw,
                                           const std::string& file) {
  dataset::Transcription t;
  t.file = file;
  t.publication = raw.publication;
  for (const auto& f : raw.files)
    if (std::find(t.commits.begin(), t.commits.end(), f.commit) == t.commits.end())
      t.commits.push_back(f.commit);
  for (auto c : kRawCountColumns) t.stored_columns.emplace_back(c);
  t.tolerance = kTolerance;

  for (const auto& table : printed.tallies) {
    const auto* r =
        published::find_raw_counts(raw, table.agent, table.action_set, table.env, table.param);
    if (!r)
      throw std::runtime_error(
          fmt::format("{}: {} holds no raw counts of {}", file, raw.publication, location(table)));
    if (r->rows.size() != table.rows.size())
      throw std::runtime_error(fmt::format("{}: the raw counts of {} have {} rows, printed {}",
                                           file, location(table), r->rows.size(),
                                           table.rows.size()));
    ++t.tally_tables;
    // Rows are matched by value (published::printed_row's rule), so the printed order does not
    // matter; the order is recorded.
    const std::size_t n = table.rows.size();
    bool equal = true;
    bool reversed = n > 1;
    for (std::size_t j = 0; j < n; ++j) {
      const auto i = published::printed_row(table, r->values[j]);
      if (!i)
        throw std::runtime_error(
            fmt::format("{}: the raw row {} of {} has no printed row of its "
                        "value {}",
                        file, j, location(table), r->values[j]));
      reversed = reversed && *i == n - 1 - j;
      const auto shown = stored_order(table.rows[*i]);
      for (std::size_t k = 0; k < 4; ++k)
        if (shown[k] != r->rows[j][k]) {
          equal = false;
          t.differing.push_back({table.table, table.rows[*i].label,
                                 std::string(kRawCountColumns[k]), static_cast<double>(shown[k]),
                                 static_cast<double>(r->rows[j][k])});
        }
    }
    t.tally_tables_equal += equal ? 1 : 0;
    if (reversed) t.reversed_tables.push_back(table.table);
  }

  for (const auto& table : printed.performance)
    for (const auto& row : table.rows) {
      const auto* p = published::find_raw_performance(raw, table.agent, table.action_set, row.env);
      if (!p)
        throw std::runtime_error(
            fmt::format("{}: {} holds no raw performance of {} ({} {} {})", file, raw.publication,
                        table.table, agents::agent_name(table.agent),
                        gridworld::action_set_name(table.action_set), row.env));
      const auto s = raw_trial_mean_statistics(*p);
      const std::array<std::tuple<const char*, double, double>, 6> cells{{
          {"min", row.min, s.min},
          {"max", row.max, s.max},
          {"mean", row.mean, s.mean},
          {"median", row.median, s.median},
          {"q25", row.q25, s.q25},
          {"q75", row.q75, s.q75},
      }};
      for (const auto& [name, shown, value] : cells) {
        ++t.performance_cells;
        if (std::abs(shown - value) <= kTolerance + kSlack)
          ++t.performance_cells_equal;
        else
          t.differing.push_back({table.table, row.env, name, shown, value});
      }
    }
  return t;
}

}  // namespace vaup::verify
