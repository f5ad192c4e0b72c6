#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace vaup::agents {

// The learning agents of the thesis (and two of the reference code's and text's extras).
enum class AgentId { QLearning, MfAup, VaupMean, VaupOth, VaupAdv, VaupRand, VaupZero, VaupRandn };

// What each agent compares Q_i(s, a) against.
enum class Baseline {
  None,   // Q-learning: no penalty at all
  Noop,   // model-free AUP: Q_i(s, NOTHING)
  Mean,   // mean over all actions
  Oth,    // mean over the other actions
  Adv,    // expectation under an epsilon-greedy policy (see AdvIndexing)
  Rand,   // a random other action (see RandDraw)
  Zero,   // 0 (reference code, 2023)
  RandN,  // mean over a random subset of k actions (thesis section 7.1)
};

std::string_view agent_name(AgentId id);   // "vaup-mean"
std::string_view agent_title(AgentId id);  // "vAUP (mean)"
Baseline baseline_of(AgentId id);
bool needs_noop(AgentId id);
// Throws std::invalid_argument naming the valid ids.
AgentId agent_by_name(std::string_view name);
std::string agent_names();

}  // namespace vaup::agents
