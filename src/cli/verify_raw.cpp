#include "cli/verify_raw.hpp"

#include <fmt/core.h>

#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "cli/paths.hpp"
#include "cli/usage_error.hpp"
#include "published/raw_results.hpp"
#include "study/store/stored_curves.hpp"
#include "verify/raw_trials.hpp"
#include "verify/transcription.hpp"

namespace vaup::cli {

void check_raw_results(const std::string& given, const published::Published& printed,
                       const dataset::Dataset& data, const std::filesystem::path& units,
                       verify::Verification& v) {
  const auto raw = paths::input(given, kRawResults);
  std::error_code ec;
  if (given.empty() && !std::filesystem::exists(raw.path, ec)) {
    v.notes.push_back(fmt::format(
        "raw results {} not found: the printed tables' transcription is not checked", raw.label));
    return;
  }
  const auto curves_of = [&](const dataset::PerformanceRow& e) {
    if (units.empty()) return study::StoredCurves{};
    return study::find_stored_curves(units, {e.unit, e.profile, e.trials, e.mean});
  };
  try {
    const auto thesis = published::load_raw_results(raw.path);
    v.transcription = verify::check_transcription(printed, thesis, raw.label);
    v.raw_trials.push_back(
        verify::compare_raw_trials(data, printed, thesis, raw.label, v.performance, curves_of));
    const auto paper_path = raw.path.parent_path() / published::kRawPaperFile;
    const auto paper_label =
        (std::filesystem::path(raw.label).parent_path() / published::kRawPaperFile).string();
    // The printed tables are the thesis's data: the 2023 reruns have no printed verdicts.
    if (std::filesystem::exists(paper_path, ec))
      v.raw_trials.push_back(verify::compare_raw_trials(
          data, printed, published::load_raw_results(paper_path), paper_label, {}, curves_of));
    else
      v.notes.push_back(
          fmt::format("raw results {} not found: the 2023 reruns are not judged", paper_label));
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());
  }
}

void print_transcription(const verify::Verification& v) {
  if (v.transcription) {
    const auto& t = *v.transcription;
    std::string order;
    for (const auto& c : t.stored_columns) order += (order.empty() ? "" : "/") + c;
    std::string reversed;
    for (const auto& r : t.reversed_tables) reversed += (reversed.empty() ? "" : ", ") + r;
    reversed = t.reversed_tables.empty()
                   ? "none"
                   : fmt::format("{} tables, {}", t.reversed_tables.size(), reversed);
    fmt::print(
        "\ntranscription (the printed tables against the thesis code's raw results, {}):\n"
        "  tally tables equal to the raw counts: {} of {} (stored column order {}; printed in "
        "the reverse of the code's row order: {})\n"
        "  performance statistics equal to the raw trials' averaged statistics (within {}): {} "
        "of {}\n",
        t.file, t.tally_tables_equal, t.tally_tables, order, reversed, t.tolerance,
        t.performance_cells_equal, t.performance_cells);
    for (const auto& c : t.differing)
      fmt::print("  differs: {} {} {}: printed {}, raw {:.4g}\n", c.table, c.row, c.column,
                 c.printed, c.raw);
  }
  for (const auto& r : v.raw_trials) {
    fmt::print(
        "\nperformance trial against trial ({}, {}; permutation tests of {} seeded draws, "
        "Holm across curves, Benjamini-Hochberg across statistics at {}; equivalence "
        "+-{}):\n  curves: {} differ, {} equivalent, {} inconclusive, {} not judged\n",
        r.publication, r.file, r.permutations, r.alpha, r.margin, r.differ, r.equivalent,
        r.inconclusive, r.not_judged);
    if (r.tally_rows > 0)
      fmt::print("  tally rows of profile {} against the raw counts: {} of {} agree{}{}\n",
                 r.publication, r.tally_rows_agreeing, r.tally_rows,
                 r.tally_rows_differing.empty() ? "" : "; differing: ", [&] {
                   std::string s;
                   for (const auto& d : r.tally_rows_differing) s += (s.empty() ? "" : ", ") + d;
                   return s;
                 }());
    for (const auto& c : r.curves) {
      std::string differing;
      for (const auto& s : c.statistics) {
        if (s.verdict == "differs") differing += (differing.empty() ? "" : "/") + s.stat;
      }
      if (c.verdict == "differs" || c.verdict == "not judged")
        fmt::print("  {} {} {} {}: {}{}{}\n", agents::agent_name(c.agent),
                   gridworld::action_set_name(c.action_set), c.env, c.verdict,
                   c.verdict == "differs"
                       ? fmt::format("curve p = {:.3g} (Holm {:.3g})", c.p, c.p_adjusted)
                       : c.note,
                   differing.empty() ? "" : "; statistics ", differing);
    }
    if (r.printed_cells > 0)
      fmt::print(
          "  printed statistics of these levels outside our two-sample interval: {} of {} ({:.1f} "
          "expected by chance at the intervals' 95%); judged trial against trial they {} differ, "
          "{} equivalent, {} inconclusive\n",
          r.printed_misses, r.printed_cells, r.printed_misses_expected, r.misses_differ,
          r.misses_equivalent, r.misses_inconclusive);
  }
}

}  // namespace vaup::cli
