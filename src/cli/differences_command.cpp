#include <fmt/core.h>

#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/usage_error.hpp"
#include "dataset/differences.hpp"
#include "study/config_error.hpp"
#include "study/result_store.hpp"
#include "study/suite_config.hpp"
#include "verify/differences.hpp"

namespace vaup::cli {

namespace {
struct DifferencesArgs {
  std::string config = "experiments/text_vs_code.json";
  std::string results = "report/data/units";
  std::string out = "report/data/differences.json";
  bool write = false;
};
}  // namespace

void add_differences_command(CLI::App& app) {
  auto args = std::make_shared<DifferencesArgs>();
  auto* cmd = app.add_subcommand(
      "differences",
      "Each text-versus-code difference on its own: its effect on the best-outcome share");
  cmd->add_option("-c,--config", args->config,
                  "The suite with one switch per section (default experiments/text_vs_code.json)");
  cmd->add_option("--results", args->results, "Unit result store (default report/data/units)");
  cmd->add_option("-o,--out", args->out,
                  "Where --write puts the record (default report/data/differences.json)");
  cmd->add_flag("--write", args->write, "Write the record to --out");
  cmd->callback([args] {
    dataset::Differences d;
    try {
      const auto suite = study::load_suite(args->config);
      d = verify::measure_differences(suite, study::ResultStore(args->results));
    } catch (const study::ConfigError& e) {
      throw UsageError(e.what());
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    } catch (const std::runtime_error& e) {
      throw UsageError(e.what());
    }
    fmt::print("{:<17} {:<13} {:<12} {:<13} {:<12} {:>6} {:>6} {:>22}\n", "switch", "profile",
               "value", "action set", "agent", "base", "with", "effect [95%]");
    for (const auto& r : d.rows)
      fmt::print(
          "{:<17} {:<13} {:<12} {:<13} {:<12} {:>6} {:>6} {:>+6.0f} [{:+4.0f}, {:+4.0f}] {}\n",
          r.name, r.profile, r.value, gridworld::action_set_name(r.action_set),
          agents::agent_name(r.agent), r.base_best, r.switched_best, 100 * r.effect, 100 * r.low,
          100 * r.high, r.env);
    if (args->write) {
      try {
        dataset::write_text_file(args->out, dataset::differences_json(d));
      } catch (const dataset::DatasetError& e) {
        throw UsageError(e.what());
      }
      fmt::print("wrote {}\n", args->out);
    }
  });
}

}  // namespace vaup::cli
