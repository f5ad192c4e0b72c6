#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>
#include "cli/out_file.hpp"
#include "dataset/reference_evidence.hpp"

#include "cli/commands.hpp"
#include "cli/paths.hpp"
#include "cli/usage_error.hpp"
#include "study/ablation/trial_exact.hpp"

namespace vaup::cli {

namespace {
struct TrialExactArgs {
  std::string fixtures;           // empty: the shipped tests/data/reference_trials
  std::vector<std::string> runs;  // empty: the shipped experiments/reference/ablation_runs.json
  std::string out;
  bool json = false;
};
}  // namespace

void add_trial_exact_command(CLI::App& app) {
  auto args = std::make_shared<TrialExactArgs>();
  auto* cmd = app.add_subcommand(
      "trial-exact",
      "Rerun every seeded run of the thesis code (the reference fixtures) with --rng reference "
      "and compare bit for bit");
  cmd->add_option(
      "--fixtures", args->fixtures,
      "Directory of reference fixtures (*.json) " + paths::shipped_default(paths::kFixtures));
  cmd->add_option("--runs", args->runs,
                  "Files of reference planner runs ({\"runs\": [...]}) " +
                      paths::shipped_default(paths::kReferenceRuns));
  cmd->add_option("-o,--out", args->out, "Also write the JSON summary to this file");
  cmd->add_flag("--json", args->json, "Print JSON instead of text");
  cmd->callback([args] {
    check_out_option(args->out);
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    const auto fixtures = paths::input(args->fixtures, paths::kFixtures);
    for (const auto& e : std::filesystem::directory_iterator(fixtures.path, ec))
      if (e.path().extension() == ".json") files.push_back(e.path());
    if (ec)
      throw UsageError(fmt::format("--fixtures {}: {}", fixtures.path.string(), ec.message()));
    std::sort(files.begin(), files.end());
    for (const auto& r : paths::inputs(args->runs, paths::kReferenceRuns)) files.push_back(r.path);
    std::vector<study::TrialExactCheck> checks;
    try {
      checks = study::check_fixtures(files);
    } catch (const std::runtime_error& e) {
      throw UsageError(e.what());
    }
    dataset::TrialExact summary;
    summary.runs = static_cast<long>(checks.size());
    for (const auto& c : checks) {
      summary.identical += c.identical() ? 1 : 0;
      (c.kind == "trainer" ? summary.trainer_runs : summary.planner_runs) += 1;
      summary.curve_values += c.curve_values;
      summary.q_values += c.q_values;
      summary.checks.push_back({c.name, c.kind, c.what, c.identical(), c.curve_values, c.q_values,
                                c.reference_seconds, c.vaup_seconds});
    }
    const long identical = summary.identical;
    const long trainer = summary.trainer_runs, planner = summary.planner_runs;
    const long curve_values = summary.curve_values, q_values = summary.q_values;
    const dataset::Json out(summary);
    write_out_option(args->out, out);
    if (args->json) {
      fmt::print("{}\n", out.dump());
    } else {
      for (const auto& c : checks)
        fmt::print("{} {:<60} reference {:>8.1f} s, vaup {:>8.4f} s\n",
                   c.identical() ? "identical" : "DIFFERENT", c.what, c.reference_seconds,
                   c.vaup_seconds);
      fmt::print(
          "trial-exact on {} of {} seeded runs of the thesis code ({} trainer units: {} curve "
          "values, {} Q-values; {} Table 5.1 plans)\n",
          identical, checks.size(), trainer, curve_values, q_values, planner);
    }
    if (identical != static_cast<int>(checks.size())) throw CommandExit(1, "");
  });
}

VAUP_REGISTER_COMMAND(add_trial_exact_command, 150);

}  // namespace vaup::cli
