// The training loops for 5 actions (agents/trainer_loops.hpp).
#include "agents/trainer_loops.hpp"

namespace vaup::agents {
VAUP_TRAINER_LOOPS_PER_BASELINE(5);
}  // namespace vaup::agents
