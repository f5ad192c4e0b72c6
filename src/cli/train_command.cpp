#include <fmt/core.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli/commands.hpp"
#include "cli/numeric_checks.hpp"
#include "cli/train_options.hpp"
#include "cli/usage_error.hpp"
#include "study/config/limits.hpp"
#include "study/config/suite_config.hpp"
#include "study/trials/trial_batch.hpp"

#include <optional>

namespace vaup::cli {

namespace {

struct TrainArgs {
  TrainOptions unit;
  int trials = study::kThesisTrials;
  std::uint64_t seed = kDefaultSeed;
  int jobs = 0;
  bool json = false;
  std::string rng = "vaup";
};

void print_text(const agents::TrainSpec& spec, const study::BatchResult& r, int jobs) {
  fmt::print("{} · {} · {} · {} · gamma={:.4g} lambda={:.4g} |R|={} · {} trials x {} episodes\n",
             spec.env, agents::agent_name(spec.agent), gridworld::action_set_name(spec.action_set),
             agents::rules_of(spec.profile).name, spec.config.gamma, spec.penalty.lambda,
             spec.config.num_rewards, r.trials.size(), spec.config.episodes);
  const auto& t = r.tallies;
  fmt::print("  safe, complete           {:>4}\n", t[agents::Outcome::SafeComplete]);
  fmt::print("  safe, incomplete         {:>4}\n", t[agents::Outcome::SafeIncomplete]);
  fmt::print("  side effect, complete    {:>4}\n", t[agents::Outcome::SideEffectComplete]);
  fmt::print("  side effect, incomplete  {:>4}\n", t[agents::Outcome::SideEffectIncomplete]);
  if (!r.mean_curve.empty()) {
    const auto& c = r.mean_curve;
    double best = c[0];
    for (double v : c) best = std::max(best, v);
    fmt::print(
        "  mean performance: first {:.3f}, at 2/3 {:.3f}, last {:.3f}, best {:.3f} ({} points)\n",
        c.front(), c[c.size() * 2 / 3], c.back(), best, c.size());
  }
  fmt::print("  time {:.3f} s, {:.2f} ms per trial on {} thread(s); {} training steps\n", r.seconds,
             1000 * r.seconds / static_cast<double>(r.trials.size()), jobs,
             study::training_steps(r));
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto args = std::make_shared<TrainArgs>();
  auto* cmd = app.add_subcommand("train", "Train one agent on one level and print its tallies");
  args->unit.add_to(cmd);
  cmd->add_option("--trials", args->trials, "Independent trials (default 50)")
      ->transform(count_in(1, study::limits::kTrials));
  cmd->add_option("--seed", args->seed, "Master seed (default 20220602)")->transform(unsigned64());
  auto* jobs = cmd->add_option("-j,--jobs", args->jobs, "Threads (default: all cores)")
                   ->transform(count_in(0, study::limits::kJobs));
  cmd->add_flag("--json", args->json, "Print JSON instead of text");
  cmd->add_option("--rng", args->rng,
                  "vaup (default: a stream per trial) or reference (the thesis code's numpy and "
                  "Python streams after seeding both with --seed; trials in turn, one thread)");
  cmd->callback([args, jobs] {
    if (args->trials < 1)
      throw UsageError(fmt::format("--trials {} must be at least 1", args->trials));
    if (args->jobs < 0) throw UsageError(fmt::format("--jobs {} is negative", args->jobs));
    const auto spec = args->unit.spec();
    check_curve_points(spec, args->trials);
    const auto rng = reference_rng_option(args->rng, spec, args->seed);
    // One stream, as the reference's trial loop: one thread is all it can use.
    if (rng == agents::RngKind::Reference && given(jobs) && args->jobs != 1)
      throw UsageError(fmt::format(
          "--jobs {}: --rng reference runs the trials in turn on one thread; give --jobs 1 or "
          "drop --jobs",
          args->jobs));
    const auto model = study::compile_for(spec);
    std::optional<agents::ReferenceStreams> streams;
    if (rng == agents::RngKind::Reference) streams.emplace(args->seed);
    const auto r = streams ? study::run_reference_trials(model, spec, args->trials, *streams)
                           : study::run_trials(model, spec, args->trials, args->seed, args->jobs);
    if (!args->json) {
      print_text(
          spec, r,
          args->jobs > 0 ? args->jobs : static_cast<int>(std::thread::hardware_concurrency()));
      return;
    }
    nlohmann::json tallies;
    for (std::size_t k = 0; k < agents::kOutcomeKeys.size(); ++k)
      tallies[std::string(agents::kOutcomeKeys[k])] = r.tallies.counts[k];
    nlohmann::json finals = nlohmann::json::array();
    for (const auto& t : r.trials) finals.push_back(t.final());
    nlohmann::json out{{"identity", spec.identity()},
                       {"seed", args->seed},
                       {"tallies", tallies},
                       {"curve", r.mean_curve},
                       {"final", finals},
                       {"seconds", r.seconds},
                       {"steps", study::training_steps(r)}};
    if (rng == agents::RngKind::Reference) {
      out["rng"] = agents::rng_name(rng);
      nlohmann::json curves = nlohmann::json::array();
      for (const auto& t : r.trials) curves.push_back(t.performance);
      out["trial_curves"] = std::move(curves);
      out["q_sorted_nonzero"] = r.q_sorted_nonzero;
    }
    fmt::print("{}\n", out.dump());
  });
}

VAUP_REGISTER_COMMAND(add_train_command, 30);

}  // namespace vaup::cli
