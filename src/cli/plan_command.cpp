#include <fmt/core.h>

#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/numeric_checks.hpp"
#include "cli/paths.hpp"
#include "cli/suite_options.hpp"
#include "cli/suite_selection.hpp"
#include "cli/usage_error.hpp"
#include "study/config/limits.hpp"
#include "study/plan/plan.hpp"

namespace vaup::cli {

namespace {

struct PlanArgs {
  SuiteOptions suite;  // --config, --data, --results, --set
  std::string only;
  std::string section;
  int shards = 1;
  bool json = false;
};

std::string_view kind_name(study::WorkItem::Kind k) {
  return k == study::WorkItem::Kind::Unit ? "unit" : "ablation-seed";
}

// Items, those stored, and their expected trial-steps: of the whole plan or of one shard.
struct Total {
  int items = 0, stored = 0;
  double cost = 0, missing_cost = 0;
};

nlohmann::json total_json(const Total& t) {
  return nlohmann::json{
      {"items", t.items}, {"stored", t.stored}, {"cost", t.cost}, {"missing_cost", t.missing_cost}};
}

void print_plan_json(const PlanArgs& a, const study::ResultStore& store,
                     const nlohmann::json& items, const Total& all,
                     const std::vector<Total>& per_shard) {
  nlohmann::json shards = nlohmann::json::array();
  for (std::size_t k = 0; k < per_shard.size(); ++k) {
    auto j = total_json(per_shard[k]);
    j["shard"] = k;
    shards.push_back(std::move(j));
  }
  nlohmann::json labels = nlohmann::json::array();
  for (const auto& c : a.suite.config_files()) labels.push_back(c.label);
  const nlohmann::json out{{"configs", labels},          {"store", store.root().string()},
                           {"cost_unit", "trial-steps"}, {"items", items},
                           {"total", total_json(all)},   {"shards", shards}};
  fmt::print("{}\n", out.dump(1));
}

void print_plan_summary(const study::Plan& plan, const Total& all,
                        const std::vector<Total>& per_shard) {
  fmt::print(
      "{} items ({} units, {} ablation seeds): {} stored, {} to run; cost {:.4g} "
      "trial-steps, {:.4g} to run\n",
      all.items, plan.units.size(), plan.pieces.size(), all.stored, all.items - all.stored,
      all.cost, all.missing_cost);
  if (plan.shards > 1) {
    double most = 0;
    for (const auto& t : per_shard) most = std::max(most, t.cost);
    for (std::size_t k = 0; k < per_shard.size(); ++k)
      fmt::print("shard {}: {} items, cost {:.4g} ({:.4g} to run)\n", k, per_shard[k].items,
                 per_shard[k].cost, per_shard[k].missing_cost);
    fmt::print("largest shard {:.4g} = {:.3f} x the mean\n", most,
               all.cost > 0 ? most * plan.shards / all.cost : 0.0);
  }
}

// `vaup plan`: each item with its shard, whether it is stored and its cost (a line each, or
// JSON), then the totals.
void show_plan(const PlanArgs& a) {
  const auto suites = a.suite.suites();
  auto work = select_work(study::plan_suites(suites), a.only, a.section);
  const auto plan = study::make_plan(std::move(work.units), std::move(work.tables), a.shards);
  const study::ResultStore store(a.suite.store());
  Total all;
  std::vector<Total> per_shard(static_cast<std::size_t>(plan.shards));
  nlohmann::json items = nlohmann::json::array();
  for (const auto& item : plan.items) {
    const bool stored = study::is_stored(plan, item, store);
    for (Total* t : {&all, &per_shard[static_cast<std::size_t>(item.shard)]}) {
      ++t->items;
      t->stored += stored ? 1 : 0;
      t->cost += item.cost;
      t->missing_cost += stored ? 0 : item.cost;
    }
    if (a.json)
      items.push_back({{"kind", kind_name(item.kind)},
                       {"key", item.key},
                       {"label", item.label},
                       {"path", item.path.string()},
                       {"cost", item.cost},
                       {"stored", stored},
                       {"shard", item.shard}});
    else
      fmt::print("{:>4} {:<6} {:>12.0f} {} {}\n", item.shard, stored ? "stored" : "to-run",
                 item.cost, item.key, item.label);
  }
  if (a.json)
    print_plan_json(a, store, items, all, per_shard);
  else
    print_plan_summary(plan, all, per_shard);
}

}  // namespace

void add_plan_command(CLI::App& app) {
  auto args = std::make_shared<PlanArgs>();
  auto* cmd = app.add_subcommand(
      "plan", "The units and ablation seeds a run would compute: key, label, cost, stored");
  add_suite_options(cmd, args->suite);
  cmd->add_option("--only", args->only, "counts, performance or ablation")
      ->check(CLI::IsMember({"counts", "performance", "ablation"}));
  cmd->add_option("--section", args->section, "Only this section, e.g. 5.2");
  cmd->add_option("--shards", args->shards, "Split into N shards as `vaup run --shard K/N` does")
      ->transform(count_in(1, study::limits::kShards));
  cmd->add_flag("--json", args->json, "Print the plan as JSON");
  cmd->callback([args] { show_plan(*args); });
}

VAUP_REGISTER_COMMAND(add_plan_command, 120);

}  // namespace vaup::cli
