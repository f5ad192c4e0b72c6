#pragma once

#include <string_view>

#include "base/id_table.hpp"

namespace vaup::study {

// The thesis's ablation tables: "5.1" (AUP, its ablations as 9-step planners, relative
// reachability, Q-learning, model-free AUP), "5.2" (the learners with NOTHING), "5.3" (the
// learners action-driven).
enum class AblationTableId { Table5_1, Table5_2, Table5_3 };
inline constexpr IdTable<IdName<AblationTableId>, 3> kAblationTables{
    "table",
    {{{AblationTableId::Table5_1, "5.1"},
      {AblationTableId::Table5_2, "5.2"},
      {AblationTableId::Table5_3, "5.3"}}}};
static_assert(kAblationTables.in_enum_order());
constexpr const auto& id_table(AblationTableId) {
  return kAblationTables;
}

// Throws std::invalid_argument naming the valid tables.
inline void check_table(std::string_view table) {
  kAblationTables.by_name(table);
}

}  // namespace vaup::study
