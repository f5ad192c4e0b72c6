#include "study/plan/plan.hpp"

#include <fmt/format.h>

#include "study/ablation/ablation_seeds.hpp"

namespace vaup::study {

Plan make_plan(std::vector<Unit> units, std::vector<ablation::AblationUnit> tables, int shards) {
  Plan plan;
  plan.units = std::move(units);
  plan.tables = std::move(tables);
  plan.shards = shards;
  for (std::size_t i = 0; i < plan.units.size(); ++i) {
    const Unit& u = plan.units[i];
    plan.items.push_back(
        {WorkItem::Kind::Unit, i, u.key(), u.label(), u.relative_path(), expected_cost(u), 0});
  }
  for (const auto& t : plan.tables) {
    const double cost = ablation::expected_seed_cost(t);
    for (auto& p : ablation::seed_pieces(t)) {
      plan.items.push_back({WorkItem::Kind::AblationSeed, plan.pieces.size(), p.key(),
                            fmt::format("{} seed {}", t.label(), p.seed), p.relative_path(), cost,
                            0});
      plan.pieces.push_back(std::move(p));
    }
  }
  std::vector<double> costs;
  for (const auto& item : plan.items) costs.push_back(item.cost);
  const auto shard_of = assign_shards(costs, shards);
  for (std::size_t i = 0; i < plan.items.size(); ++i) plan.items[i].shard = shard_of[i];
  return plan;
}

std::vector<Unit> Plan::shard_units(int shard) const {
  std::vector<Unit> out;
  for (const auto& item : items)
    if (item.shard == shard && item.kind == WorkItem::Kind::Unit) out.push_back(units[item.index]);
  return out;
}

std::vector<ablation::AblationUnit> Plan::shard_pieces(int shard) const {
  std::vector<ablation::AblationUnit> out;
  for (const auto& item : items)
    if (item.shard == shard && item.kind == WorkItem::Kind::AblationSeed)
      out.push_back(pieces[item.index]);
  return out;
}

std::vector<double> Plan::shard_costs() const {
  std::vector<double> cost(static_cast<std::size_t>(shards), 0.0);
  for (const auto& item : items) cost[static_cast<std::size_t>(item.shard)] += item.cost;
  return cost;
}

bool is_stored(const Plan& plan, const WorkItem& item, const ResultStore& store) {
  std::string problem;
  if (item.kind == WorkItem::Kind::Unit)
    return store.load(plan.units[item.index]).result.has_value();
  const auto& piece = plan.pieces[item.index];
  if (ablation::load_ablation(store, piece, problem)) return true;
  for (const auto& t : plan.tables)
    if (t.section == piece.section && t.table == piece.table &&
        ablation::load_ablation(store, t, problem))
      return true;
  return false;
}

}  // namespace vaup::study
