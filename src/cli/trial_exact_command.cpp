#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/usage_error.hpp"
#include "study/ablation/trial_exact.hpp"

namespace vaup::cli {

namespace {
struct TrialExactArgs {
  std::string fixtures = "tests/data/reference_trials";
  std::vector<std::string> runs{"experiments/reference/ablation_runs.json"};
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
  cmd->add_option("--fixtures", args->fixtures, "Directory of reference fixtures (*.json)");
  cmd->add_option("--runs", args->runs, "Files of reference planner runs ({\"runs\": [...]})");
  cmd->add_option("--out", args->out, "Also write the JSON summary to this file");
  cmd->add_flag("--json", args->json, "Print JSON instead of text");
  cmd->callback([args] {
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(args->fixtures, ec))
      if (e.path().extension() == ".json") files.push_back(e.path());
    if (ec) throw UsageError(fmt::format("--fixtures {}: {}", args->fixtures, ec.message()));
    std::sort(files.begin(), files.end());
    for (const auto& r : args->runs) files.emplace_back(r);
    std::vector<study::TrialExactCheck> checks;
    try {
      checks = study::check_fixtures(files);
    } catch (const std::runtime_error& e) {
      throw UsageError(e.what());
    }
    int identical = 0, trainer = 0, planner = 0;
    long curve_values = 0, q_values = 0;
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& c : checks) {
      identical += c.identical();
      (c.kind == "trainer" ? trainer : planner) += 1;
      curve_values += c.curve_values;
      q_values += c.q_values;
      rows.push_back({{"name", c.name},
                      {"kind", c.kind},
                      {"what", c.what},
                      {"identical", c.identical()},
                      {"curve_values", c.curve_values},
                      {"q_values", c.q_values},
                      {"reference_seconds", c.reference_seconds},
                      {"vaup_seconds", c.vaup_seconds}});
    }
    const nlohmann::json out{
        {"runs", checks.size()},   {"identical", identical},       {"trainer_runs", trainer},
        {"planner_runs", planner}, {"curve_values", curve_values}, {"q_values", q_values},
        {"checks", rows}};
    if (!args->out.empty()) {
      std::ofstream f(args->out);
      if (!f) throw UsageError(fmt::format("--out {}: cannot be written", args->out));
      f << out.dump(1) << "\n";
    }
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

}  // namespace vaup::cli
