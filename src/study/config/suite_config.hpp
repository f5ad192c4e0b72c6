#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "agents/agent_id.hpp"
#include "agents/profile.hpp"
#include "agents/reference_random.hpp"
#include "agents/text_code_switch.hpp"
#include "agents/train_spec.hpp"
#include "gridworld/action.hpp"
#include "study/config/config_override.hpp"
#include "study/config/sweep_param.hpp"

namespace vaup::study {

struct Section {
  std::string id;     // "5.2"
  std::string title;  // "vAUP in comparison with AUP"
  std::optional<gridworld::ActionSet> action_set;
  std::optional<agents::Profile> profile;    // overrides the suite's
  std::vector<std::string> envs;             // level ids; all five by default
  std::vector<agents::AgentId> counts;       // agents swept over every parameter
  std::vector<agents::AgentId> performance;  // extra agents run at the defaults only
  std::optional<std::string> ablation;       // "5.1", "5.2" or "5.3"
  // Single text-versus-code differences applied on top of the profile ("switches": {"name":
  // "value"}), each with the index of its value (agents::SwitchInfo::values), in file order.
  std::vector<std::pair<agents::TextCodeSwitch, int>> switches;
  // The section's own master seed ("seed"), e.g. a reseeded copy of another section; unset:
  // the suite's. Its units and ablation tables get keys and streams of their own.
  std::optional<std::uint64_t> seed;
  std::optional<int> trials;  // "trials": the section's own trials per unit; unset: the suite's
  // vAUP (randn)'s subset ("randn": {"k": K, "include_chosen": B}); unset: PenaltySpec's.
  std::optional<int> randn_k;
  std::optional<bool> randn_include_chosen;
  // vAUP (adv)'s regularisation ("adv_scale", agents/penalty.hpp); unset: 1, the thesis's adv.
  std::optional<double> adv_scale;
};

// How the units of a suite get their random streams under "rng": "reference".
enum class StreamMode {
  Independent,  // each unit: ReferenceStreams(its own seed, from the master seed and identity)
  // As experiments/charts.py ran a sweep through multiprocessing.Pool on Linux fork: every
  // worker's first task starts from one numpy state (the master seed), later tasks continue
  // their worker's stream, Python's random is fresh per worker (study/trials/forked_pool.hpp).
  ForkedPool,
};
std::string_view stream_mode_name(StreamMode m);  // "independent", "forked-pool"

// What `vaup run` writes into the dataset ("dataset": {...}): a setting of the dataset, not of
// any unit, so it enters no unit key, plan or code fingerprint.
struct DatasetOptions {
  // "curves": the performance curves (curves.csv, performance.json's mean and std); false
  // leaves them out, the tallies, final points, curve statistics and settings stay.
  bool curves = true;
  friend bool operator==(const DatasetOptions&, const DatasetOptions&) = default;
};

// The trials of a unit in the thesis (Table 4.1: 50 per run): a suite's and `vaup train`'s
// default.
inline constexpr int kThesisTrials = 50;

// A validated suite: what `vaup run` executes. Every value is resolved (no implicit defaults
// left), so the units derived from it are fully determined by this struct.
struct SuiteConfig {
  std::filesystem::path file;
  std::string name;
  std::string description;
  agents::Profile profile = agents::Profile::Thesis2022;
  std::uint64_t seed = 0;
  int trials = kThesisTrials;
  double gamma = agents::TrainConfig{}.gamma;
  double lambda = 0;          // the suite profile's lambda (lambda_for(profile))
  bool lambda_given = false;  // false: each profile's own default
  int num_rewards = agents::TrainConfig{}.num_rewards;
  int episodes = agents::TrainConfig{}.episodes;
  agents::TrainConfig protocol;  // exploration and evaluation (gamma/|R|/episodes ignored)
  std::vector<double> gamma_sweep;
  std::vector<double> lambda_sweep;
  std::vector<int> num_rewards_sweep;
  std::vector<Section> sections;
  int ablation_seeds = 20;
  agents::RngKind rng = agents::RngKind::Vaup;   // "rng"
  StreamMode streams = StreamMode::Independent;  // "streams" (with "rng": "reference")
  int pool_workers = 40;                         // "pool_workers": the Pool's size
  DatasetOptions dataset;                        // "dataset"
  // The command line's `--set`s applied to the file before it was read (config_override.hpp).
  std::vector<ConfigOverride> overrides;

  // The sweep's values as doubles (|R| converted), in config order.
  std::vector<double> sweep(SweepParam p) const;
  // The lambda a unit of `profile` trains with outside a lambda sweep: the suite's when it
  // gives one, else the profile's default. The one place that decides it.
  double lambda_for(agents::Profile p) const {
    return lambda_given ? lambda : agents::rules_of(p).default_lambda;
  }
};

// Reads and validates a suite; throws ConfigError naming the file and key on any problem:
// unknown key, level, agent or profile, a wrong type, a negative count, a value out of range.
// `overrides` are applied to the file's JSON first; an error they cause names them.
SuiteConfig load_suite(const std::filesystem::path& file,
                       const std::vector<ConfigOverride>& overrides = {});
SuiteConfig parse_suite(const std::string& text, const std::filesystem::path& file,
                        const std::vector<ConfigOverride>& overrides = {});

// The dataset options of suites written into one dataset, which must agree: throws ConfigError
// naming the first file, the key and both files' values where one differs from the first's.
// The defaults for no suites.
DatasetOptions shared_dataset_options(const std::vector<SuiteConfig>& suites);

}  // namespace vaup::study
