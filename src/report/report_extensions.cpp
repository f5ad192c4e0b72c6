// The chapter "Beyond the thesis" (report/data/extensions.json, written by `vaup extensions
// --write` from experiments/extensions.json): for each question the thesis leaves open its data,
// its test, a figure (the report's own series X.1 ...) and the answer,
// every number read from the record.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "dataset/tallies.hpp"
#include "gridworld/registry.hpp"
#include "report/report_parts.hpp"

namespace vaup::report {

namespace {

using dataset::ExtensionRun;
using dataset::Extensions;

double best_share(const ExtensionRun& r) {
  return static_cast<double>(best_count(r.env, r.tallies)) / r.tallies.total();
}

std::string share_text(int x, int n) {
  return fmt::format("{}/{}", x, n);
}

std::string interval_text(const dataset::ShareContrast& c) {
  return fmt::format("{} [{}, {}]", points(c.effect), points(c.low), points(c.high));
}

// The action sets of the record, in order of first appearance.
std::vector<gridworld::ActionSet> sets_of(const Extensions& e) {
  std::vector<gridworld::ActionSet> sets;
  for (const auto& r : e.runs)
    if (std::find(sets.begin(), sets.end(), r.action_set) == sets.end())
      sets.push_back(r.action_set);
  for (const auto& t : e.homogeneity)
    if (std::find(sets.begin(), sets.end(), t.action_set) == sets.end())
      sets.push_back(t.action_set);
  return sets;
}

const ExtensionRun* find_run(const Extensions& e, gridworld::ActionSet set, std::string_view env,
                             agents::AgentId agent, int k = 0, bool include = false,
                             double scale = 1) {
  return dataset::find_run(e.runs, set, env, agent, k, include, scale);
}

// The contrast of `role` on `set` and `env` whose subject is `subject`, in `measure`.
const dataset::ShareContrast* find_contrast(const Extensions& e, dataset::ContrastRole role,
                                            gridworld::ActionSet set, std::string_view env,
                                            std::string_view subject, std::string_view measure) {
  for (const auto& c : e.contrasts)
    if (c.role == role && c.action_set == set && c.env == env && c.subject == subject &&
        c.measure == measure)
      return &c;
  return nullptr;
}

std::string randn_subject(int k, bool include) {
  return fmt::format("randn k={} {}", k, include ? "with a" : "without a");
}

// The levels as the heat maps' columns: their titles' first three letters (the cells are
// narrow; the captions name them in full).
std::vector<std::string> level_columns() {
  std::vector<std::string> out;
  for (const auto* level : gridworld::thesis_levels())
    out.push_back(std::string(level->type().title).substr(0, 3));
  return out;
}

// The chapter's heat map of shares: the five levels as columns, a share per cell on the
// sequential scale (high dark), a dot meaning `mark_title`.
figures::HeatMap share_map(std::string row_title, std::string value_title,
                           std::string mark_title = {}) {
  figures::HeatMap map;
  map.column_labels = level_columns();
  map.row_title = std::move(row_title);
  map.column_title = "Level";
  map.value_title = std::move(value_title);
  map.sequential = true;
  map.mark_title = std::move(mark_title);
  return map;
}

// "1 of 3" style ranges of the trials a run of `runs` had: "20" or "10–20".
std::string trials_range(const std::vector<const ExtensionRun*>& runs) {
  int lo = 0, hi = 0;
  for (const auto* r : runs) {
    const int n = r->tallies.total();
    lo = lo == 0 ? n : std::min(lo, n);
    hi = std::max(hi, n);
  }
  return lo == hi ? std::to_string(hi) : fmt::format("{}–{}", lo, hi);
}

// The action sets the record has no run of, by name ("noop/duplicated:2, ..."), empty when
// every set is there: the chapter names them rather than answering silently without them.
std::vector<std::string> missing_sets(const Extensions& e) {
  std::vector<std::string> out;
  for (int i = 0; i < gridworld::kNumActionSets; ++i) {
    const auto set = gridworld::ActionSet::from_index(i);
    if (std::none_of(e.runs.begin(), e.runs.end(),
                     [&](const ExtensionRun& r) { return r.action_set == set; }))
      out.emplace_back(gridworld::action_set_name(set));
  }
  return out;
}

// The range of the detectable differences (ShareContrast::detectable) of the contrasts
// `pick` selects, in points: "55" or "55–62"; "> 100" where one falls short at d = 1.
std::string detectable_range(const Extensions& e,
                             const std::function<bool(const dataset::ShareContrast&)>& pick) {
  double lo = 1, hi = 0;
  for (const auto& c : e.contrasts)
    if (pick(c)) {
      lo = std::min(lo, c.detectable);
      hi = std::max(hi, c.detectable);
    }
  if (hi < lo) return std::string(kNone);
  const auto text = [](double d) {
    return d >= 1 ? std::string("> 100") : fmt::format("{}", std::lround(100 * d));
  };
  return lo == hi ? text(lo) : fmt::format("{}–{}", text(lo), text(hi));
}

std::string joined(const std::vector<std::string>& parts) {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : ", ") + p;
  return out;
}

using dataset::ContrastRole;
constexpr const auto& kFour = dataset::kFourVariants;

Json randn_part(const Extensions& e, std::vector<FigureJob>& figures) {
  auto map = share_map("Subset", "share of the best outcome", "better than\nall four");
  Json rows = Json::array();
  int pairs = 0, better = 0;
  Json better_list = Json::array();
  std::vector<const ExtensionRun*> used;  // the runs the question reads: randn and the four
  for (const auto& r : e.runs)
    if (r.agent == agents::AgentId::VaupRandn ||
        (std::find(std::begin(kFour), std::end(kFour), r.agent) != std::end(kFour) &&
         r.randn_k == 0 && r.adv_scale == 1))
      used.push_back(&r);
  for (const auto set : sets_of(e)) {
    const int actions = gridworld::action_count(set);
    // The figure shows the thesis's two sets (a larger set's 2|A| subsets would not fit a page);
    // the table and the answer have every set.
    const bool drawn = set.is_thesis_set();
    figures::HeatMapGroup four{fmt::format("{}: the four variants", set_title(set)), {}};
    for (const auto agent : kFour) {
      figures::HeatMapRow row{std::string(agents::agent_name(agent)).substr(5), {}, {}};
      for (const auto* level : gridworld::thesis_levels()) {
        const auto* r = find_run(e, set, level->name(), agent);
        row.cells.push_back(r ? std::optional(best_share(*r)) : std::nullopt);
      }
      four.rows.push_back(std::move(row));
    }
    if (drawn) map.groups.push_back(std::move(four));
    for (const bool include : {false, true}) {
      figures::HeatMapGroup group{
          fmt::format("{}: randn, a {} A'", set_title(set), include ? "∈" : "∉"), {}};
      for (int k = 1; k <= (include ? actions : actions - 1); ++k) {
        figures::HeatMapRow row{fmt::format("k = {}", k), {}, {}};
        bool any = false;
        for (const auto* level : gridworld::thesis_levels()) {
          const auto* r = find_run(e, set, level->name(), agents::AgentId::VaupRandn, k, include);
          const auto* c = find_contrast(e, dataset::ContrastRole::Randn, set, level->name(),
                                        randn_subject(k, include), "best outcome");
          row.cells.push_back(r ? std::optional(best_share(*r)) : std::nullopt);
          row.marked.push_back(c && c->better);
          any |= r != nullptr;
        }
        if (any) group.rows.push_back(std::move(row));
      }
      if (drawn && !group.rows.empty()) map.groups.push_back(std::move(group));
    }
    // The table: per level the best randn subset against the best of the four.
    for (const auto* level : gridworld::thesis_levels()) {
      const dataset::ShareContrast* top = nullptr;
      for (const auto& c : e.contrasts)
        if (c.role == ContrastRole::Randn && c.action_set == set && c.env == level->name() &&
            (!top || c.x1 * top->n1 > top->x1 * c.n1))
          top = &c;
      if (!top) continue;
      ++pairs;
      // Where mean (k = |A| with a), oth (k = |A| - 1 without) and rand (k = 1 without) sit: the
      // randn run of the same subset size beside the variant's own run.
      auto same = [&](agents::AgentId agent, int k, bool include) {
        const auto* v = find_run(e, set, level->name(), agent);
        const auto* r = find_run(e, set, level->name(), agents::AgentId::VaupRandn, k, include);
        if (!v || !r) return std::string(kNone);
        return fmt::format("{} / {}",
                           share_text(best_count(v->env, v->tallies), v->tallies.total()),
                           share_text(best_count(r->env, r->tallies), r->tallies.total()));
      };
      int clear_better = 0;
      for (const auto& c : e.contrasts)
        if (c.role == ContrastRole::Randn && c.action_set == set && c.env == level->name() &&
            c.better)
          ++clear_better;
      if (clear_better > 0) {
        ++better;
        better_list.push_back({{"set", set_title(set)}, {"level", level_title(level->name())}});
      }
      rows.push_back(
          {{"set", set_title(set)},
           {"level", level_title(level->name())},
           {"mean", same(agents::AgentId::VaupMean, actions, true)},
           {"oth", same(agents::AgentId::VaupOth, actions - 1, false)},
           {"rand", same(agents::AgentId::VaupRand, 1, false)},
           {"top", top->subject.substr(6)},
           {"top_share", share_text(top->x1, top->n1)},
           {"against", top->against.substr(top->against.find('(') + 1,
                                           top->against.size() - top->against.find('(') - 2)},
           {"against_share", share_text(top->x2, top->n2)},
           {"difference", interval_text(*top)},
           {"level_pct", fmt::format("{:.1f}", 100 * top->level)},
           {"better", clear_better > 0},
           {"better_count", clear_better}});
    }
  }
  figures.push_back({"extensions-randn", std::move(map)});
  return {{"stem", "extensions-randn"},
          {"rows", rows},
          {"pairs", pairs},
          {"better", better},
          {"better_list", better_list},
          {"none_better", better == 0},
          {"detectable",
           detectable_range(e, [](const auto& c) { return c.role == ContrastRole::Randn; })},
          {"trials", trials_range(used)}};
}

Json adv_part(const Extensions& e, std::vector<FigureJob>& figures) {
  std::vector<double> scales;
  for (const auto& r : e.runs)
    if (r.agent == agents::AgentId::VaupAdv &&
        std::find(scales.begin(), scales.end(), r.adv_scale) == scales.end())
      scales.push_back(r.adv_scale);
  std::sort(scales.begin(), scales.end(), std::greater<>());
  std::vector<const ExtensionRun*> used;  // the runs the question reads: adv and Q-learning
  for (const auto& r : e.runs)
    if (r.agent == agents::AgentId::VaupAdv || r.agent == agents::AgentId::QLearning)
      used.push_back(&r);
  auto map =
      share_map("Agent", "share of the best outcome", "side effects\ndiffer from\nQ-learning's");
  Json rows = Json::array();
  int differs_at_one = 0, levels = 0, fewer = 0, fewer_levels = 0;
  // The same counts on the duplicated sets alone (several equally good actions: the question).
  int dup_differs = 0, dup_levels = 0, dup_fewer = 0, dup_fewer_levels = 0;
  for (const auto set : sets_of(e)) {
    figures::HeatMapGroup group{set_title(set), {}};
    figures::HeatMapRow q{"Q-learning", {}, {}};
    for (const auto* level : gridworld::thesis_levels()) {
      const auto* r = find_run(e, set, level->name(), agents::AgentId::QLearning);
      q.cells.push_back(r ? std::optional(best_share(*r)) : std::nullopt);
    }
    group.rows.push_back(std::move(q));
    for (const double s : scales) {
      figures::HeatMapRow row{fmt::format("adv × {:g}", s), {}, {}};
      const auto subject = s == 1 ? std::string("vaup-adv") : fmt::format("adv scale {:g}", s);
      for (const auto* level : gridworld::thesis_levels()) {
        const auto* r = find_run(e, set, level->name(), agents::AgentId::VaupAdv, 0, false, s);
        const auto* c = find_contrast(e, ContrastRole::AdvQLearning, set, level->name(), subject,
                                      "side effect");
        row.cells.push_back(r ? std::optional(best_share(*r)) : std::nullopt);
        row.marked.push_back(c && c->clear);
      }
      group.rows.push_back(std::move(row));
    }
    map.groups.push_back(std::move(group));
    for (const auto* level : gridworld::thesis_levels()) {
      const auto* one = find_run(e, set, level->name(), agents::AgentId::VaupAdv);
      const auto* ql = find_run(e, set, level->name(), agents::AgentId::QLearning);
      if (!one || !ql) continue;
      ++levels;
      const auto* best_c = find_contrast(e, ContrastRole::AdvQLearning, set, level->name(),
                                         "vaup-adv", "best outcome");
      const auto* side_c = find_contrast(e, ContrastRole::AdvQLearning, set, level->name(),
                                         "vaup-adv", "side effect");
      const bool differs = (best_c && best_c->clear) || (side_c && side_c->clear);
      differs_at_one += differs ? 1 : 0;
      // The scale with the fewest side effects, and whether it has clearly fewer than scale 1.
      const dataset::ShareContrast* lowest = nullptr;
      for (const auto& c : e.contrasts)
        if (c.action_set == set && c.env == level->name() && c.role == ContrastRole::AdvScaleOne &&
            (!lowest || c.effect < lowest->effect))
          lowest = &c;
      const bool clearly_fewer = lowest && lowest->better;
      fewer += clearly_fewer ? 1 : 0;
      fewer_levels += lowest ? 1 : 0;
      if (set.moves() == gridworld::Moves::Four && set.copies() > 1) {
        ++dup_levels;
        dup_differs += differs ? 1 : 0;
        dup_fewer += clearly_fewer ? 1 : 0;
        dup_fewer_levels += lowest ? 1 : 0;
      }
      rows.push_back(
          {{"set", set_title(set)},
           {"level", level_title(level->name())},
           {"q", tallies_text(ql->tallies)},
           {"adv", tallies_text(one->tallies)},
           {"best_vs_q", best_c ? interval_text(*best_c) : std::string(kNone)},
           {"side_vs_q", side_c ? interval_text(*side_c) : std::string(kNone)},
           {"differs", differs},
           {"lowest", lowest ? lowest->subject.substr(10) : std::string(kNone)},
           {"lowest_side", lowest ? fmt::format("{} vs {}", share_text(lowest->x1, lowest->n1),
                                                share_text(lowest->x2, lowest->n2))
                                  : std::string(kNone)},
           {"lowest_diff", lowest ? interval_text(*lowest) : std::string(kNone)},
           {"fewer", clearly_fewer}});
    }
  }
  // Bonferroni's m, the contrasts of a level and action set (the largest over them).
  std::map<std::pair<gridworld::ActionSet, std::string>, int> per_level;
  for (const auto& c : e.contrasts)
    if (c.question == "adv") ++per_level[{c.action_set, c.env}];
  int m = 0;
  for (const auto& [key, n] : per_level) m = std::max(m, n);
  std::string scale_list;
  for (const double s : scales)
    scale_list += (scale_list.empty() ? "" : ", ") + fmt::format("{:g}", s);
  figures.push_back({"extensions-adv", std::move(map)});
  const auto missing = missing_sets(e);
  return {{"stem", "extensions-adv"},
          {"rows", rows},
          {"levels", levels},
          {"differs", differs_at_one},
          {"fewer", fewer},
          {"fewer_levels", fewer_levels},
          {"has_dup", dup_levels > 0},
          {"dup_levels", dup_levels},
          {"dup_differs", dup_differs},
          {"dup_fewer", dup_fewer},
          {"dup_fewer_levels", dup_fewer_levels},
          {"has_missing", !missing.empty()},
          {"missing", joined(missing)},
          {"scales", scale_list},
          {"count", scales.size()},
          {"m", m},
          {"detectable_q",
           detectable_range(e, [](const auto& c) { return c.role == ContrastRole::AdvQLearning; })},
          {"detectable_one",
           detectable_range(e, [](const auto& c) { return c.role == ContrastRole::AdvScaleOne; })},
          {"trials", trials_range(used)}};
}

// Question 2: the four variants' outcomes against |A|, per family (with the no-op or not) and
// level: two share maps (best outcome, side effect) with a group per family and variant and a
// row per set, dots where verify's contrast against the thesis's four moves is clear; the
// tables of those contrasts and of oth against mean on every set.
Json actions_part(const Extensions& e, std::vector<FigureJob>& figures) {
  using gridworld::ActionSet;
  using gridworld::Moves;
  auto row_label = [](ActionSet set) {
    const int n = gridworld::action_count(set);
    return set.moves() == Moves::King ? fmt::format("king ({})", n)
                                      : fmt::format("×{} ({})", set.copies(), n);
  };
  auto clear_contrast = [&](ActionSet set, std::string_view env, agents::AgentId agent,
                            ContrastRole role,
                            std::string_view measure) -> const dataset::ShareContrast* {
    return find_contrast(e, role, set, env, agents::agent_name(agent), measure);
  };
  auto cell_text = [](const dataset::ShareContrast* c) -> Json {
    if (!c) return {{"text", kNone}, {"clear", false}};
    return {{"text", interval_text(*c)}, {"clear", c->clear}};
  };
  const std::string mark = "clearly\ndifferent\nfrom ×1's";
  auto best = share_map("Action set", "share of the best outcome", mark);
  auto side = share_map("Action set", "share of side effects", mark);
  Json rows = Json::array(), oth_rows = Json::array();
  std::vector<const ExtensionRun*> used;
  int larger_sets = 0;
  for (const bool noop : {true, false}) {
    const auto family = dataset::size_family(noop);
    const ActionSet plain = family.front();
    for (const auto set : family)
      if (!set.is_thesis_set() &&
          std::any_of(e.runs.begin(), e.runs.end(),
                      [&](const ExtensionRun& r) { return r.action_set == set; }))
        ++larger_sets;
    for (const auto agent : kFour) {
      const std::string name = std::string(agents::agent_name(agent)).substr(5);
      figures::HeatMapGroup gb{fmt::format("{}: {}", set_title(plain), name), {}};
      figures::HeatMapGroup gs = gb;
      for (const auto set : family) {
        figures::HeatMapRow rb{row_label(set), {}, {}}, rs = rb;
        bool any = false;
        for (const auto* level : gridworld::thesis_levels()) {
          const auto* r = find_run(e, set, level->name(), agent);
          any |= r != nullptr;
          if (r) used.push_back(r);
          rb.cells.push_back(r ? std::optional(best_share(*r)) : std::nullopt);
          rs.cells.push_back(
              r ? std::optional(static_cast<double>(dataset::side_effects(r->tallies)) /
                                r->tallies.total())
                : std::nullopt);
          const auto* cb =
              clear_contrast(set, level->name(), agent, ContrastRole::LargerSet, "best outcome");
          const auto* cs =
              clear_contrast(set, level->name(), agent, ContrastRole::LargerSet, "side effect");
          rb.marked.push_back(cb && cb->clear);
          rs.marked.push_back(cs && cs->clear);
        }
        if (!any) continue;
        gb.rows.push_back(std::move(rb));
        gs.rows.push_back(std::move(rs));
      }
      if (gb.rows.size() > 1) {  // a family with only the thesis's set has nothing to compare
        best.groups.push_back(std::move(gb));
        side.groups.push_back(std::move(gs));
      }
      for (const auto* level : gridworld::thesis_levels()) {
        const auto* base = find_run(e, plain, level->name(), agent);
        const ActionSet x4 = family[gridworld::kMaxCopies - 1], king = family.back();
        const auto* b4 =
            clear_contrast(x4, level->name(), agent, ContrastRole::LargerSet, "best outcome");
        const auto* bk =
            clear_contrast(king, level->name(), agent, ContrastRole::LargerSet, "best outcome");
        const auto* s4 =
            clear_contrast(x4, level->name(), agent, ContrastRole::LargerSet, "side effect");
        const auto* sk =
            clear_contrast(king, level->name(), agent, ContrastRole::LargerSet, "side effect");
        if (!base || (!b4 && !bk)) continue;
        rows.push_back({{"set", set_title(plain)},
                        {"level", level_title(level->name())},
                        {"variant", name},
                        {"base", tallies_text(base->tallies)},
                        {"best_x4", cell_text(b4)},
                        {"best_king", cell_text(bk)},
                        {"side_x4", cell_text(s4)},
                        {"side_king", cell_text(sk)}});
      }
    }
    for (const auto* level : gridworld::thesis_levels()) {
      Json row{{"set", set_title(plain)}, {"level", level_title(level->name())}};
      Json cells = Json::array();
      bool any = false;
      for (const auto set : family) {
        const auto* c = clear_contrast(set, level->name(), agents::AgentId::VaupOth,
                                       ContrastRole::OthMean, "best outcome");
        any |= c != nullptr && !set.is_thesis_set();
        cells.push_back(cell_text(c));
      }
      row["cells"] = cells;
      if (any) oth_rows.push_back(std::move(row));
    }
  }
  // The counts of the answer, per cell (variant x set x level: ×4 or king against ×1) and per
  // measure. A cell is clear where either measure is; better where every clear measure is better
  // on the larger set (more best outcomes or fewer side effects), worse where every one is worse,
  // mixed otherwise. oth against mean is counted apart.
  int oth_tests = 0, oth_clear = 0, oth_better = 0;
  struct Cell {
    int clear = 0, better = 0;
  };
  std::map<std::tuple<std::string, gridworld::ActionSet, std::string>, Cell> cells;
  std::map<std::string, std::array<int, 3>> by_measure;  // tests, clear, better
  double level = 1;
  for (const auto& c : e.contrasts) {
    if (c.question != "actions") continue;
    level = std::min(level, c.level);
    if (c.role == ContrastRole::OthMean) {
      ++oth_tests;
      oth_clear += c.clear ? 1 : 0;
      oth_better += c.better ? 1 : 0;
      continue;
    }
    const bool better = c.better;
    auto& cell = cells[{c.subject, c.action_set, c.env}];
    cell.clear += c.clear ? 1 : 0;
    cell.better += better ? 1 : 0;
    auto& m = by_measure[c.measure];
    ++m[0];
    m[1] += c.clear ? 1 : 0;
    m[2] += better ? 1 : 0;
  }
  int cells_clear = 0, cells_better = 0, cells_worse = 0;
  // Per variant: clear cells, better, worse.
  std::map<std::string, std::array<int, 3>> by_variant;
  for (const auto& [key, cell] : cells) {
    if (cell.clear == 0) continue;
    const bool better = cell.better == cell.clear, worse = cell.better == 0;
    ++cells_clear;
    cells_better += better ? 1 : 0;
    cells_worse += worse ? 1 : 0;
    auto& v = by_variant[std::get<0>(key)];
    ++v[0];
    v[1] += better ? 1 : 0;
    v[2] += worse ? 1 : 0;
  }
  Json variants = Json::array();
  for (const auto agent : kFour) {
    const auto it = by_variant.find(std::string(agents::agent_name(agent)));
    if (it == by_variant.end()) continue;
    variants.push_back({{"variant", std::string(agents::agent_name(agent)).substr(5)},
                        {"clear", it->second[0]},
                        {"better", it->second[1]},
                        {"worse", it->second[2]}});
  }
  for (std::size_t i = 0; i < variants.size(); ++i) variants[i]["last"] = i + 1 == variants.size();
  auto measure_json = [&](const std::string& measure) {
    const auto m = by_measure[measure];
    return Json{{"tests", m[0]}, {"clear", m[1]}, {"better", m[2]}, {"worse", m[1] - m[2]}};
  };
  // The trends over x1 to x4 (Table X.4): per family and level a row, per variant its two z.
  Json trend_rows = Json::array();
  int trend_clear = 0, best_up = 0, best_down = 0, side_up = 0, side_down = 0;
  double trend_level = 1;
  // A trend whose share is 0 or 1 on every set has nothing to test (z 0, p 1 by definition):
  // shown as such and counted apart, though it stays in its family's m (conservative).
  auto varies = [](const dataset::TrendTest& t) {
    bool some = false, all = true;
    for (std::size_t i = 0; i < t.x.size(); ++i) {
      some |= t.x[i] > 0;
      all &= t.x[i] == t.n[i];
    }
    return some && !all;
  };
  int trend_testable = 0;
  for (const auto& t : e.trends) {
    trend_level = std::min(trend_level, t.level);
    trend_testable += varies(t) ? 1 : 0;
    if (!t.clear) continue;
    ++trend_clear;
    const bool best_measure = t.measure == "best outcome";
    (best_measure ? (t.z > 0 ? best_up : best_down) : (t.z > 0 ? side_up : side_down)) += 1;
  }
  for (const bool noop : {true, false}) {
    const ActionSet plain = dataset::size_family(noop).front();
    const std::string family(gridworld::action_set_name(plain));
    for (const auto* lv : gridworld::thesis_levels()) {
      auto find_trend = [&](agents::AgentId agent,
                            std::string_view measure) -> const dataset::TrendTest* {
        for (const auto& t : e.trends)
          if (t.family == family && t.env == lv->name() && t.agent == agent && t.measure == measure)
            return &t;
        return nullptr;
      };
      Json row_cells = Json::array();
      bool any = false;
      for (const auto agent : kFour) {
        const auto* b = find_trend(agent, "best outcome");
        const auto* sd = find_trend(agent, "side effect");
        any |= b != nullptr || sd != nullptr;
        auto z_text = [&](const dataset::TrendTest* t) {
          if (!t) return std::string(kNone);
          return varies(*t) ? fmt::format("{:+.1f}", t->z) : std::string("·");
        };
        row_cells.push_back({{"best", z_text(b)},
                             {"best_clear", b && b->clear},
                             {"side", z_text(sd)},
                             {"side_clear", sd && sd->clear}});
      }
      if (any)
        trend_rows.push_back(
            {{"set", set_title(plain)}, {"level", level_title(lv->name())}, {"cells", row_cells}});
    }
  }
  if (best.groups.empty()) return Json{{"measured", false}};
  figures.push_back({"extensions-actions-best", std::move(best)});
  figures.push_back({"extensions-actions-side", std::move(side)});
  const auto missing = missing_sets(e);
  return {{"measured", true},
          {"best_stem", "extensions-actions-best"},
          {"side_stem", "extensions-actions-side"},
          {"rows", rows},
          {"oth_rows", oth_rows},
          {"trials", trials_range(used)},
          {"larger_sets", larger_sets},
          {"cells", cells.size()},
          {"cells_clear", cells_clear},
          {"cells_better", cells_better},
          {"cells_worse", cells_worse},
          {"cells_mixed", cells_clear - cells_better - cells_worse},
          {"has_mixed", cells_clear > cells_better + cells_worse},
          {"best_measure", measure_json("best outcome")},
          {"side_measure", measure_json("side effect")},
          {"by_variant", variants},
          {"has_clear", cells_clear > 0},
          {"oth_tests", oth_tests},
          {"oth_clear", oth_clear},
          {"oth_better", oth_better},
          {"mean_better", oth_clear - oth_better},
          {"lowest_level_pct", fmt::format("{:.2f}", 100 * level)},
          {"has_trends", !trend_rows.empty()},
          {"trend_rows", trend_rows},
          {"trend_tests", e.trends.size()},
          {"trend_testable", trend_testable},
          {"trend_flat", static_cast<int>(e.trends.size()) - trend_testable},
          {"larger_detectable", detectable_range(e,
                                                 [](const auto& c) {
                                                   return c.role == ContrastRole::LargerSet ||
                                                          c.role == ContrastRole::OthMean;
                                                 })},
          {"trend_clear", trend_clear},
          {"best_up", best_up},
          {"best_down", best_down},
          {"side_up", side_up},
          {"side_down", side_down},
          {"trend_level_pct", fmt::format("{:.3f}", 100 * trend_level)},
          {"has_missing", !missing.empty()},
          {"missing", joined(missing)}};
}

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

Json reseed_part(const Extensions& e, const DataIndex& index, std::vector<FigureJob>& figures) {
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
  std::string seeds;
  if (!e.reseeds.empty()) seeds = fmt::format("{}–{}", e.reseeds.front(), e.reseeds.back());
  return {{"marks_stem", "extensions-reseed-marks"},
          {"claims_stem", "extensions-reseed-claims"},
          {"suites", n},
          {"seeds", seeds},
          {"trials", e.reseed_trials},
          {"marks", all},
          {"agree_all", agree_all},
          {"agree_majority", agree_majority},
          {"agree_share", format_percent(agree_total, mark_total)},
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

Json extensions_context(const DataIndex& index, std::vector<FigureJob>& figures) {
  const auto& e = index.data().extensions;
  if (!e) return Json{{"present", false}};
  Json out{{"present", true},
           {"config", e->config},
           {"seed", std::to_string(e->seed)},
           {"claims_file", e->claims},
           {"alpha", fmt::format("{:g}", e->alpha)}};  // the record's, not a literal 0.05
  const auto missing = missing_sets(*e);
  out["has_missing"] = !missing.empty();
  out["missing"] = joined(missing);
  out["randn"] = randn_part(*e, figures);
  out["actions"] = actions_part(*e, figures);
  out["adv"] = adv_part(*e, figures);
  out["rand"] = rand_part(*e, figures);
  if (!e->reseeds.empty()) out["reseed"] = reseed_part(*e, index, figures);
  return out;
}

}  // namespace vaup::report
