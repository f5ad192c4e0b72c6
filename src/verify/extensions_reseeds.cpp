// Question 5 of `vaup extensions` (extensions.hpp): the claims judged again on the suites of
// other master seeds, each seed's dataset apart, then pooled.
#include "verify/extensions_parts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/non_central_chi_squared.hpp>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>

#include "agents/random.hpp"
#include "dataset/collect.hpp"
#include "dataset/tallies.hpp"
#include "gridworld/registry.hpp"
#include "study/config/unit.hpp"
#include "study/plan/suite_plan.hpp"
#include "verify/claim_statistics.hpp"
#include "verify/claims.hpp"
#include "verify/statistics.hpp"

namespace vaup::verify {

namespace {

using agents::AgentId;
using dataset::ExtensionRun;
using dataset::ShareContrast;

// The master seeds of a suite's reseeded sections, ascending.
std::vector<std::uint64_t> reseeds_of(const study::SuiteConfig& suite) {
  std::vector<std::uint64_t> seeds;
  for (const auto& sec : suite.sections)
    if (sec.seed && std::find(seeds.begin(), seeds.end(), *sec.seed) == seeds.end())
      seeds.push_back(*sec.seed);
  std::sort(seeds.begin(), seeds.end());
  return seeds;
}

// The suite cut down to the sections of one reseed.
study::SuiteConfig reseed_part(const study::SuiteConfig& suite, std::uint64_t seed) {
  study::SuiteConfig part = suite;
  part.sections.clear();
  for (const auto& sec : suite.sections)
    if (sec.seed == seed) part.sections.push_back(sec);
  return part;
}

int reseed_trials_of(const study::SuiteConfig& suite) {
  int trials = 0;
  for (const auto& sec : suite.sections)
    if (sec.seed && sec.trials) trials = std::max(trials, *sec.trials);
  return trials == 0 ? suite.trials : trials;
}

// The ablation tables of every reseed as one: each cell's best outcomes and episodes summed
// over the reseeds (a share over all their episodes), table by table and profile.
dataset::AblationData pool_ablation(const std::vector<dataset::Dataset>& per_seed) {
  dataset::AblationData pooled;
  std::map<std::pair<std::string, std::string>, std::size_t> at;
  std::vector<std::map<std::pair<std::string, std::string>, int>> best;
  for (const auto& data : per_seed) {
    if (!data.ablation) continue;
    for (const auto& t : data.ablation->tables) {
      const auto [it, fresh] = at.emplace(std::pair{t.table, t.profile}, pooled.tables.size());
      if (fresh) {
        auto copy = t;
        copy.seeds = 0;
        copy.seed = 0;
        pooled.tables.push_back(std::move(copy));
        best.emplace_back();
      }
      auto& table = pooled.tables[it->second];
      for (const auto& c : t.cells)
        best[it->second][{c.agent, c.env}] += static_cast<int>(std::lround(c.share * t.seeds));
      table.seeds += t.seeds;
    }
  }
  for (std::size_t i = 0; i < pooled.tables.size(); ++i)
    for (auto& c : pooled.tables[i].cells) {
      const int b = best[i][{c.agent, c.env}];
      c.share = pooled.tables[i].seeds > 0 ? static_cast<double>(b) / pooled.tables[i].seeds : 0;
      c.best = 2 * b > pooled.tables[i].seeds;
    }
  return pooled;
}

// Why one reseed alone cannot support an ablation claim: with n episodes a cell, the Wilson
// interval of n of n (or 0 of n) still reaches across the threshold. Empty when it can.
std::string per_reseed_limit(const ClaimSpec& claim, int episodes, const ClaimsConfig& claims,
                             std::size_t reseeds) {
  const bool ablation = std::all_of(claim.tests.begin(), claim.tests.end(),
                                    [](const auto& t) { return t.kind == ClaimKind::Ablation; });
  if (!ablation || episodes <= 0) return {};
  const auto all = wilson_interval(episodes, episodes);
  const auto none = wilson_interval(0, episodes);
  if (all.low > claims.threshold && none.high < claims.threshold) return {};
  return fmt::format(
      "one reseed has {} ablation episode{} a cell: {} of {} has the Wilson 95% interval "
      "{:.0f}%-{:.0f}%, 0 of {} {:.0f}%-{:.0f}%, neither clear of the {:g}% threshold, so no "
      "reseed alone can support it; pooled over the {} reseeds a cell has {} episodes",
      episodes, episodes == 1 ? "" : "s", episodes, episodes, all.low * 100, all.high * 100,
      episodes, none.low * 100, none.high * 100, claims.threshold * 100, reseeds,
      static_cast<std::size_t>(episodes) * reseeds);
}

// Question 5 from each reseed's dataset (per_seed[s] for e.reseeds[s]).
void judge_reseed_datasets(const std::vector<dataset::Dataset>& per_seed,
                           const ClaimsConfig& claims, const published::Published& published,
                           dataset::Extensions& e) {
  e.marks.clear();
  e.reseed_claims.clear();
  std::map<std::tuple<std::string, std::string, std::string>, std::size_t> mark_at;
  for (const auto& table : published.ablation)
    for (const auto& cell : table.cells) {
      mark_at[{table.table, cell.agent, cell.env}] = e.marks.size();
      dataset::ReseedMark m;
      m.table = table.table;
      m.agent = cell.agent;
      m.env = cell.env;
      m.published = cell.best;
      m.ours.assign(e.reseeds.size(), std::nullopt);
      e.marks.push_back(std::move(m));
    }
  int episodes = 0;  // the fewest ablation episodes a reseed's table has
  for (std::size_t s = 0; s < per_seed.size(); ++s) {
    const auto& data = per_seed[s];
    if (data.ablation)
      for (const auto& table : data.ablation->tables) {
        episodes = episodes == 0 ? table.seeds : std::min(episodes, table.seeds);
        for (const auto& cell : table.cells) {
          const auto it = mark_at.find({table.table, cell.agent, cell.env});
          if (it == mark_at.end()) continue;
          e.marks[it->second].ours[s] = cell.best;
        }
      }
    const auto record = evaluate_claims(claims, data, published);
    for (std::size_t c = 0; c < record.claims.size(); ++c) {
      if (s == 0) {
        dataset::ReseedClaim rc;
        rc.id = record.claims[c].id;
        rc.section = record.claims[c].section;
        e.reseed_claims.push_back(std::move(rc));
      }
      auto& rc = e.reseed_claims[c];
      rc.verdicts.push_back(record.claims[c].ours.verdict);
      rc.supported += record.claims[c].ours.verdict == dataset::ClaimVerdict::Supported ? 1 : 0;
    }
  }
  dataset::Dataset pooled;
  pooled.ablation = pool_ablation(per_seed);
  const auto record = evaluate_claims(claims, pooled, published);
  for (std::size_t c = 0; c < e.reseed_claims.size(); ++c) {
    const auto& spec = claims.claims[c];
    auto& rc = e.reseed_claims[c];
    rc.per_reseed_limit = per_reseed_limit(spec, episodes, claims, e.reseeds.size());
    const bool ablation = std::all_of(spec.tests.begin(), spec.tests.end(),
                                      [](const auto& t) { return t.kind == ClaimKind::Ablation; });
    if (!ablation) continue;
    rc.pooled = record.claims[c].ours.verdict;
    rc.pooled_checks = record.claims[c].ours.checks;
  }
  for (auto& m : e.marks)
    for (const auto& o : m.ours) m.agree += o && *o == m.published ? 1 : 0;
  e.reseed_summary = dataset::summarise_reseeds(e.reseed_claims);
}

}  // namespace

void question_5(const study::SuiteConfig& suite, const study::ResultStore& store,
                const ClaimsConfig& claims, const published::Published& published,
                dataset::Extensions& e) {
  e.reseeds = reseeds_of(suite);
  if (e.reseeds.empty()) return;
  e.reseed_trials = reseed_trials_of(suite);
  std::vector<dataset::Dataset> per_seed;
  for (const auto seed : e.reseeds) {
    const auto plans = study::plan_suites({reseed_part(suite, seed)});
    dataset::Dataset data;
    const auto stored = dataset::stored_units(plans, store);
    data.counts = dataset::collect_counts(plans, stored);
    data.performance = dataset::collect_performance(plans, stored);
    data.ablation = dataset::collect_ablation(plans, store);
    per_seed.push_back(std::move(data));
  }
  judge_reseed_datasets(per_seed, claims, published, e);
}

void judge_reseeds(const std::vector<study::SuiteConfig>& suites, const dataset::Dataset& data,
                   const ClaimsConfig& claims, const published::Published& published,
                   dataset::Extensions& e) {
  const study::SuiteConfig* suite = nullptr;
  for (const auto& s : suites)
    if (!reseeds_of(s).empty()) {
      if (suite)
        throw std::invalid_argument(fmt::format(
            "{}: a second suite with reseeded sections; one suite holds question 5's reseeds",
            s.file.string()));
      suite = &s;
    }
  if (!suite) throw std::invalid_argument("vaup extensions: no suite has reseeded sections");
  e.reseeds = reseeds_of(*suite);
  e.reseed_trials = reseed_trials_of(*suite);
  std::vector<dataset::Dataset> per_seed;
  for (const auto seed : e.reseeds) {
    std::set<std::string> ids;
    for (const auto& sec : reseed_part(*suite, seed).sections) ids.insert(sec.id);
    dataset::Dataset part;
    for (const auto& r : data.counts)
      if (ids.count(r.section)) part.counts.push_back(r);
    if (data.performance) {
      part.performance.emplace();
      for (const auto& r : *data.performance)
        if (ids.count(r.section)) part.performance->push_back(r);
    }
    if (data.ablation) {
      part.ablation.emplace();
      for (const auto& t : data.ablation->tables)
        if (ids.count(t.section)) part.ablation->tables.push_back(t);
    }
    if (part.counts.empty() && (!part.ablation || part.ablation->tables.empty()))
      throw std::runtime_error(fmt::format(
          "{}: no row of the sections of master seed {} ({}); it is not the dataset of {}",
          data.dir.string(), seed, *ids.begin(), suite->file.string()));
    per_seed.push_back(std::move(part));
  }
  judge_reseed_datasets(per_seed, claims, published, e);
}

}  // namespace vaup::verify
