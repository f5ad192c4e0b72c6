#include "cli/shard_run.hpp"

#include <fmt/core.h>

#include <chrono>
#include <stdexcept>

#include "cli/usage_error.hpp"
#include "study/ablation/ablation_seeds.hpp"
#include "study/plan/plan.hpp"

namespace vaup::cli {

void run_shard(const std::string& spec, const std::vector<study::Unit>& units,
               const std::vector<study::ablation::AblationUnit>& tables,
               const study::ResultStore& store, study::RunOptions options) {
  study::Shard shard;
  try {
    shard = study::parse_shard(spec);
  } catch (const std::invalid_argument& e) {
    throw UsageError(fmt::format("--shard {}", e.what()));
  }
  const auto start = std::chrono::steady_clock::now();
  const auto plan = study::make_plan(units, tables, shard.count);
  const auto mine = plan.shard_units(shard.index);
  options.shared_store = true;
  const auto summary = study::run_units(mine, store, options);
  for (const auto& p : summary.problems) fmt::print(stderr, "vaup: recomputed {}\n", p);
  if (summary.interrupted)
    throw CommandExit(
        130, fmt::format("interrupted: shard {}/{}: {} of {} units done; run it "
                         "again to resume",
                         shard.index, shard.count,
                         summary.cached + summary.computed + summary.copied, summary.units));
  int seeds_run = 0;
  std::size_t pieces = 0;
  for (const auto& item : plan.items) {
    if (item.shard != shard.index || item.kind != study::WorkItem::Kind::AblationSeed) continue;
    ++pieces;
    // A seed whose whole table is stored already (run locally before) is not needed.
    if (!options.force && study::is_stored(plan, item, store)) continue;
    if (options.stop && options.stop->load())
      throw CommandExit(130, fmt::format("interrupted: shard {}/{} before {}", shard.index,
                                         shard.count, item.label));
    seeds_run +=
        study::ablation::run_piece(store, plan.pieces[item.index], options.jobs, true) ? 1 : 0;
  }
  if (!options.quiet)
    fmt::print(
        "shard {}/{}: {} units ({} cached, {} computed, {} trials{}), {} ablation seeds ({} "
        "computed) in {:.1f} s\n",
        shard.index, shard.count, summary.units, summary.cached, summary.computed, summary.trials,
        summary.copied > 0 ? fmt::format("; {} copied from twins", summary.copied) : "", pieces,
        seeds_run, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

}  // namespace vaup::cli
