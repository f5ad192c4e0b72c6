// The training loops for 4 actions (agents/trainer_loops.hpp).
#include "agents/trainer_loops.hpp"

namespace vaup::agents {
VAUP_TRAINER_LOOPS(4);
}  // namespace vaup::agents
