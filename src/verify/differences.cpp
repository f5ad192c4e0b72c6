#include "verify/differences.hpp"

#include <fmt/format.h>

#include <map>
#include <stdexcept>
#include <tuple>

#include "gridworld/registry.hpp"
#include "study/config/unit.hpp"
#include "study/store/store_snapshot.hpp"
#include "verify/statistics.hpp"

namespace vaup::verify {

dataset::Differences measure_differences(const study::SuiteConfig& suite,
                                         const study::ResultStore& store) {
  using Key = std::tuple<std::string, agents::AgentId, std::string>;  // section, agent, level
  std::map<Key, const study::Unit*> runs;
  const auto units = study::plan_units(suite);
  std::vector<study::Unit> performance;
  for (const auto& u : units)
    if (u.study == study::StudyKind::Performance) {
      runs[{u.section, u.spec.agent, u.spec.env}] = &u;
      performance.push_back(u);
    }
  // Each file once (a base section's runs are the base of every switch of its action set).
  const study::StoreSnapshot stored(store, performance);

  dataset::Differences out;
  out.config = suite.file.generic_string();
  out.seed = suite.seed;
  out.trials = suite.trials;
  for (const auto& sec : suite.sections) {
    if (sec.switches.empty()) continue;
    if (sec.switches.size() > 1)
      throw std::invalid_argument(
          fmt::format("{}: section {} sets {} switches; a difference is measured one at a time",
                      suite.file.string(), sec.id, sec.switches.size()));
    const auto profile = sec.profile.value_or(suite.profile);
    const study::Section* base = nullptr;
    for (const auto& b : suite.sections)
      if (b.switches.empty() && b.action_set == sec.action_set &&
          b.profile.value_or(suite.profile) == profile)
        base = &b;
    if (!base)
      throw std::invalid_argument(fmt::format(
          "{}: section {} has no base section (same profile and action set, no switches)",
          suite.file.string(), sec.id));
    const auto [sw, value] = sec.switches.front();
    const auto& info = agents::kTextCodeSwitches[sw];
    for (const auto& env : sec.envs)
      for (auto agent : sec.performance) {
        const auto s = runs.find({sec.id, agent, env});
        const auto b = runs.find({base->id, agent, env});
        if (s == runs.end() || b == runs.end())
          throw std::invalid_argument(fmt::format("{}: {} {} {} has no base run in section {}",
                                                  suite.file.string(), sec.id,
                                                  agents::agent_name(agent), env, base->id));
        dataset::DifferenceRow row;
        row.name = std::string(info.name);
        row.value = std::string(info.values[static_cast<std::size_t>(value)]);
        row.profile = std::string(agents::rules_of(profile).name);
        row.action_set = *sec.action_set;
        row.agent = agent;
        row.env = env;
        row.base = stored.result(*b->second).tallies;
        row.switched = stored.result(*s->second).tallies;
        const auto best = gridworld::level_by_name(env).type().best;
        row.base_best = row.base[best];
        row.switched_best = row.switched[best];
        const auto d = share_difference(row.switched_best, row.switched.total(), row.base_best,
                                        row.base.total());
        row.effect = d.estimate;
        row.low = d.low;
        row.high = d.high;
        out.rows.push_back(std::move(row));
      }
  }
  return out;
}

}  // namespace vaup::verify
