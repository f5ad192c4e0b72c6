#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dataset/json_io.hpp"
#include "study/config/unit.hpp"

namespace vaup::dataset {

// Everything that identifies a unit beyond its address (section, study, action set, agent,
// level, sweep and setting): its key and every parameter its results depend on, as counts.json
// and performance.json carry them under "settings" and the CSVs as columns of these names.
// Together with the address they are what study::Unit::key() hashes.
struct UnitSettings {
  std::string key;  // study::Unit::key(): 16 lowercase hex digits, the store file's suffix
  double gamma = 0;
  double lambda = 0;
  int num_rewards = 0;  // |R|; 0 for Q-learning
  int episodes = 0;
  std::uint64_t seed = 0;  // the suite's master seed
  std::string rng;         // vaup or reference
  std::string streams;     // independent or forked-pool (with rng reference)
  int pool_workers = 0;    // with streams forked-pool; else 0
  int step_limit = 0;      // 0: the level's own
  int eval_every = 0;      // a greedy evaluation episode every `eval_every` episodes ...
  int eval_steps = 0;      // ... of at most this many steps
  double explore_greedy_probability = 0;
  double exploit_greedy_probability = 0;
  double exploit_after = 0;           // share of the episodes after which the second holds
  std::string aux_rewards;            // random or state-indicators
  std::string penalty_scaling;        // mean-of-ratios (code) or mean-of-diffs (text)
  std::string adv_indexing;           // columns-2022 or rows-2023
  std::string adv_epsilon;            // greedy-probability (code) or exploration-rate (text)
  std::string rand_draw;              // shared-2022 or per-function-2023
  int randn_k = 0;                    // vAUP (randn)'s subset size ...
  bool randn_include_chosen = false;  // ... and whether it may hold the chosen action
  double adv_scale = 1;               // vAUP (adv)'s baseline factor; 1: the thesis's adv
  friend bool operator==(const UnitSettings&, const UnitSettings&) = default;
};

UnitSettings settings_of(const study::Unit& u);
// What settings_of gives `agent` at `profile`'s defaults: the code versions (aux_rewards,
// penalty_scaling, adv_indexing, adv_epsilon, rand_draw), step_limit, randn's subset and adv's
// scale of the profile's code (the protocol fields are the suite's, not the profile's: left as
// a default-built unit has them).
UnitSettings profile_defaults(agents::AgentId agent, agents::Profile profile);

void to_json(Json& j, const UnitSettings& s);
// Strict: a key that is not 16 hex digits or a name outside its list is an error naming it.
void from_json(const OrderedJson& j, UnitSettings& s);

// The CSV columns of the settings, in order, and one unit's fields: the fields of
// Record<UnitSettings> marked csv() (every setting but the key).
std::vector<std::string> settings_columns();
std::vector<std::string> settings_fields(const UnitSettings& s);

// The columns both CSVs start with: the unit's key and store file, its address, trials and
// settings; and one unit's fields (`value` none: a unit at the defaults, no sweep).
std::vector<std::string> unit_columns();
std::vector<std::string> unit_fields(const std::string& profile, const study::UnitAddress& unit,
                                     std::optional<double> value, int trials,
                                     const UnitSettings& s);

}  // namespace vaup::dataset
