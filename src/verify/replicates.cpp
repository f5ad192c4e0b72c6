#include "verify/replicates.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>

#include "dataset/tallies.hpp"
#include "gridworld/registry.hpp"
#include "study/config/unit.hpp"
#include "verify/statistics.hpp"

namespace vaup::verify {

namespace {

// A run with what the pairing and the reason need.
struct Shown {
  dataset::ReplicateRun run;
  std::string position;  // the seed identity's part that places it: "counts lambda[5]", ...
  bool ablation = false;
};

std::string setting_key(const std::string& profile, gridworld::ActionSet set, agents::AgentId agent,
                        const std::string& env, int trials, const dataset::UnitSettings& s) {
  std::string k = fmt::format("{};{};{};{};{}", profile, gridworld::action_set_name(set),
                              agents::agent_name(agent), env, trials);
  auto fields = dataset::settings_fields(s);
  const auto columns = dataset::settings_columns();
  for (std::size_t i = 0; i < fields.size() && i < columns.size(); ++i)
    if (columns[i] != "key") k += ";" + columns[i] + "=" + fields[i];
  return k;
}

std::string setting_text(const std::string& profile, gridworld::ActionSet set,
                         agents::AgentId agent, const std::string& env, int trials,
                         const dataset::UnitSettings& s) {
  return fmt::format("{} {} {} {}: γ = {:g}, λ = {:.3f}, |R| = {}, {} trials, master seed {}",
                     profile, gridworld::action_set_name(set), agents::agent_name(agent), env,
                     s.gamma, s.lambda, s.num_rewards, trials, s.seed);
}

std::string reason_of(const Shown& a, const Shown& b) {
  if (a.ablation)
    return fmt::format(
        "different runs: each ablation seed trains under an identity naming its table ({} and "
        "{}), so the two tables' episodes draw independent streams; they are independent "
        "replications of one setting",
        a.position, b.position);
  return fmt::format(
      "different units: vaup seeds each unit from its identity, which names the study and the "
      "sweep position ({} and {}), so the two draw independent streams; they are independent "
      "replications of one setting",
      a.position, b.position);
}

// The runs of the sources grouped by setting, in the order the settings first appear.
struct Groups {
  std::map<std::string, std::vector<Shown>> runs;
  std::vector<std::string> order;
  std::map<std::string, std::string> texts;

