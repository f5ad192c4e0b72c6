#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

#include "agents/train_spec.hpp"

namespace vaup::cli {

// The options that pick one training unit, shared by the commands that train.
struct TrainOptions {
  std::string env;
  std::string agent;
  bool action_driven = false;
  std::string profile = "thesis-2022";
  std::optional<double> gamma;
  std::optional<double> lambda;
  std::optional<int> num_rewards;
  std::optional<int> episodes;
  int randn_k = 2;
  bool randn_include_chosen = false;

  void add_to(CLI::App* cmd);
  // Resolves the options into a spec; throws UsageError naming the bad option.
  agents::TrainSpec spec() const;
};

inline constexpr std::uint64_t kDefaultSeed = 20220602;  // the date of commit 218ac01

}  // namespace vaup::cli
