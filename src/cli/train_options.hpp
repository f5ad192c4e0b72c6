#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

#include "agents/reference_random.hpp"
#include "agents/train_spec.hpp"
#include "cli/option_given.hpp"

namespace vaup::cli {

// The options that pick one training unit, shared by the commands that train.
struct TrainOptions {
  std::string env;
  std::string agent;
  bool action_driven = false;
  std::string moves = "four";  // --action-set
  std::string profile = "thesis-2022";
  std::optional<double> gamma;
  std::optional<double> lambda;
  std::optional<int> num_rewards;
  std::optional<int> episodes;
  int randn_k = 2;
  bool randn_include_chosen = false;
  std::optional<double> adv_scale;  // vaup-adv's regularisation (agents/penalty.hpp)

  void add_to(CLI::App* cmd);
  // Resolves the options into a spec; throws UsageError naming the bad option, and one given
  // for an agent it does not apply to (--randn-k but for vaup-randn, --lambda or --num-rewards
  // for q-learning), so such an option never enters an identity.
  agents::TrainSpec spec() const;

 private:
  CLI::Option* lambda_option_ = nullptr;
  CLI::Option* num_rewards_option_ = nullptr;
  CLI::Option* randn_k_option_ = nullptr;
  CLI::Option* randn_include_chosen_option_ = nullptr;
  CLI::Option* adv_scale_option_ = nullptr;
};

// The --rng option resolved for a spec and seed; throws UsageError for a bad name, an agent
// the reference code lacks (vaup-randn) or a seed numpy cannot take.
agents::RngKind reference_rng_option(const std::string& name, const agents::TrainSpec& spec,
                                     std::uint64_t seed);

// Throws UsageError when `trials` trials of the spec would keep more curve points than the cap.
void check_curve_points(const agents::TrainSpec& spec, long long trials);

inline constexpr std::uint64_t kDefaultSeed = 20220602;  // the date of commit 218ac01

}  // namespace vaup::cli
