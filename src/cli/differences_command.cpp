#include <fmt/core.h>

#include <memory>
#include <string>

#include "base/owned_file.hpp"
#include "cli/commands.hpp"
#include "cli/paths.hpp"
#include "cli/suite_options.hpp"
#include "cli/usage_error.hpp"
#include "dataset/differences.hpp"
#include "dataset/manifest.hpp"
#include "study/config/suite_config.hpp"
#include "study/store/result_store.hpp"
#include "verify/differences.hpp"

namespace vaup::cli {

namespace {
struct DifferencesArgs {
  SuiteOptions suite;  // one --config (default the shipped text_vs_code.json), --data, --results
  std::string out;     // empty: <data>/differences.json
  bool write = false;
};
}  // namespace

void add_differences_command(CLI::App& app) {
  auto args = std::make_shared<DifferencesArgs>();
  auto* cmd = app.add_subcommand(
      "differences",
      "Each text-versus-code difference on its own: its effect on the best-outcome share");
  add_suite_options(cmd, args->suite,
                    {.config_help = "The suite with one switch per section " +
                                    paths::shipped_default(paths::kTextVsCodeConfig),
                     .fallback = paths::kTextVsCodeConfig,
                     .one_config = true,
                     .sets = false});
  cmd->add_option("-o,--out", args->out,
                  "Where --write puts the record (default <data>/differences.json)");
  cmd->add_flag("--write", args->write, "Write the record to --out");
  cmd->callback([args] {
    // Where --write puts the record, checked before anything is measured.
    const auto out = args->out.empty()
                         ? std::filesystem::path(args->suite.data) / dataset::kDifferencesFile
                         : std::filesystem::path(args->out);
    if (args->write) {
      paths::check_writable_file(
          out, args->out.empty() ? "--data " + args->suite.data : "--out " + args->out);
      // A file of the user's at the record's name is refused, never replaced.
      try {
        base::check_replaceable(out, dataset::written_by_vaup, "vaup differences");
      } catch (const base::ForeignFile& e) {
        throw UsageError(e.what());
      }
    }
    dataset::Differences d;
    as_usage_error([&] {
      const auto config = args->suite.config_files().front();
      auto suite = study::load_suite(config.path);
      suite.file = config.label;  // the record names it as the user did (paths.hpp)
      d = verify::measure_differences(suite, study::ResultStore(args->suite.store()));
    });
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
        dataset::write_text_file(out, dataset::differences_json(d));
      } catch (const dataset::DatasetError& e) {
        throw UsageError(e.what());
      }
      fmt::print("wrote {}\n", out.string());
    }
  });
}

VAUP_REGISTER_COMMAND(add_differences_command, 170);

}  // namespace vaup::cli
