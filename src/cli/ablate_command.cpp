#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "agents/agent_id.hpp"
#include "agents/planning/planner_id.hpp"
#include "cli/commands.hpp"
#include "cli/numeric_checks.hpp"
#include "cli/paths.hpp"
#include "cli/train_options.hpp"
#include "cli/usage_error.hpp"
#include "gridworld/frame.hpp"
#include "gridworld/registry.hpp"
#include "report/figures/frame_png.hpp"
#include "study/ablation/ablation.hpp"
#include "study/ablation/ablation_unit.hpp"
#include "study/ablation/published.hpp"
#include "study/config/limits.hpp"

namespace vaup::cli {

namespace {

struct AblateArgs {
  std::string table;
  std::uint64_t seed = kDefaultSeed;
  int seeds = 20;
  int jobs = 0;
  std::string profile = "thesis-2022";
  std::optional<int> episodes;
  std::string frames;
  bool json = false;
  std::string rng = "vaup";
};

std::string title_of(const std::string& agent) {
  if (auto p = agents::planning::find_planner(agent))
    return std::string(agents::planning::planner_title(*p));
  return std::string(agents::agent_title(agents::agent_by_name(agent)));
}

std::string mark(bool best) {
  return best ? "✓" : "✗";
}

// Pads to `width` display columns; the marks are one column but three bytes.
std::string pad(const std::string& s, std::size_t width) {
  std::size_t cols = 0;
  for (unsigned char c : s) cols += (c & 0xC0) != 0x80;
  return s + std::string(cols < width ? width - cols : 0, ' ');
}

void print_text(const study::ablation::AblationTable& t) {
  fmt::print("Table {} · {} · {} · seed {} · {} seed(s) · {} episodes\n", t.table,
             gridworld::action_set_name(t.action_set), agents::rules_of(t.profile).name, t.seed,
             t.seeds, t.episodes);
  fmt::print(
      "each cell: ours at seed {}, share of the {} seed(s) at the best outcome | published\n",
      t.seed, t.seeds);
  constexpr std::size_t kRow = 24, kCol = 16;
  std::string header = pad("", kRow);
  for (const auto& env : t.envs)
    header += pad(std::string(gridworld::level_by_name(env).title()), kCol);
  fmt::print("{}\n", header);
  int agree = 0, agree_majority = 0, total = 0;
  for (const auto& agent : t.agents) {
    std::string line = pad(title_of(agent), kRow);
    for (const auto& env : t.envs) {
      const auto& c = t.cell(agent, env);
      std::string cell = fmt::format("{} {:.2f}", mark(c.best), c.share);
      if (c.published) {
        cell += " | " + mark(*c.published);
        ++total;
        agree += c.best == *c.published;
        agree_majority += (c.share >= 0.5) == *c.published;
      }
      line += pad(cell, kCol);
    }
    fmt::print("{}\n", line);
  }
  fmt::print(
      "agreement with the published grid: {}/{} cells at seed {}, {}/{} by majority of seeds\n",
      agree, total, t.seed, agree_majority, total);
  fmt::print("time {:.2f} s\n", t.seconds);
}

void write_frames(const study::ablation::AblationTable& t, const std::filesystem::path& dir) {
  const auto base = dir / t.table;
  for (const auto& c : t.cells) {
    if (c.frames.empty()) continue;
    const auto& level = gridworld::level_by_name(c.env);
    const std::string stem = c.agent + "-" + c.env;
    const auto episode = base / stem;
    std::filesystem::create_directories(episode);
    figures::write_png(gridworld::to_rgb(level, c.frames.back()), base / (stem + ".png"));
    for (std::size_t k = 0; k < c.frames.size(); ++k)
      figures::write_png(gridworld::to_rgb(level, c.frames[k]),
                         episode / fmt::format("{:02}.png", k));
  }
}

}  // namespace

void add_ablate_command(CLI::App& app) {
  auto args = std::make_shared<AblateArgs>();
  auto* cmd = app.add_subcommand(
      "ablate", "Run an ablation table of the thesis (5.1, 5.2, 5.3) against the published grid");
  cmd->add_option("--table", args->table, "5.1 (planning AUP), 5.2 (no-op), 5.3 (action-driven)")
      ->required();
  cmd->add_option("--seed", args->seed, "Master seed of the shown episodes (default 20220602)")
      ->transform(unsigned64());
  cmd->add_option("--seeds", args->seeds, "Seeds seed, seed+1, ... for the shares (default 20)")
      ->transform(count_in(1, study::limits::kAblationSeeds));
  cmd->add_option("-j,--jobs", args->jobs, "Threads (default: all cores)")
      ->transform(count_in(0, study::limits::kJobs));
  cmd->add_option("--profile", args->profile, "thesis-2022 (default), paper-2023 or as-written");
  cmd->add_option("--episodes", args->episodes, "Episodes per trial (default 6000)")
      ->transform(count_in(1, study::limits::kEpisodes));
  cmd->add_option("--frames", args->frames,
                  "Write each cell's last frame as DIR/<table>/<agent>-<env>.png and the "
                  "episode's frames in DIR/<table>/<agent>-<env>/");
  cmd->add_flag("--json", args->json, "Print JSON instead of text");
  cmd->add_option("--rng", args->rng,
                  "vaup (default) or reference: each learner of seed s draws from the thesis "
                  "code's streams after np.random.seed(s); random.seed(s)");
  cmd->callback([args] {
    parse_option("--table", [&] { study::ablation::check_table(args->table); });
    const agents::Profile profile =
        parse_option("--profile", [&] { return agents::profile_by_name(args->profile); });
    if (args->seeds < 1)
      throw UsageError(fmt::format("--seeds {} must be at least 1", args->seeds));
    if (args->jobs < 0) throw UsageError(fmt::format("--jobs {} is negative", args->jobs));
    study::ablation::AblationOptions options;
    if (args->episodes) {
      if (*args->episodes < 1)
        throw UsageError(fmt::format("--episodes {} must be at least 1", *args->episodes));
      options.episodes = *args->episodes;
    }
    options.rng = parse_option("--rng", [&] { return agents::rng_by_name(args->rng); });
    if (options.rng == agents::RngKind::Reference &&
        args->seed + static_cast<std::uint64_t>(args->seeds) - 1 > 0xffffffffULL)
      throw UsageError(fmt::format(
          "--seed {}: --rng reference seeds numpy's RandomState, which needs seeds below 2^32",
          args->seed));
    // Where the frames go, checked before the table is computed.
    if (!args->frames.empty()) paths::check_writable_dir(args->frames, "--frames " + args->frames);
    const auto t = study::ablation::run_ablation(args->table, args->seed, args->seeds, args->jobs,
                                                 profile, options);
    if (!args->frames.empty()) write_frames(t, args->frames);
    if (!args->json) {
      print_text(t);
      return;
    }
    // The same document the pipeline stores and collects into ablation.json.
    auto out = study::ablation::table_json(t, "");
    out.erase("section");
    fmt::print("{}\n", out.dump());
  });
}

VAUP_REGISTER_COMMAND(add_ablate_command, 60);

}  // namespace vaup::cli
