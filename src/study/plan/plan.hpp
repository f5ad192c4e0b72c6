#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "study/ablation/ablation_unit.hpp"
#include "study/config/unit.hpp"
#include "study/schedule/shard.hpp"
#include "study/store/result_store.hpp"

namespace vaup::study {

// One item of a run's work: a unit, or one master seed of an ablation table.
struct WorkItem {
  enum class Kind { Unit, AblationSeed };
  Kind kind = Kind::Unit;
  std::size_t index = 0;  // into Plan::units or Plan::pieces
  std::string key;
  std::string label;
  std::filesystem::path path;  // inside the store
  double cost = 0;             // expected trial-steps (study::expected_cost)
  int shard = 0;               // of Plan::shards
};

// Everything a run computes, flat, in the plan's order (units, then each table's seeds), split
// into `shards` cost-balanced shards. A pure function of the units, tables and shard count.
struct Plan {
  std::vector<Unit> units;
  std::vector<ablation::AblationUnit> tables;
  std::vector<ablation::AblationUnit> pieces;  // the tables' seeds (ablation_seeds.hpp)
  std::vector<WorkItem> items;
  int shards = 1;

  // The units and pieces of one shard.
  std::vector<Unit> shard_units(int shard) const;
  std::vector<ablation::AblationUnit> shard_pieces(int shard) const;
  // Summed cost per shard.
  std::vector<double> shard_costs() const;
};

Plan make_plan(std::vector<Unit> units, std::vector<ablation::AblationUnit> tables, int shards = 1);

// Whether an item's result is in the store (an ablation seed also counts as done when its
// whole table is stored).
bool is_stored(const Plan& plan, const WorkItem& item, const ResultStore& store);

}  // namespace vaup::study
