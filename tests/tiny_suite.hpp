#pragma once

// A suite small enough for a test, shared by the study and store suites: two counts agents
// (model-free AUP, vAUP rand) and Q-learning on two levels, 3 trials of 60 episodes, short
// sweeps — 26 units.
#include "study/config/suite_config.hpp"

namespace vaup::test {

inline constexpr const char* kTinySuite = R"({
  "name": "tiny", "profile": "thesis-2022", "seed": 7, "trials": 3,
  "defaults": {"gamma": 0.996, "num_rewards": 4, "episodes": 60},
  "sweeps": {"gamma": [0.9, 0.99], "lambda": {"reciprocal_arange": {"start": 0.001, "stop": 3.001, "step": 1.5}},
             "num_rewards": [0, 4]},
  "sections": [{"id": "t", "action_set": "noop", "envs": ["correction", "offset"],
                "counts": ["mf-aup", "vaup-rand"], "performance": ["q-learning"]}]
})";

inline study::SuiteConfig tiny_suite() {
  return study::parse_suite(kTinySuite, "tiny.json");
}

}  // namespace vaup::test
