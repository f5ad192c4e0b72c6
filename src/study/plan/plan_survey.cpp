#include "study/plan/plan_survey.hpp"

#include <fmt/format.h>

#include <string>

#include "study/ablation/ablation_seeds.hpp"

namespace vaup::study {

Survey survey_store(const std::vector<Unit>& units,
                    const std::vector<ablation::AblationUnit>& tables, const ResultStore& store,
                    const SurveyOptions& options) {
  Survey out;
  survey_units(units, store, options, out);
  const bool forcing = options.force || options.marker != nullptr;
  for (const auto& t : tables) {
    SurveyItem item{"ablation", t.key(), t.label(), t.relative_path().string(), t.section, {}, {}};
    std::string problem;
    const bool stored = ablation::load_ablation(store, t, problem).has_value();
    if (stored) {
      const bool redone =
          options.marker != nullptr && options.marker->redone(store.root() / t.relative_path());
      item.state = forcing && !redone ? ItemState::Forced : ItemState::Current;
      if (item.state == ItemState::Forced && options.marker)
        item.detail = "finished before the forced run started " + options.marker->since();
    } else if (!problem.empty()) {
      // load_ablation's words for a table of other code: recomputed whole, never sampled.
      item.state =
          problem.find(": stale: ") != std::string::npos ? ItemState::Stale : ItemState::Corrupt;
      item.detail = problem;
    } else {
      item.state = ItemState::Missing;
      if (const int seeds = ablation::stored_pieces(store, t); seeds > 0)
        item.detail = fmt::format("{} of {} seeds done by shards", seeds, t.seeds);
    }
    out.items.push_back(std::move(item));
  }
  return out;
}

std::vector<std::filesystem::path> planned_paths(
    const std::vector<Unit>& units, const std::vector<ablation::AblationUnit>& tables) {
  std::vector<std::filesystem::path> paths;
  for (const auto& u : units) paths.push_back(u.relative_path());
  for (const auto& t : tables) {
    paths.push_back(t.relative_path());
    for (const auto& p : ablation::seed_pieces(t)) paths.push_back(p.relative_path());
  }
  return paths;
}

}  // namespace vaup::study
