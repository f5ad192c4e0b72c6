#include "agents/isa.hpp"

#include <atomic>
#include <cstdlib>
#include <string_view>

namespace vaup::agents {

namespace {
Isa initial_isa() {
  const char* forced = std::getenv("VAUP_ISA");
  if (forced != nullptr && isa_named(forced) == Isa::Portable) return Isa::Portable;
  return cpu_has_avx2() ? Isa::Avx2 : Isa::Portable;
}

std::atomic<Isa>& current() {
  static std::atomic<Isa> isa{initial_isa()};
  return isa;
}
}  // namespace

std::string_view isa_name(Isa isa) {
  return isa == Isa::Avx2 ? "avx2" : "portable";
}

std::optional<Isa> isa_named(std::string_view name) {
  for (Isa isa : {Isa::Portable, Isa::Avx2})
    if (isa_name(isa) == name) return isa;
  return std::nullopt;
}

bool cpu_has_avx2() {
  return __builtin_cpu_supports("avx2") != 0;
}

Isa active_isa() {
  return current().load(std::memory_order_relaxed);
}

Isa set_isa(Isa isa) {
  if (isa == Isa::Avx2 && !cpu_has_avx2()) isa = Isa::Portable;
  current().store(isa, std::memory_order_relaxed);
  return isa;
}

}  // namespace vaup::agents
