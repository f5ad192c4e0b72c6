// The training loops for 8, 9 actions (agents/trainer_loops.hpp).
#include "agents/trainer_loops.hpp"

namespace vaup::agents {
VAUP_TRAINER_LOOPS(8);
VAUP_TRAINER_LOOPS(9);
}  // namespace vaup::agents
