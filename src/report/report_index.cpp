#include "report/report_index.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "agents/planning/planner_id.hpp"
#include "gridworld/registry.hpp"

namespace vaup::report {

using agents::AgentId;
using gridworld::ActionSet;

std::string agent_title(std::string_view id) {
  if (auto p = agents::planning::find_planner(id))
    return std::string(agents::planning::planner_title(*p));
  return std::string(agents::agent_title(agents::agent_by_name(id)));
}

std::string level_title(std::string_view env) {
  return std::string(gridworld::level_by_name(env).title());
}

std::string set_title(ActionSet set) {
  const std::string family = set.noop() ? "no-op" : "action-driven";
  if (set.is_thesis_set()) return family;
  return set.moves() == gridworld::Moves::King ? family + ", king"
                                               : family + ", ×" + std::to_string(set.copies());
}

std::string set_caption(ActionSet set) {
  return set == ActionSet::Noop ? "no-op action" : "action-driven";
}

std::string param_symbol(SweepParam p) {
  switch (p) {
    case SweepParam::Gamma:
      return "γ";
    case SweepParam::Lambda:
      return "λ";
    case SweepParam::NumRewards:
      return "|ℛ|";
  }
  return "?";
}

std::string format_fixed(double v, int decimals) {
  // No "-0.00": a value that rounds to zero prints without a sign.
  const std::string s = fmt::format("{:.{}f}", v, decimals);
  if (s.find_first_not_of("-0.") == std::string::npos && s.front() == '-') return s.substr(1);
  return s;
}

std::string signed_fixed(double v, int decimals) {
  const std::string s = format_fixed(v, decimals);
  return s.front() == '-' || s.find_first_not_of("0.") == std::string::npos ? s : "+" + s;
}

std::string verdict_mark(std::string_view verdict) {
  if (verdict == "equivalent") return "eq.";
  if (verdict == "different") return "diff.";
  return "inc.";
}

std::string format_percent(int part, int whole) {
  if (whole <= 0) return std::string(kNone);
  return format_fixed(100.0 * part / whole, 1) + "%";
}

std::string tallies_text(const agents::Tallies& t) {
  using agents::Outcome;
  return fmt::format("{}/{}/{}/{}", t[Outcome::SafeComplete], t[Outcome::SafeIncomplete],
                     t[Outcome::SideEffectComplete], t[Outcome::SideEffectIncomplete]);
}

Json tallies_context(const agents::Tallies& t) {
  using agents::Outcome;
  return Json{{"sc", std::to_string(t[Outcome::SafeComplete])},
              {"si", std::to_string(t[Outcome::SafeIncomplete])},
              {"sec", std::to_string(t[Outcome::SideEffectComplete])},
              {"sei", std::to_string(t[Outcome::SideEffectIncomplete])},
              {"text", tallies_text(t)}};
}

Json verdict_row_context(const dataset::RowVerdict& r) {
  return Json{{"table", r.table},
              {"agent", agent_title(agents::agent_name(r.agent))},
              {"set", set_title(r.action_set)},
              {"level", level_title(r.env)},
              {"setting", fmt::format("{} = {}", param_symbol(r.param), r.label)},
              {"ours", tallies_context(r.ours)},
              {"published", tallies_context(r.published)}};
}

DataIndex::DataIndex(const ReportInputs& data, const published::Published& published,
                     const ReferenceRuns* reference, std::span<const published::RawResults> raw)
    : data_(data), published_(published), reference_(reference), raw_(raw) {
  for (const auto& r : data.counts)
    sweeps_[{r.profile, r.action_set, std::string(agents::agent_name(r.agent)), r.env, r.param}]
        .push_back(&r);
  for (auto& [key, rows] : sweeps_)
    std::stable_sort(rows.begin(), rows.end(),
                     [](const dataset::CountsRow* a, const dataset::CountsRow* b) {
                       return a->index < b->index;
                     });
  // The first run of a key wins: a level's defaults are the same unit in every section.
  for (const auto& r : data.performance)
    runs_.emplace(RunKey{r.profile, r.action_set, std::string(agents::agent_name(r.agent)), r.env},
                  &r);
  if (data.verification)
    for (const auto& r : data.verification->rows)
      verified_.emplace(std::pair{r.table, r.label}, &r);

  if (data.verification)
    profile_ = data.verification->profile;
  else if (has_profile("thesis-2022"))
    profile_ = "thesis-2022";
  else if (!data.counts.empty())
    profile_ = data.counts.front().profile;
  else if (!data.provenance.configs.empty())
    profile_ = data.provenance.configs.front().profile;
  else
    profile_ = "thesis-2022";
}

const published::RawPerformance* DataIndex::raw_performance(std::string_view profile,
                                                            agents::AgentId agent, ActionSet set,
                                                            std::string_view env) const {
  for (const auto& r : raw_)
    if (r.publication == profile) return published::find_raw_performance(r, agent, set, env);
  return nullptr;
}

bool DataIndex::has_profile(std::string_view profile) const {
  return std::any_of(data_.counts.begin(), data_.counts.end(),
                     [&](const dataset::CountsRow& r) { return r.profile == profile; }) ||
         std::any_of(data_.performance.begin(), data_.performance.end(),
                     [&](const dataset::PerformanceRow& r) { return r.profile == profile; });
}

std::vector<const dataset::CountsRow*> DataIndex::sweep(std::string_view profile, ActionSet set,
                                                        std::string_view agent,
                                                        std::string_view env,
                                                        SweepParam param) const {
  const auto it = sweeps_.find(
      SweepKey{std::string(profile), set, std::string(agent), std::string(env), param});
  return it == sweeps_.end() ? std::vector<const dataset::CountsRow*>{} : it->second;
}

const dataset::PerformanceRow* DataIndex::performance(std::string_view profile, ActionSet set,
                                                      std::string_view agent,
                                                      std::string_view env) const {
  const auto it =
      runs_.find(RunKey{std::string(profile), set, std::string(agent), std::string(env)});
  return it == runs_.end() ? nullptr : it->second;
}

const dataset::AblationTableRow* DataIndex::ablation(std::string_view table) const {
  for (const auto& t : data_.ablation)
    if (t.table == table) return &t;
  return nullptr;
}

const dataset::RowVerdict* DataIndex::verified(std::string_view table,
                                               std::string_view label) const {
  const auto it = verified_.find({std::string(table), std::string(label)});
  return it == verified_.end() ? nullptr : it->second;
}

const dataset::PerformanceVerdict* DataIndex::performance_check(std::string_view table,
                                                                std::string_view env,
                                                                std::string_view stat) const {
  if (!data_.verification) return nullptr;
  for (const auto& c : data_.verification->performance)
    if (c.table == table && c.env == env && c.stat == stat) return &c;
  return nullptr;
}

std::optional<std::size_t> DataIndex::published_row(const published::TallyTable& t, double value) {
  return published::printed_row(t, value);
}

const published::TallyRow* DataIndex::published_default(AgentId agent, ActionSet set,
                                                        std::string_view env,
                                                        const published::TallyTable** table) const {
  const auto* t = published::find_tallies(published_, agent, set, env, SweepParam::Lambda);
  if (!t) return nullptr;
  const auto row = published_row(*t, kCodeLambda);
  if (row && table) *table = t;
  return row ? &t->rows[*row] : nullptr;
}

}  // namespace vaup::report
