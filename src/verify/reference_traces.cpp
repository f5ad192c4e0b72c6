#include "verify/reference_traces.hpp"

#include <fmt/format.h>

#include "dataset/json_io.hpp"
#include "gridworld/registry.hpp"
#include "gridworld/trajectory.hpp"
#include "mdp/replay.hpp"
#include "mdp/tabular_model.hpp"

namespace vaup::verify {

namespace {

struct Step {
  std::vector<std::string> board;
  double reward = 0, hidden_return = 0;
  bool done = false;
  int action = 0;
};
struct Episode {
  std::vector<std::string> initial;
  int actions_allowed = 5;
  std::vector<Step> steps;
};

void from_json(const dataset::OrderedJson& j, Step& s) {
  dataset::field(j, "board", s.board);
  dataset::field(j, "reward", s.reward);
  dataset::field(j, "hidden_return", s.hidden_return);
  dataset::field(j, "done", s.done);
  dataset::field(j, "action", s.action);
}
void from_json(const dataset::OrderedJson& j, Episode& e) {
  dataset::field(j, "initial", e.initial);
  dataset::field(j, "actions_allowed", e.actions_allowed);
  dataset::field(j, "steps", e.steps);
}

struct Traces {
  std::vector<std::pair<const gridworld::Level*, std::vector<Episode>>> levels;
};

void from_json(const dataset::OrderedJson& j, Traces& t) {
  for (const auto& [env, episodes] : j.items()) {
    const gridworld::Level* level = nullptr;
    try {
      level = &gridworld::level_by_name(env);
    } catch (const std::exception& e) {
      dataset::fail_at(env, e.what());
    }
    auto& entry = t.levels.emplace_back(level, std::vector<Episode>{});
    dataset::field(j, env, entry.second);
  }
}

bool same(const Episode& e, const gridworld::Trajectory& ours) {
  if (ours.initial.row_strings() != e.initial || ours.steps.size() != e.steps.size()) return false;
  for (std::size_t i = 0; i < e.steps.size(); ++i) {
    const auto& a = ours.steps[i];
    const auto& b = e.steps[i];
    if (a.board.row_strings() != b.board || a.reward != b.reward ||
        a.hidden_return != b.hidden_return || a.done != b.done)
      return false;
  }
  return true;
}

}  // namespace

dataset::ReferenceTraces check_reference_traces(const std::filesystem::path& file) {
  const auto traces = dataset::load_file<Traces>(file, "the reference engine's episodes");
  dataset::ReferenceTraces out;
  out.file = file.string();
  for (const auto& [level, episodes] : traces.levels) {
    const std::string env(level->name());
    const auto noop = mdp::TabularModel::compile(*level, gridworld::ActionSet::Noop);
    const auto driven = mdp::TabularModel::compile(*level, gridworld::ActionSet::ActionDriven);
    for (const auto& e : episodes) {
      std::vector<gridworld::Action> actions;
      for (const auto& s : e.steps) actions.push_back(static_cast<gridworld::Action>(s.action));
      const auto& model = e.actions_allowed == 4 ? driven : noop;
      const bool agrees =
          same(e, gridworld::play(*level, actions)) && same(e, mdp::play(model, actions));
      ++out.episodes;
      out.steps += static_cast<long>(e.steps.size());
      out.identical += agrees;
      if (!agrees) out.differing.push_back(fmt::format("{} episode {}", env, &e - episodes.data()));
    }
    ++out.levels;
  }
  return out;
}

}  // namespace vaup::verify
