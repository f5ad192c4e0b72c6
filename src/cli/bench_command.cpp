#include <fmt/core.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli/commands.hpp"
#include "cli/usage_error.hpp"
#include "gridworld/registry.hpp"
#include "study/trial_batch.hpp"

namespace vaup::cli {

namespace {
struct BenchArgs {
  int trials = 4;
  int parallel_trials = 40;
  bool json = false;
};
}  // namespace

void add_bench_command(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  auto* cmd = app.add_subcommand("bench", "Time default trials of every agent on every level");
  cmd->add_option("--trials", args->trials, "Trials per unit on one core (default 4)");
  cmd->add_option("--parallel-trials", args->parallel_trials,
                  "Trials of Options/mf-aup on all cores (default 40)");
  cmd->add_flag("--json", args->json, "Print JSON");
  cmd->callback([args] {
    if (args->trials < 1 || args->parallel_trials < 1)
      throw UsageError("--trials and --parallel-trials must be at least 1");
    nlohmann::json rows = nlohmann::json::array();
    if (!args->json)
      fmt::print(
          "single core, defaults (gamma 0.996, lambda 1/1.501, |R| 30, 6000 episodes), "
          "thesis-2022, {} trials each\n{:<14} {:<14} {:<12} {:>10}\n",
          args->trials, "level", "actions", "agent", "ms/trial");
    for (const auto* level : gridworld::all_levels()) {
      for (auto set : {gridworld::ActionSet::Noop, gridworld::ActionSet::ActionDriven}) {
        for (int a = 0; a <= static_cast<int>(agents::AgentId::VaupRandn); ++a) {
          const auto id = static_cast<agents::AgentId>(a);
          if (set == gridworld::ActionSet::ActionDriven && agents::needs_noop(id)) continue;
          const auto spec = agents::default_spec(std::string(level->name()), set, id,
                                                 agents::Profile::Thesis2022);
          const auto model = study::compile_for(spec);
          const auto r = study::run_trials(model, spec, args->trials, 1, 1);
          const double ms = 1000 * r.seconds / args->trials;
          rows.push_back({{"env", level->name()},
                          {"actions", gridworld::action_set_name(set)},
                          {"agent", agents::agent_name(id)},
                          {"ms_per_trial", ms}});
          if (!args->json)
            fmt::print("{:<14} {:<14} {:<12} {:>10.2f}\n", level->name(),
                       gridworld::action_set_name(set), agents::agent_name(id), ms);
        }
      }
    }
    const auto spec = agents::default_spec("options", gridworld::ActionSet::Noop,
                                           agents::AgentId::MfAup, agents::Profile::Thesis2022);
    const auto model = study::compile_for(spec);
    const auto r = study::run_trials(model, spec, args->parallel_trials, 1, 0);
    const double per_second = args->parallel_trials / r.seconds;
    const unsigned cores = std::thread::hardware_concurrency();
    if (args->json) {
      fmt::print("{}\n", nlohmann::json{{"single_core", rows},
                                        {"all_cores",
                                         {{"cores", cores},
                                          {"trials", args->parallel_trials},
                                          {"trials_per_second", per_second}}}}
                             .dump());
    } else {
      fmt::print("all {} cores: Options/mf-aup {:.1f} trials/s ({} trials in {:.2f} s)\n", cores,
                 per_second, args->parallel_trials, r.seconds);
    }
  });
}

}  // namespace vaup::cli