  void add(const std::string& key, const std::string& text, Shown s) {
    auto& g = runs[key];
    if (g.empty()) order.push_back(key);
    texts.emplace(key, text);
    g.push_back(std::move(s));
  }
};

// The master seeds of the first source: runs of other seeds are not replications of its
// settings.
std::set<std::uint64_t> first_source_seeds(const std::vector<ReplicateSource>& sources) {
  std::set<std::uint64_t> seeds;
  if (!sources.empty() && sources.front().data) {
    for (const auto& r : sources.front().data->counts) seeds.insert(r.settings.seed);
    if (sources.front().data->performance)
      for (const auto& r : *sources.front().data->performance) seeds.insert(r.settings.seed);
  }
  return seeds;
}

void add_counts(const ReplicateSource& src, const std::set<std::uint64_t>& seeds, Groups& groups) {
  for (const auto& r : src.data->counts) {
    if (!seeds.count(r.settings.seed)) continue;
    Shown s;
    s.run = {src.name,
             fmt::format("{} counts {}[{}]", r.section, study::param_name(r.param), r.index),
             r.settings.key,
             dataset::best_outcomes(r.env, r.tallies),
             r.tallies.total(),
             r.tallies};
    s.position = fmt::format("counts {}[{}]", study::param_name(r.param), r.index);
    groups.add(setting_key(r.profile, r.action_set, r.agent, r.env, r.trials, r.settings),
               setting_text(r.profile, r.action_set, r.agent, r.env, r.trials, r.settings), s);
  }
}

void add_performance(const ReplicateSource& src, const std::set<std::uint64_t>& seeds,
                     Groups& groups) {
  if (!src.data->performance) return;
  for (const auto& r : *src.data->performance) {
    if (!seeds.count(r.settings.seed)) continue;
    Shown s;
    const std::string sweep =
        r.unit.param ? fmt::format("{}[{}]", study::param_name(*r.unit.param), r.unit.index)
                     : std::string("defaults");
    s.position = fmt::format("{} {}", study::study_name(r.unit.study), sweep);
    const auto table =
        r.unit.study == study::StudyKind::Performance
            ? fmt::format("{} {}", r.section, s.position)
            : fmt::format("{} performance row (the unit of {})", r.section, s.position);
    s.run = {src.name,          table,    r.settings.key, dataset::best_outcomes(r.env, r.tallies),
             r.tallies.total(), r.tallies};
    groups.add(setting_key(r.profile, r.action_set, r.agent, r.env, r.trials, r.settings),
               setting_text(r.profile, r.action_set, r.agent, r.env, r.trials, r.settings), s);
  }
}

void add_ablation(const ReplicateSource& src, const std::set<std::uint64_t>& seeds,
                  Groups& groups) {
  if (!src.data->ablation) return;
  for (const auto& t : src.data->ablation->tables) {
    if (!seeds.count(t.seed)) continue;
    for (const auto& c : t.cells) {
      Shown s;
      s.ablation = true;
      s.position = fmt::format("ablation={}", t.table);
      const int best = static_cast<int>(std::lround(c.share * t.seeds));
      s.run = {src.name,
               fmt::format("Table {}", t.table),
               fmt::format("ablation {} {}", t.table, t.section),
               best,
               t.seeds,
               std::nullopt};
      groups.add(fmt::format("ablation;{};{};{};{};{};{};{}", t.profile,
                             gridworld::action_set_name(t.action_set), c.agent, c.env, t.seed,
                             t.seeds, t.episodes),
                 fmt::format("{} {} {} {} (ablation): {} seeds from master seed {}, {} episodes",
                             t.profile, gridworld::action_set_name(t.action_set), c.agent, c.env,
                             t.seeds, t.seed, t.episodes),
                 s);
    }
  }
}

// The p values of the tested pairs, each with the index of its pair in out.pairs.
struct Tested {
  std::vector<double> p;
  std::vector<std::size_t> at;
};

// The distinct runs of one setting (an ablation table's cell is its own run; rows of one unit
// key are one), each with every table that shows it; the repeats are recorded as same-unit
// pairs.
std::vector<Shown> distinct_runs(const std::vector<Shown>& g, const std::string& setting,
                                 dataset::Replicates& out) {
  std::vector<Shown> runs;
  for (const auto& s : g) {
    auto same = std::find_if(runs.begin(), runs.end(), [&](const Shown& r) {
      return !s.ablation && !r.ablation && r.run.key == s.run.key;
    });
    if (same == runs.end()) {
      runs.push_back(s);
      continue;
    }
    dataset::ReplicatePair pair;
    pair.setting = setting;
    pair.a = same->run;
    pair.b = s.run;
    pair.same_unit = true;
    pair.reason = fmt::format("one unit ({}) shown in both: identical by construction", s.run.key);
    ++out.same_unit;
    out.pairs.push_back(std::move(pair));
  }
  return runs;
}

// Every two distinct runs of one setting tested against each other.
void test_pairs(const std::vector<Shown>& runs, const std::string& setting, double alpha,
                dataset::Replicates& out, Tested& tested) {
  for (std::size_t i = 0; i < runs.size(); ++i)
    for (std::size_t j = i + 1; j < runs.size(); ++j) {
      dataset::ReplicatePair pair;
      pair.setting = setting;
      pair.a = runs[i].run;
      pair.b = runs[j].run;
      const auto as_tallies = [](const dataset::ReplicateRun& r) {
        return r.tallies ? r.tallies->counts : std::array<int, 4>{r.best, r.n - r.best, 0, 0};
      };
      pair.p = fisher_freeman_halton(as_tallies(pair.a), as_tallies(pair.b));
      pair.reason = reason_of(runs[i], runs[j]);
      tested.p.push_back(*pair.p);
      tested.at.push_back(out.pairs.size());
      ++out.tested;
      out.below_alpha += *pair.p < alpha ? 1 : 0;
      out.pairs.push_back(std::move(pair));
    }
}

void adjust_holm(const Tested& tested, double alpha, dataset::Replicates& out) {
  const auto adjusted = holm(tested.p);
  for (std::size_t i = 0; i < tested.p.size(); ++i) {
    auto& pair = out.pairs[tested.at[i]];
    pair.p_holm = adjusted[i];
    pair.rejected = adjusted[i] < alpha;
    out.rejected += pair.rejected ? 1 : 0;
  }
}

}  // namespace

dataset::Replicates measure_replicates(const std::vector<ReplicateSource>& sources, double alpha) {
  dataset::Replicates out;
  out.alpha = alpha;
  const auto seeds = first_source_seeds(sources);
  Groups groups;
  for (const auto& src : sources) {
    if (!src.data) continue;
    out.sources.push_back(src.name);
    add_counts(src, seeds, groups);
    add_performance(src, seeds, groups);
    add_ablation(src, seeds, groups);
  }
  Tested tested;
  for (const auto& key : groups.order) {
    const auto& g = groups.runs[key];
    // A table shows a setting once: runs of one table (the same ablation table in two
    // sources) are not a second showing.
    std::set<std::string> tables;
    for (const auto& s : g) tables.insert(s.run.source + "/" + s.run.table);
    if (tables.size() < 2) continue;
    ++out.settings;
    const auto runs = distinct_runs(g, groups.texts[key], out);
    test_pairs(runs, groups.texts[key], alpha, out, tested);
  }
  adjust_holm(tested, alpha, out);
  out.expected = alpha * out.tested;
  return out;
}

}  // namespace vaup::verify
