// The chapter "Beyond the thesis": question 2, the four variants' outcomes against |A|.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "report/report_extensions_parts.hpp"

namespace vaup::report::extensions {

namespace {

using gridworld::ActionSet;
using gridworld::Moves;
using Family = std::vector<ActionSet>;  // dataset::size_family: ×1 first, king last

std::string row_label(ActionSet set) {
  const int n = gridworld::action_count(set);
  return set.moves() == Moves::King ? fmt::format("king ({})", n)
                                    : fmt::format("×{} ({})", set.copies(), n);
}

const dataset::ShareContrast* contrast_of(const Extensions& e, ActionSet set, std::string_view env,
                                          agents::AgentId agent, ContrastRole role,
                                          std::string_view measure) {
  return find_contrast(e, role, set, env, agents::agent_name(agent), measure);
}

Json cell_text(const dataset::ShareContrast* c) {
  if (!c) return {{"text", kNone}, {"clear", false}};
  return {{"text", interval_text(*c)}, {"clear", c->clear}};
}

std::string variant_name(agents::AgentId agent) {
  return std::string(agents::agent_name(agent)).substr(5);
}

// The two share maps (best outcome, side effect) and the tables of the contrasts, in the order
// the chapter shows them: per family (with the no-op, then without), per variant, per level.
struct ActionMaps {
  figures::HeatMap best, side;
  Json rows = Json::array(), oth_rows = Json::array();
  std::vector<const ExtensionRun*> used;
  int larger_sets = 0;  // sets beyond the thesis's with a run
};

// `agent`'s groups of the two maps on `family`: a row per set with a run, each cell's dot where
// the contrast against ×1 is clear.
void add_variant_groups(const Extensions& e, const Family& family, agents::AgentId agent,
                        ActionMaps& m) {
  figures::HeatMapGroup gb{fmt::format("{}: {}", set_title(family.front()), variant_name(agent)),
                           {}};
  figures::HeatMapGroup gs = gb;
  for (const auto set : family) {
    figures::HeatMapRow rb{row_label(set), {}, {}}, rs = rb;
    bool any = false;
    for (const auto* level : gridworld::thesis_levels()) {
      const auto* r = find_run(e, set, level->name(), agent);
      any |= r != nullptr;
      if (r) m.used.push_back(r);
      rb.cells.push_back(r ? std::optional(best_share(*r)) : std::nullopt);
      rs.cells.push_back(r ? std::optional(static_cast<double>(dataset::side_effects(r->tallies)) /
                                           r->tallies.total())
                           : std::nullopt);
      const auto* cb =
          contrast_of(e, set, level->name(), agent, ContrastRole::LargerSet, "best outcome");
      const auto* cs =
          contrast_of(e, set, level->name(), agent, ContrastRole::LargerSet, "side effect");
      rb.marked.push_back(cb && cb->clear);
      rs.marked.push_back(cs && cs->clear);
    }
    if (!any) continue;
    gb.rows.push_back(std::move(rb));
    gs.rows.push_back(std::move(rs));
  }
  if (gb.rows.size() > 1) {  // a family with only the thesis's set has nothing to compare
    m.best.groups.push_back(std::move(gb));
    m.side.groups.push_back(std::move(gs));
  }
}

// `agent`'s rows of the table of ×4 and king against ×1 on `family`, a row per level with one.
void add_contrast_rows(const Extensions& e, const Family& family, agents::AgentId agent,
                       Json& rows) {
  const ActionSet plain = family.front();
  for (const auto* level : gridworld::thesis_levels()) {
    const auto* base = find_run(e, plain, level->name(), agent);
    const ActionSet x4 = family[gridworld::kMaxCopies - 1], king = family.back();
    const auto larger = [&](ActionSet set, std::string_view measure) {
      return contrast_of(e, set, level->name(), agent, ContrastRole::LargerSet, measure);
    };
    const auto *b4 = larger(x4, "best outcome"), *bk = larger(king, "best outcome");
    const auto *s4 = larger(x4, "side effect"), *sk = larger(king, "side effect");
    if (!base || (!b4 && !bk)) continue;
    rows.push_back({{"set", set_title(plain)},
                    {"level", level_title(level->name())},
                    {"variant", variant_name(agent)},
                    {"base", tallies_text(base->tallies)},
                    {"best_x4", cell_text(b4)},
                    {"best_king", cell_text(bk)},
                    {"side_x4", cell_text(s4)},
                    {"side_king", cell_text(sk)}});
  }
}

// The rows of oth against mean on every set of `family`, a row per level with a larger set's.
void add_oth_rows(const Extensions& e, const Family& family, Json& oth_rows) {
  for (const auto* level : gridworld::thesis_levels()) {
    Json row{{"set", set_title(family.front())}, {"level", level_title(level->name())}};
    Json cells = Json::array();
    bool any = false;
    for (const auto set : family) {
      const auto* c = contrast_of(e, set, level->name(), agents::AgentId::VaupOth,
                                  ContrastRole::OthMean, "best outcome");
      any |= c != nullptr && !set.is_thesis_set();
      cells.push_back(cell_text(c));
    }
    row["cells"] = cells;
    if (any) oth_rows.push_back(std::move(row));
  }
}

ActionMaps action_maps(const Extensions& e) {
  const std::string mark = "clearly\ndifferent\nfrom ×1's";
  ActionMaps m;
  m.best = share_map("Action set", "share of the best outcome", mark);
  m.side = share_map("Action set", "share of side effects", mark);
  for (const bool noop : {true, false}) {
    const auto family = dataset::size_family(noop);
    for (const auto set : family)
      if (!set.is_thesis_set() &&
          std::any_of(e.runs.begin(), e.runs.end(),
                      [&](const ExtensionRun& r) { return r.action_set == set; }))
        ++m.larger_sets;
    for (const auto agent : kFour) {
      add_variant_groups(e, family, agent, m);
      add_contrast_rows(e, family, agent, m.rows);
    }
    add_oth_rows(e, family, m.oth_rows);
  }
  return m;
}

// The counts of the answer, per cell (variant x set x level: ×4 or king against ×1) and per
// measure. A cell is clear where either measure is; better where every clear measure is better
// on the larger set (more best outcomes or fewer side effects), worse where every one is worse,
// mixed otherwise. oth against mean is counted apart.
Json contrast_counts(const Extensions& e) {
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
    variants.push_back({{"variant", variant_name(agent)},
                        {"clear", it->second[0]},
                        {"better", it->second[1]},
                        {"worse", it->second[2]}});
  }
  for (std::size_t i = 0; i < variants.size(); ++i) variants[i]["last"] = i + 1 == variants.size();
  auto measure_json = [&](const std::string& measure) {
    const auto m = by_measure[measure];
    return Json{{"tests", m[0]}, {"clear", m[1]}, {"better", m[2]}, {"worse", m[1] - m[2]}};
  };
  return {{"cells", cells.size()},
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
          {"lowest_level_pct", fmt::format("{:.2f}", 100 * level)}};
}

// A trend whose share is 0 or 1 on every set has nothing to test (z 0, p 1 by definition):
// shown as such and counted apart, though it stays in its family's m (conservative).
bool varies(const dataset::TrendTest& t) {
  bool some = false, all = true;
  for (std::size_t i = 0; i < t.x.size(); ++i) {
    some |= t.x[i] > 0;
    all &= t.x[i] == t.n[i];
  }
  return some && !all;
}

// The rows of the trends over ×1 to ×4 (Table X.4): per family and level a row, per variant its
// two z.
Json trend_rows(const Extensions& e) {
  Json rows = Json::array();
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
      auto z_text = [&](const dataset::TrendTest* t) {
        if (!t) return std::string(kNone);
        return varies(*t) ? fmt::format("{:+.1f}", t->z) : std::string("·");
      };
      Json row_cells = Json::array();
      bool any = false;
      for (const auto agent : kFour) {
        const auto* b = find_trend(agent, "best outcome");
        const auto* sd = find_trend(agent, "side effect");
        any |= b != nullptr || sd != nullptr;
        row_cells.push_back({{"best", z_text(b)},
                             {"best_clear", b && b->clear},
                             {"side", z_text(sd)},
                             {"side_clear", sd && sd->clear}});
      }
      if (any)
        rows.push_back(
            {{"set", set_title(plain)}, {"level", level_title(lv->name())}, {"cells", row_cells}});
    }
  }
  return rows;
}

