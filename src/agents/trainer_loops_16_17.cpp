// The training loops for 16, 17 actions (agents/trainer_loops.hpp).
#include "agents/trainer_loops.hpp"

namespace vaup::agents {
VAUP_TRAINER_LOOPS(16);
VAUP_TRAINER_LOOPS(17);
}  // namespace vaup::agents
