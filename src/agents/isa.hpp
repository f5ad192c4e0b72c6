#pragma once

#include <optional>
#include <string_view>

namespace vaup::agents {

// Which instructions the training loops use. Both give the same bits (agents/lanes.hpp); AVX2
// runs four doubles a lane group instead of two, and is taken only where the CPU has it.
enum class Isa { Portable, Avx2 };

std::string_view isa_name(Isa isa);
// The path of a name isa_name gives, or nothing (the CLI refuses such a VAUP_ISA).
std::optional<Isa> isa_named(std::string_view name);
// Whether this CPU runs AVX2.
bool cpu_has_avx2();
// The loops the trainers use: AVX2 where the CPU has it, unless the environment variable
// VAUP_ISA=portable asks for the portable path (read once, at first use).
Isa active_isa();
// Forces a path for the rest of the process (tests compare both); AVX2 where the CPU lacks it
// falls back to the portable path. Returns the path now in use.
Isa set_isa(Isa isa);

}  // namespace vaup::agents
