// The ablation verdicts of `verify` (judge_tables.hpp): each published cell's mark against
// our seeds'.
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

// --- ablation -----------------------------------------------------------------------------

// The cell by the share of its seeds reaching the best outcome: the majority's mark, and the
// probability of the published mark in one draw (the thesis ran one seed) with its interval.
void judge_by_share(AblationVerdict& a, int seeds) {
  if (seeds < 1 || !a.share) return;
  a.seeds = seeds;
  const int best = static_cast<int>(std::lround(*a.share * seeds));
  if (2 * best != seeds) {
    a.majority = 2 * best > seeds;
    a.agrees_by_share = *a.majority == a.published;
  }
  const int marks = a.published ? best : seeds - best;
  const auto w = wilson_interval(marks, seeds);
  a.mark_probability = w.estimate;
  a.mark_low = w.low;
  a.mark_high = w.high;
}

}  // namespace

void verify_ablation(const Dataset& data, const Published& published, const VerifyOptions& o,
                     Verification& v) {
  if (!data.ablation) {
    v.notes.push_back("ablation.json absent: ablation verdicts skipped");
    return;
  }
  int tables = 0;
  for (const auto& ours : data.ablation->tables) {
    if (ours.profile != o.profile) continue;
    const auto* pub = find_ablation(published, ours.table);
    if (!pub) {
      v.notes.push_back(
          fmt::format("ablation table {}: the thesis prints no such table", ours.table));
      continue;
    }
    ++tables;
    for (const auto& cell : pub->cells) {
      AblationVerdict a;
      a.table = pub->table;
      a.agent = cell.agent;
      a.env = cell.env;
      a.published = cell.best;
      if (const auto* c = ours.cell(cell.agent, cell.env)) {
        a.ours = c->best;
        a.share = c->share;
        a.agrees = c->best == cell.best;
        judge_by_share(a, ours.seeds);
      }
      v.ablation.push_back(std::move(a));
    }
  }
  if (!tables)
    v.notes.push_back(fmt::format("ablation.json has no table of profile {}", o.profile));
}

}  // namespace vaup::verify
