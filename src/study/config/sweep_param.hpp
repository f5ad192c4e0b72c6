#pragma once

#include <string>
#include <string_view>

#include "base/id_table.hpp"

namespace vaup::study {

// The parameters a Counts sweep varies, in the thesis's order.
enum class SweepParam { Gamma, Lambda, NumRewards };

inline constexpr IdTable<IdName<SweepParam>, 3> kSweepParams{
    "parameter",
    {{{SweepParam::Gamma, "gamma"},
      {SweepParam::Lambda, "lambda"},
      {SweepParam::NumRewards, "num_rewards"}}}};
static_assert(kSweepParams.in_enum_order());
constexpr const auto& id_table(SweepParam) {
  return kSweepParams;
}

constexpr std::string_view param_name(SweepParam p) {
  return kSweepParams.name(p);
}
// Throws std::invalid_argument naming the valid names.
inline SweepParam param_by_name(std::string_view name) {
  return kSweepParams.by_name(name);
}

}  // namespace vaup::study
