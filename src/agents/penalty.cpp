#include "agents/penalty.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <string>

#include "agents/action_count.hpp"
#include "agents/lanes.hpp"

namespace vaup::agents {

using gridworld::kNothing;

Penalty::Penalty(const PenaltySpec& spec, int num_actions, int num_rewards)
    : spec_(spec),
      num_actions_(num_actions),
      num_rewards_(num_rewards),
      // Room for the padded layout's whole tail (agents/lanes.hpp).
      baseline_(static_cast<std::size_t>(padded_count(num_rewards))),
      term_(static_cast<std::size_t>(padded_count(num_rewards))),
      rows_(static_cast<std::size_t>(num_actions)) {
  if (spec.baseline == Baseline::Noop && num_actions <= kNothing)
    throw std::invalid_argument(
        "model-free AUP compares against NOTHING, which the action-driven "
        "action set does not have");
  if (spec.baseline == Baseline::RandN) {
    const int pool = spec.randn_include_chosen ? num_actions : num_actions - 1;
    if (spec.randn_k < 1 || spec.randn_k > pool)
      throw std::invalid_argument("randn subset size k = " + std::to_string(spec.randn_k) +
                                  " must be in 1.." + std::to_string(pool));
  }
  if (!(spec.adv_scale >= 0 && spec.adv_scale <= 1))
    throw std::invalid_argument("adv scale " + std::to_string(spec.adv_scale) +
                                " must be in [0, 1]");
  if (num_actions < 2) throw std::invalid_argument("the penalties need at least two actions");
  if (!is_action_count(num_actions))
    throw std::invalid_argument(
        "the penalties take the action counts of the gridworld's sets "
        "(agents/action_count.hpp), not " +
        std::to_string(num_actions));
}

Penalty::Penalty(const PenaltySpec& spec, gridworld::ActionSet actions, int num_rewards)
    : Penalty(spec, gridworld::action_count(actions), num_rewards) {
  // The id count alone cannot tell: action-driven/king has an action at id kNothing.
  if (spec.baseline == Baseline::Noop && !gridworld::has_noop(actions))
    throw std::invalid_argument(fmt::format(
        "model-free AUP compares against NOTHING, which the {} action set does not have",
        gridworld::action_set_name(actions)));
}

}  // namespace vaup::agents
