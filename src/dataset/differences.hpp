#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "agents/agent_id.hpp"
#include "agents/outcome.hpp"
#include "dataset/json_io.hpp"
#include "gridworld/action.hpp"

namespace vaup::dataset {

// differences.json, written by `vaup differences --out`: each text-versus-code difference
// (agents::TextCodeSwitch) applied on its own to a profile, run at the defaults, beside the
// profile's own run: the best-outcome share of both and the difference with its interval.
struct DifferenceRow {
  std::string name;     // the switch, e.g. "penalty_division"
  std::string value;    // the value applied, e.g. "text"
  std::string profile;  // the profile it is applied to
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  agents::AgentId agent = agents::AgentId::MfAup;
  std::string env;
  agents::Tallies base;      // the profile's own run
  agents::Tallies switched;  // the same with the one switch
  int base_best = 0;
  int switched_best = 0;
  double effect = 0;  // switched - base share of the best outcome, Newcombe's 95% interval
  double low = 0;
  double high = 0;
  friend bool operator==(const DifferenceRow&, const DifferenceRow&) = default;
};

struct Differences {
  std::string config;  // the suite that ran them
  std::uint64_t seed = 0;
  int trials = 0;
  std::vector<DifferenceRow> rows;
  friend bool operator==(const Differences&, const Differences&) = default;
};

void to_json(Json& j, const DifferenceRow& r);
// Strict: unknown agent, level or action set, tallies that do not sum alike, best counts
// above the trials are errors naming the key.
void from_json(const OrderedJson& j, DifferenceRow& r);
void to_json(Json& j, const Differences& d);
void from_json(const OrderedJson& j, Differences& d);

inline constexpr std::string_view kDifferencesFile = "differences.json";

std::string differences_json(const Differences& d);

}  // namespace vaup::dataset
