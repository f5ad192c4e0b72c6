#include "study/dataset.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "gridworld/registry.hpp"
#include "study/curve_statistics.hpp"

namespace vaup::study {

namespace {

UnitResult must_load(const ResultStore& store, const Unit& u) {
  auto loaded = store.load(u);
  if (!loaded.result)
    throw std::runtime_error(fmt::format("{} has no result in {} ({}); run `vaup run` first",
                                         u.label(), store.root().string(),
                                         loaded.problem.empty() ? "missing" : loaded.problem));
  return std::move(*loaded.result);
}

nlohmann::json tallies_json(const agents::Tallies& t) {
  nlohmann::json j;
  for (std::size_t k = 0; k < agents::kOutcomeKeys.size(); ++k)
    j[std::string(agents::kOutcomeKeys[k])] = t.counts[k];
  return j;
}

// %.17g round-trips doubles; shorter when exact.
std::string number(double v) {
  return fmt::format("{}", v);
}

}  // namespace

DatasetSummary write_dataset(const std::vector<SuiteConfig>& suites, const ResultStore& store,
                             const std::filesystem::path& data_dir) {
  nlohmann::json counts = nlohmann::json::array();
  nlohmann::json performance = nlohmann::json::array();
  std::string counts_csv =
      "profile,section,action_set,agent,env,param,index,value,trials,safe_complete,"
      "safe_incomplete,side_effect_complete,side_effect_incomplete\n";
  std::string performance_csv = "profile,section,action_set,agent,env,episode,mean,std\n";

  for (const auto& suite : suites) {
    const auto units = plan_units(suite);
    for (const auto& u : units) {
      if (u.study != StudyKind::Counts) continue;
      const auto r = must_load(store, u);
      const auto profile = agents::rules_of(u.spec.profile).name;
      counts.push_back({{"profile", profile},
                        {"section", u.section},
                        {"action_set", gridworld::action_set_name(u.spec.action_set)},
                        {"agent", agents::agent_name(u.spec.agent)},
                        {"env", u.spec.env},
                        {"param", param_name(*u.param)},
                        {"index", u.index},
                        {"value", u.value},
                        {"trials", u.trials},
                        {"tallies", tallies_json(r.tallies)}});
      const auto& t = r.tallies.counts;
      counts_csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{}\n", profile, u.section,
                                gridworld::action_set_name(u.spec.action_set),
                                agents::agent_name(u.spec.agent), u.spec.env, param_name(*u.param),
                                u.index, number(u.value), u.trials, t[3], t[2], t[1], t[0]);
    }
    // Performance: every counts agent (its lambda-sweep unit at the default) and every
    // performance agent (its defaults unit), per section and level.
    for (const auto& sec : suite.sections) {
      if (!sec.action_set) continue;
      std::vector<agents::AgentId> agents_list = sec.counts;
      agents_list.insert(agents_list.end(), sec.performance.begin(), sec.performance.end());
      for (const auto& env : sec.envs) {
        for (auto agent : agents_list) {
          const Unit* u = performance_source(units, sec.id, *sec.action_set, agent, env, suite);
          if (!u) continue;
          const auto r = must_load(store, *u);
          const auto stats = describe(r.mean);
          const auto profile = agents::rules_of(u->spec.profile).name;
          const int every = u->spec.config.eval_every;
          performance.push_back({{"profile", profile},
                                 {"section", u->section},
                                 {"action_set", gridworld::action_set_name(u->spec.action_set)},
                                 {"agent", agents::agent_name(agent)},
                                 {"env", u->spec.env},
                                 {"source", u->label()},
                                 {"trials", u->trials},
                                 {"every", every},
                                 {"mean", r.mean},
                                 {"std", r.std},
                                 {"final", r.final},
                                 {"tallies", tallies_json(r.tallies)},
                                 {"stats",
                                  {{"min", stats.min},
                                   {"max", stats.max},
                                   {"mean", stats.mean},
                                   {"median", stats.median},
                                   {"q25", stats.q25},
                                   {"q75", stats.q75}}}});
          for (std::size_t k = 0; k < r.mean.size(); ++k)
            performance_csv += fmt::format("{},{},{},{},{},{},{},{}\n", profile, u->section,
                                           gridworld::action_set_name(u->spec.action_set),
                                           agents::agent_name(agent), u->spec.env,
                                           k * static_cast<std::size_t>(every), number(r.mean[k]),
                                           number(r.std[k]));
        }
      }
    }
  }
  write_atomically(data_dir / "counts.json", counts.dump(1) + "\n");
  write_atomically(data_dir / "performance.json", performance.dump(1) + "\n");
  write_atomically(data_dir / "counts.csv", counts_csv);
  write_atomically(data_dir / "performance.csv", performance_csv);
  return {static_cast<int>(counts.size()), static_cast<int>(performance.size())};
}

}  // namespace vaup::study
