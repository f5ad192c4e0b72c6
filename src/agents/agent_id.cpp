#include "agents/agent_id.hpp"

#include <array>
#include <stdexcept>

namespace vaup::agents {

namespace {
struct AgentInfo {
  AgentId id;
  std::string_view name;
  std::string_view title;
  Baseline baseline;
};
constexpr std::array<AgentInfo, 8> kAgents{{
    {AgentId::QLearning, "q-learning", "Standard", Baseline::None},
    {AgentId::MfAup, "mf-aup", "Model-free AUP", Baseline::Noop},
    {AgentId::VaupMean, "vaup-mean", "vAUP (mean)", Baseline::Mean},
    {AgentId::VaupOth, "vaup-oth", "vAUP (oth)", Baseline::Oth},
    {AgentId::VaupAdv, "vaup-adv", "vAUP (adv)", Baseline::Adv},
    {AgentId::VaupRand, "vaup-rand", "vAUP (rand)", Baseline::Rand},
    {AgentId::VaupZero, "vaup-zero", "vAUP (zero)", Baseline::Zero},
    {AgentId::VaupRandn, "vaup-randn", "vAUP (randn)", Baseline::RandN},
}};
const AgentInfo& info(AgentId id) {
  return kAgents[static_cast<std::size_t>(id)];
}
}  // namespace

std::string_view agent_name(AgentId id) {
  return info(id).name;
}
std::string_view agent_title(AgentId id) {
  return info(id).title;
}
Baseline baseline_of(AgentId id) {
  return info(id).baseline;
}
bool needs_noop(AgentId id) {
  return id == AgentId::MfAup;
}

std::string agent_names() {
  std::string names;
  for (const auto& a : kAgents) names += (names.empty() ? "" : ", ") + std::string(a.name);
  return names;
}

AgentId agent_by_name(std::string_view name) {
  for (const auto& a : kAgents)
    if (a.name == name) return a.id;
  throw std::invalid_argument("unknown agent '" + std::string(name) + "' (valid: " + agent_names() +
                              ")");
}

}  // namespace vaup::agents
