// What the parts of the chapter "Beyond the thesis" share (report_extensions_parts.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "report/report_extensions_parts.hpp"

namespace vaup::report::extensions {

double best_share(const ExtensionRun& r) {
  return static_cast<double>(best_count(r.env, r.tallies)) / r.tallies.total();
}

std::string share_text(int x, int n) {
  return fmt::format("{}/{}", x, n);
}

std::string interval_text(const dataset::ShareContrast& c) {
  return fmt::format("{} [{}, {}]", points(c.effect), points(c.low), points(c.high));
}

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
                             agents::AgentId agent, int k, bool include, double scale) {
  return dataset::find_run(e.runs, set, env, agent, k, include, scale);
}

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

std::vector<std::string> level_columns() {
  std::vector<std::string> out;
  for (const auto* level : gridworld::thesis_levels())
    out.push_back(std::string(level->type().title).substr(0, 3));
  return out;
}

figures::HeatMap share_map(std::string row_title, std::string value_title, std::string mark_title) {
  figures::HeatMap map;
  map.column_labels = level_columns();
  map.row_title = std::move(row_title);
  map.column_title = "Level";
  map.value_title = std::move(value_title);
  map.sequential = true;
  map.mark_title = std::move(mark_title);
  return map;
}

std::string trials_range(const std::vector<const ExtensionRun*>& runs) {
  int lo = 0, hi = 0;
  for (const auto* r : runs) {
    const int n = r->tallies.total();
    lo = lo == 0 ? n : std::min(lo, n);
    hi = std::max(hi, n);
  }
  return lo == hi ? std::to_string(hi) : fmt::format("{}–{}", lo, hi);
}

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

}  // namespace vaup::report::extensions
