#include "study/ablation/ablation_seeds.hpp"

#include <fmt/format.h>

#include <set>
#include <stdexcept>

#include "agents/planning/planner_id.hpp"
#include "study/ablation/published.hpp"
#include "study/schedule/shard.hpp"

namespace vaup::study::ablation {

std::vector<AblationUnit> seed_pieces(const AblationUnit& table) {
  std::vector<AblationUnit> pieces;
  for (int k = 0; k < table.seeds; ++k) {
    AblationUnit p = table;
    p.seed = table.seed + static_cast<std::uint64_t>(k);
    p.seeds = 1;
    pieces.push_back(std::move(p));
  }
  return pieces;
}

double expected_seed_cost(const AblationUnit& table) {
  // The learners a table trains per level, as run_ablation groups its rows: planners share
  // one model-free AUP trial (relative reachability one of its own), learners train each.
  std::set<std::string> learners;
  for (const auto& row : table_agents(table.table)) {
    const auto planner = agents::planning::find_planner(row);
    learners.insert(!planner                                            ? row
                    : agents::planning::uses_state_indicators(*planner) ? "relative-reachability"
                                                                        : "mf-aup");
  }
  const auto set =
      table.table == "5.3" ? gridworld::ActionSet::ActionDriven : gridworld::ActionSet::Noop;
  double cost = 0;
  for (const auto& env : table_envs())
    for (const auto& name : learners) {
      const auto agent =
          name == "relative-reachability" ? agents::AgentId::MfAup : agents::agent_by_name(name);
      auto spec = agents::default_spec(env, set, agent, table.profile);
      if (table.episodes > 0) spec.config.episodes = table.episodes;
      cost += expected_cost(spec, 1);
    }
  return cost;
}

bool run_piece(const ResultStore& store, const AblationUnit& piece, int jobs, bool force) {
  if (piece.seeds != 1) throw std::invalid_argument(piece.label() + " is not a one-seed piece");
  std::string problem;
  if (!force && load_ablation(store, piece, problem)) return false;
  AblationOptions options;
  options.episodes = piece.episodes;
  save_ablation(store, piece,
                run_ablation(piece.table, piece.seed, 1, jobs, piece.profile, options));
  return true;
}

int stored_pieces(const ResultStore& store, const AblationUnit& table) {
  int n = 0;
  for (const auto& p : seed_pieces(table)) {
    std::string problem;
    n += load_ablation(store, p, problem) ? 1 : 0;
  }
  return n;
}

std::optional<nlohmann::json> assemble_from_pieces(const ResultStore& store,
                                                   const AblationUnit& table,
                                                   std::string& problem) {
  std::vector<nlohmann::json> pieces;
  for (const auto& p : seed_pieces(table)) {
    auto j = load_ablation(store, p, problem);
    if (!j) return std::nullopt;
    pieces.push_back(std::move(*j));
  }
  if (pieces.empty()) return std::nullopt;
  // The master seed's piece holds the episodes; the share counts the best outcomes of all.
  nlohmann::json out = pieces.front();
  const std::size_t n = pieces.size();
  double seconds = 0;
  for (const auto& p : pieces) seconds += p.at("seconds").get<double>();
  auto& cells = out.at("cells");
  for (std::size_t c = 0; c < cells.size(); ++c) {
    int hits = 0;
    for (const auto& p : pieces) {
      const auto& cell = p.at("cells").at(c);
      if (cell.at("agent") != cells[c].at("agent") || cell.at("env") != cells[c].at("env"))
        throw std::runtime_error(table.label() + ": its seed pieces have different cells");
      hits += cell.at("best").get<bool>() ? 1 : 0;
    }
    cells[c]["share"] = static_cast<double>(hits) / static_cast<double>(n);
  }
  out["seed"] = table.seed;
  out["seeds"] = table.seeds;
  out["section"] = table.section;
  out["seconds"] = seconds;
  return out;
}

bool complete_from_pieces(const ResultStore& store, const AblationUnit& table, int jobs) {
  if (stored_pieces(store, table) == 0) return false;
  for (const auto& p : seed_pieces(table)) run_piece(store, p, jobs, false);
  std::string problem;
  auto assembled = assemble_from_pieces(store, table, problem);
  if (!assembled) throw std::runtime_error(table.label() + ": " + problem);
  save_ablation(store, table, *assembled);
  return true;
}

}  // namespace vaup::study::ablation