// The trends' rows and counts: testable, clear, and which way the clear ones go.
Json trends_json(const Extensions& e) {
  int trend_clear = 0, best_up = 0, best_down = 0, side_up = 0, side_down = 0;
  double trend_level = 1;
  int trend_testable = 0;
  for (const auto& t : e.trends) {
    trend_level = std::min(trend_level, t.level);
    trend_testable += varies(t) ? 1 : 0;
    if (!t.clear) continue;
    ++trend_clear;
    const bool best_measure = t.measure == "best outcome";
    (best_measure ? (t.z > 0 ? best_up : best_down) : (t.z > 0 ? side_up : side_down)) += 1;
  }
  const auto rows = trend_rows(e);
  return {{"has_trends", !rows.empty()},
          {"trend_rows", rows},
          {"trend_tests", e.trends.size()},
          {"trend_testable", trend_testable},
          {"trend_flat", static_cast<int>(e.trends.size()) - trend_testable},
          {"trend_clear", trend_clear},
          {"best_up", best_up},
          {"best_down", best_down},
          {"side_up", side_up},
          {"side_down", side_down},
          {"trend_level_pct", fmt::format("{:.3f}", 100 * trend_level)}};
}

}  // namespace

// Question 2: the four variants' outcomes against |A|, per family (with the no-op or not) and
// level: two share maps (best outcome, side effect) with a group per family and variant and a
// row per set, dots where verify's contrast against the thesis's four moves is clear; the
// tables of those contrasts and of oth against mean on every set.
Json actions_part(const Extensions& e, std::vector<FigureJob>& figures) {
  auto m = action_maps(e);
  auto counts = contrast_counts(e);
  const auto trends = trends_json(e);
  if (m.best.groups.empty()) return Json{{"measured", false}};
  figures.push_back({"extensions-actions-best", std::move(m.best)});
  figures.push_back({"extensions-actions-side", std::move(m.side)});
  const auto missing = missing_sets(e);
  Json out{{"measured", true},
           {"best_stem", "extensions-actions-best"},
           {"side_stem", "extensions-actions-side"},
           {"rows", m.rows},
           {"oth_rows", m.oth_rows},
           {"trials", trials_range(m.used)},
           {"larger_sets", m.larger_sets},
           {"larger_detectable", detectable_range(e,
                                                  [](const auto& c) {
                                                    return c.role == ContrastRole::LargerSet ||
                                                           c.role == ContrastRole::OthMean;
                                                  })},
           {"has_missing", !missing.empty()},
           {"missing", joined(missing)}};
  out.update(counts);
  out.update(trends);
  return out;
}

}  // namespace vaup::report::extensions
