// The chapter "Beyond the thesis": question 1, the randn subsets, and the adversary.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "report/report_extensions_parts.hpp"

namespace vaup::report::extensions {

namespace {

// The figure's groups of `set`: the four variants' shares of the best outcome, then randn's per
// subset size, with and without a, dotted where a subset is clearly better than all four.
void add_randn_groups(const Extensions& e, gridworld::ActionSet set, figures::HeatMap& map) {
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
}

}  // namespace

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
    add_randn_groups(e, set, map);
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

namespace {

// Q-learning's and adv's shares of the best outcome on `set`, adv's a row per scale, dotted where
// its side effects clearly differ from Q-learning's.
figures::HeatMapGroup adv_group(const Extensions& e, gridworld::ActionSet set,
                                const std::vector<double>& scales) {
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
      const auto* c =
          find_contrast(e, ContrastRole::AdvQLearning, set, level->name(), subject, "side effect");
      row.cells.push_back(r ? std::optional(best_share(*r)) : std::nullopt);
      row.marked.push_back(c && c->clear);
    }
    group.rows.push_back(std::move(row));
  }
  return group;
}

// The counts of adv's answer over the levels and sets, and on the duplicated sets alone
// (several equally good actions: the question).
struct AdvCounts {
  int differs_at_one = 0, levels = 0, fewer = 0, fewer_levels = 0;
  int dup_differs = 0, dup_levels = 0, dup_fewer = 0, dup_fewer_levels = 0;
};

// Adv at scale 1 against Q-learning on `set`, a row per level with both, and the scale with the
// fewest side effects against scale 1.
void add_adv_rows(const Extensions& e, gridworld::ActionSet set, AdvCounts& n, Json& rows) {
  for (const auto* level : gridworld::thesis_levels()) {
    const auto* one = find_run(e, set, level->name(), agents::AgentId::VaupAdv);
    const auto* ql = find_run(e, set, level->name(), agents::AgentId::QLearning);
    if (!one || !ql) continue;
    ++n.levels;
    const auto* best_c = find_contrast(e, ContrastRole::AdvQLearning, set, level->name(),
                                       "vaup-adv", "best outcome");
    const auto* side_c =
        find_contrast(e, ContrastRole::AdvQLearning, set, level->name(), "vaup-adv", "side effect");
    const bool differs = (best_c && best_c->clear) || (side_c && side_c->clear);
    n.differs_at_one += differs ? 1 : 0;
    // The scale with the fewest side effects, and whether it has clearly fewer than scale 1.
    const dataset::ShareContrast* lowest = nullptr;
    for (const auto& c : e.contrasts)
      if (c.action_set == set && c.env == level->name() && c.role == ContrastRole::AdvScaleOne &&
          (!lowest || c.effect < lowest->effect))
        lowest = &c;
    const bool clearly_fewer = lowest && lowest->better;
    n.fewer += clearly_fewer ? 1 : 0;
    n.fewer_levels += lowest ? 1 : 0;
    if (set.moves() == gridworld::Moves::Four && set.copies() > 1) {
      ++n.dup_levels;
      n.dup_differs += differs ? 1 : 0;
      n.dup_fewer += clearly_fewer ? 1 : 0;
      n.dup_fewer_levels += lowest ? 1 : 0;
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

}  // namespace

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
  AdvCounts n;
  for (const auto set : sets_of(e)) {
    map.groups.push_back(adv_group(e, set, scales));
    add_adv_rows(e, set, n, rows);
  }
  // Bonferroni's m, the contrasts of a level and action set (the largest over them).
  std::map<std::pair<gridworld::ActionSet, std::string>, int> per_level;
  for (const auto& c : e.contrasts)
    if (c.question == "adv") ++per_level[{c.action_set, c.env}];
  int m = 0;
  for (const auto& [key, count] : per_level) m = std::max(m, count);
  std::string scale_list;
  for (const double s : scales)
    scale_list += (scale_list.empty() ? "" : ", ") + fmt::format("{:g}", s);
  figures.push_back({"extensions-adv", std::move(map)});
  const auto missing = missing_sets(e);
  return {{"stem", "extensions-adv"},
          {"rows", rows},
          {"levels", n.levels},
          {"differs", n.differs_at_one},
          {"fewer", n.fewer},
          {"fewer_levels", n.fewer_levels},
          {"has_dup", n.dup_levels > 0},
          {"dup_levels", n.dup_levels},
          {"dup_differs", n.dup_differs},
          {"dup_fewer", n.dup_fewer},
          {"dup_fewer_levels", n.dup_fewer_levels},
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

}  // namespace vaup::report::extensions
