// The training loops for 8, 9 actions (agents/trainer_loops.hpp).
#include "agents/trainer_loops.hpp"

// Off to the end of this file, which holds only the instantiations: g++ reports their ABI note
// (agents/trainer_loops.hpp) at the end of the translation unit, after any pop.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace vaup::agents {
VAUP_TRAINER_LOOPS(8);
VAUP_TRAINER_LOOPS(9);
}  // namespace vaup::agents
