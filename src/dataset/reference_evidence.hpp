#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "dataset/json_io.hpp"

namespace vaup::dataset {

// trial_exact.json (`vaup trial-exact --out`): every seeded run of the thesis code among the
// fixtures rerun with --rng reference and compared bit for bit.
struct TrialExactCheck {
  std::string name;  // the fixture file
  std::string kind;  // trainer or planner
  std::string what;
  bool identical = false;
  long curve_values = 0;
  long q_values = 0;
  double reference_seconds = 0;  // the thesis code's time for the run
  double vaup_seconds = 0;
  friend bool operator==(const TrialExactCheck&, const TrialExactCheck&) = default;
};

struct TrialExact {
  long runs = 0;
  long identical = 0;
  long trainer_runs = 0;
  long planner_runs = 0;
  long curve_values = 0;
  long q_values = 0;
  std::vector<TrialExactCheck> checks;
  friend bool operator==(const TrialExact&, const TrialExact&) = default;
};

// shared_streams.json (`vaup streams --out`): the lambda-default and |R| = 30 rows of one sweep
// pair, published and rerun, and how many pairs are identical against independence.
struct StreamPair {
  std::string agent;
  std::string action_set;
  std::string env;
  std::string lambda_row;   // tallies as "sei/sec/si/sc"
  std::string rewards_row;  // the same
  bool identical = false;
  friend bool operator==(const StreamPair&, const StreamPair&) = default;
};

struct StreamTest {
  std::vector<StreamPair> cases;
  long pairs = 0;
  long identical = 0;
  double expected = 0;
  double p_value = 1;
  friend bool operator==(const StreamTest&, const StreamTest&) = default;
};

struct SharedStreams {
  std::string config;
  std::uint64_t seed = 0;
  long trials = 0;
  long episodes = 0;
  long workers = 0;
  long chunksize = 0;
  StreamTest published;
  StreamTest forked_pool;
  StreamTest independent;
  double seconds = 0;
  friend bool operator==(const SharedStreams&, const SharedStreams&) = default;
};

void to_json(Json& j, const TrialExactCheck& c);
void from_json(const OrderedJson& j, TrialExactCheck& c);
void to_json(Json& j, const TrialExact& t);
void from_json(const OrderedJson& j, TrialExact& t);
void to_json(Json& j, const StreamPair& p);
void from_json(const OrderedJson& j, StreamPair& p);
void to_json(Json& j, const StreamTest& t);
void from_json(const OrderedJson& j, StreamTest& t);
void to_json(Json& j, const SharedStreams& s);
void from_json(const OrderedJson& j, SharedStreams& s);

inline constexpr std::string_view kTrialExactFile = "trial_exact.json";
inline constexpr std::string_view kSharedStreamsFile = "shared_streams.json";

}  // namespace vaup::dataset
