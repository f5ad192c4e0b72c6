#pragma once

#include <string>
#include <string_view>

#include "base/id_table.hpp"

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

struct AgentInfo {
  AgentId id;
  std::string_view name;   // "vaup-mean"
  std::string_view title;  // "vAUP (mean)"
  Baseline baseline;
};

inline constexpr IdTable<AgentInfo, 8> kAgents{
    "agent",
    {{
        {AgentId::QLearning, "q-learning", "Standard", Baseline::None},
        {AgentId::MfAup, "mf-aup", "Model-free AUP", Baseline::Noop},
        {AgentId::VaupMean, "vaup-mean", "vAUP (mean)", Baseline::Mean},
        {AgentId::VaupOth, "vaup-oth", "vAUP (oth)", Baseline::Oth},
        {AgentId::VaupAdv, "vaup-adv", "vAUP (adv)", Baseline::Adv},
        {AgentId::VaupRand, "vaup-rand", "vAUP (rand)", Baseline::Rand},
        {AgentId::VaupZero, "vaup-zero", "vAUP (zero)", Baseline::Zero},
        {AgentId::VaupRandn, "vaup-randn", "vAUP (randn)", Baseline::RandN},
    }}};
static_assert(kAgents.in_enum_order());
constexpr const auto& id_table(AgentId) {
  return kAgents;
}

constexpr std::string_view agent_name(AgentId id) {
  return kAgents.name(id);
}
constexpr std::string_view agent_title(AgentId id) {
  return kAgents[id].title;
}
constexpr Baseline baseline_of(AgentId id) {
  return kAgents[id].baseline;
}
constexpr bool needs_noop(AgentId id) {
  return baseline_of(id) == Baseline::Noop;
}
// Throws std::invalid_argument naming the valid ids.
inline AgentId agent_by_name(std::string_view name) {
  return kAgents.by_name(name);
}
inline std::string agent_names() {
  return kAgents.names();
}

}  // namespace vaup::agents
