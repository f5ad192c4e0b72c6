#include "agents/planning/attainable_q.hpp"

#include <algorithm>

namespace vaup::agents::planning {

AttainableQ::AttainableQ(std::size_t num_observations, int num_actions, int num_rewards)
    : num_obs_(num_observations),
      nA_(static_cast<std::size_t>(num_actions)),
      nR_(static_cast<std::size_t>(num_rewards)),
      values_(num_obs_ * nA_ * nR_, 0.0) {}

AttainableQ AttainableQ::learned_by(const Trainer& trainer, const mdp::TabularModel& model) {
  AttainableQ q(model.num_observations(), model.num_actions(), trainer.num_rewards());
  if (q.nR_ == 0) return q;
  for (std::uint32_t obs = 0; obs < q.num_obs_; ++obs)
    for (int a = 0; a < model.num_actions(); ++a)
      std::copy_n(trainer.aux(obs, a), q.nR_, q.row(obs, a));
  return q;
}

}  // namespace vaup::agents::planning
