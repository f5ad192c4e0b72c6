// The training loops for 12, 13 actions (agents/trainer_loops.hpp).
#include "agents/trainer_loops.hpp"

namespace vaup::agents {
VAUP_TRAINER_LOOPS(12);
VAUP_TRAINER_LOOPS(13);
}  // namespace vaup::agents
