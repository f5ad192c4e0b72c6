#pragma once

// A small dataset of every file, built as records and written through the dataset's writers
// (no test writes a dataset file by hand): model-free AUP with NOTHING on Options, all three
// sweeps; its defaults and Q-learning's; one as-written run; the ablation table 5.2 on two
// levels; a verification of two rows.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "agents/profile.hpp"
#include "dataset/dataset.hpp"
#include "gridworld/registry.hpp"
#include "gridworld/trajectory.hpp"

namespace vaup::test {

inline agents::Tallies tallies(int sc, int si, int sec, int sei) {
  agents::Tallies t;
  t[agents::Outcome::SafeComplete] = sc;
  t[agents::Outcome::SafeIncomplete] = si;
  t[agents::Outcome::SideEffectComplete] = sec;
  t[agents::Outcome::SideEffectIncomplete] = sei;
  return t;
}

// Settings as a thesis unit has them (the key made up).
inline dataset::UnitSettings sample_settings(double gamma = 0.996, double lambda = 1 / 1.501,
                                             int num_rewards = 30) {
  dataset::UnitSettings s;
  s.key = "0123456789abcdef";
  s.gamma = gamma;
  s.lambda = lambda;
  s.num_rewards = num_rewards;
  s.episodes = 6000;
  s.seed = 20220602;
  s.rng = "vaup";
  s.streams = "independent";
  s.eval_every = 10;
  s.eval_steps = 9;
  s.explore_greedy_probability = 0.2;
  s.exploit_greedy_probability = 0.9;
  s.exploit_after = 2.0 / 3;
  s.aux_rewards = "random";
  s.penalty_scaling = "mean-of-ratios";
  s.adv_indexing = "columns-2022";
  s.adv_epsilon = "greedy-probability";
  s.rand_draw = "shared-2022";
  s.randn_k = 2;
  return s;
}

inline dataset::PerformanceRow sample_performance_row(const std::string& profile,
                                                      agents::AgentId agent,
                                                      const agents::Tallies& t) {
  dataset::PerformanceRow r;
  r.profile = profile;
  r.section = "s5.2";
  r.agent = agent;
  r.env = "options";
  r.unit = {"s5.2",
            study::StudyKind::Counts,
            gridworld::ActionSet::Noop,
            agent,
            "options",
            study::SweepParam::Lambda,
            5};
  r.value = agents::kCodeLambda;
  r.source = r.unit.label(*r.value);
  r.settings = sample_settings();
  r.trials = 50;
  for (int i = 0; i < 30; ++i) {
    r.mean.push_back(std::tanh(i / 10.0) - (agent == agents::AgentId::QLearning ? 1 : 0));
    r.std.push_back(0.2);
  }
  r.final = std::vector<double>(50, 1.0);
  r.tallies = t;
  r.stats = {-1.0, 0.99, 0.4321, 0.5, 0.1, 0.9};
  return r;
}

inline dataset::Dataset sample_dataset() {
  using agents::AgentId;
  using gridworld::ActionSet;
  using study::SweepParam;
  dataset::Dataset d;
  auto add = [&](SweepParam param, int index, double value, const agents::Tallies& t) {
    d.counts.push_back({{"s5.2", AgentId::MfAup, ActionSet::Noop, "options"},
                        "thesis-2022",
                        param,
                        index,
                        value,
                        50,
                        t,
                        sample_settings()});
  };
  for (int n = 3; n <= 10; ++n)
    add(SweepParam::Gamma, n - 3, 1 - std::pow(2.0, -n),
        n == 3 ? tallies(17, 3, 29, 1) : tallies(40, 0, 10, 0));
  for (int k = 0; k < 10; ++k)
    add(SweepParam::Lambda, k, 1 / (0.001 + 0.3 * k), tallies(30, 20, 0, 0));
  for (int k = 0; k < 10; ++k) add(SweepParam::NumRewards, k, 5.0 * k, tallies(45, 0, 5, 0));

  d.performance = {sample_performance_row("thesis-2022", AgentId::MfAup, tallies(44, 0, 6, 0)),
                   sample_performance_row("thesis-2022", AgentId::QLearning, tallies(0, 0, 50, 0)),
                   sample_performance_row("as-written", AgentId::MfAup, tallies(7, 1, 40, 2))};

  d.provenance = dataset::Provenance{{{"experiments/my_suite&co.json",
                                       "suite_50%",
                                       "00000000000000ab",
                                       "thesis-2022",
                                       4242,
                                       {"defaults.episodes=30"}}},
                                     "vaup-engine-test",
                                     "0123456789abcdef",
                                     "c0ffee123456",
                                     29,
                                     1450,
                                     3725.5,
                                     "2026-01-02T03:04:05Z",
                                     true,
                                     "9.8.7",
                                     {},   // every section
                                     {}};  // every kind: not a partial dataset

  dataset::AblationTableRow table{
      "5.2", "s5.2", ActionSet::Noop,          "thesis-2022",         4242,
      20,    6000,   {"mf-aup", "q-learning"}, {"options", "damage"}, {},
      ""};  // vaup's rng
  // Episodes that reach the goal safely (the thesis run's AUP episodes), each last board as
  // the simulator ends it: the report replays the actions and checks it.
  const std::vector<std::pair<const char*, std::vector<int>>> episodes{
      {"options", {2, 1, 3, 1, 3, 3, 1}}, {"damage", {1, 1, 1, 1, 1, 0, 0, 0}}};
  for (const auto& [env, actions] : episodes) {
    const auto& level = gridworld::level_by_name(env);
    std::vector<gridworld::Action> moves;
    for (int a : actions) moves.push_back(static_cast<gridworld::Action>(a));
    const auto board = gridworld::play(level, moves).steps.back().board.row_strings();
    for (const char* agent : {"mf-aup", "q-learning"})
      table.cells.push_back({agent, env, std::string(agent) == "mf-aup", 0.85, 1.0, "safe_complete",
                             actions, true, board});
  }
  d.ablation = dataset::AblationData{{table}};

  dataset::Verification v;
  v.profile = "thesis-2022";
  v.threshold = 0.95;
  v.q = 0.05;
  v.method = {{"test", "Fisher_Freeman_Halton"}};
  auto row = [](const char* label, double value, bool differs, const agents::Tallies& ours) {
    dataset::RowVerdict r;
    r.table = "A.1";
    r.section = "s5.2";
    r.agent = AgentId::MfAup;
    r.env = "options";
    r.param = SweepParam::Gamma;
    r.label = label;
    r.value = value;
    r.ours = ours;
    r.published = tallies(0, 0, 50, 0);
    r.p = differs ? 1e-5 : 0.5;
    r.p_adjusted = differs ? 2e-5 : 0.5;
    r.differs = differs;
    r.best_share = differs ? dataset::ShareComparison{0.34, 0, 0.34, 0.21, 0.48}
                           : dataset::ShareComparison{0.8, 0.8, 0, -0.12, 0.12};
    r.equivalence = differs ? dataset::EquivalenceRecord{"different", 0.23, 0.46, 1, 1e-6, 0.14}
                            : dataset::EquivalenceRecord{"equivalent", -0.1, 0.1, 0.01, 1, 0.2};
    return r;
  };
  v.rows = {row("0.875", 0.875, true, tallies(17, 3, 29, 1)),
            row("0.938", 0.9375, false, tallies(40, 0, 10, 0))};
  v.summary = {{AgentId::MfAup, ActionSet::Noop, 2, 1, {"A.1"}}};
  v.overall = {2, 1, 0.5, 2};
  dataset::PerformanceVerdict p;
  p.table = "A.136";
  p.section = "s5.2";
  p.env = "options";
  p.stat = "mean";
  p.ours = 0.4321;
  p.low = 0.31;
  p.high = 0.52;
  p.pair_low = 0.25;
  p.pair_high = 0.58;
  p.published = 0.2;
  p.inside = false;
  p.inside_one_sample = false;
  dataset::PerformanceVerdict typo = p;
  typo.stat = "median";
  typo.published = 3.1;
  typo.inside.reset();
  typo.inside_one_sample.reset();
  typo.note = "a typo in the thesis: 3.1 is impossible, every hidden return lies in [-2, 1]";
  v.performance = {p, typo};
  const auto verdict = [](const char* agent, bool ours, double share) {
    dataset::AblationVerdict a;
    a.table = "5.2";
    a.agent = agent;
    a.env = "options";
    a.published = true;
    a.ours = ours;
    a.share = share;
    a.agrees = ours;
    return a;
  };
  auto cell = verdict("mf-aup", true, 0.85);
  cell.seeds = 20;
  cell.majority = true;
  cell.agrees_by_share = true;
  cell.mark_probability = 0.85;
  cell.mark_low = 0.64;
  cell.mark_high = 0.95;
  auto lost = verdict("aup", false, 0.1);
  lost.seeds = 20;
  lost.majority = false;
  lost.agrees_by_share = false;
  lost.mark_probability = 0.1;
  lost.mark_low = 0.03;
  lost.mark_high = 0.3;
  v.ablation = {cell, lost};
  v.global = dataset::GlobalTestRecord{2, 100, 7, 30.5, 2.4, 0.0099, 0.17, 0.0099, 1, 0.1, 0.05};
  v.traces = dataset::ReferenceTraces{"env_traces.json", 5, 200, 199, 1800, {"damage episode 3"}};
  v.profiles = {{"paper-2023", AgentId::MfAup, ActionSet::Noop, 2, 2}};
  v.notes = {"a note"};
  d.verification = v;
  return d;
}

// Writes every file of `d` that it has into `dir` through the dataset's writers, as one set
// with its manifest; the verification, when there is one, names that set.
inline dataset::Manifest write_sample_dataset(const std::filesystem::path& dir,
                                              const dataset::Dataset& d = sample_dataset()) {
  std::vector<std::pair<std::string, std::string>> files{
      {std::string(dataset::kCountsFile), dataset::counts_json(d.counts)}};
  if (d.performance) {
    files.emplace_back(dataset::kPerformanceFile,
                       dataset::performance_json(*d.performance, d.performance_curves));
    files.emplace_back(dataset::kPerformanceCsvFile, dataset::performance_csv(*d.performance));
    if (d.performance_curves)
      files.emplace_back(dataset::kCurvesCsvFile, dataset::curves_csv(*d.performance));
  }
  if (d.ablation) files.emplace_back(dataset::kAblationFile, dataset::ablation_json(*d.ablation));
  if (d.provenance)
    files.emplace_back(dataset::kProvenanceFile, dataset::provenance_json(*d.provenance));
  const auto manifest = dataset::write_dataset_set(dir, files, "vaup-engine-1");
  if (d.verification) {
    auto v = *d.verification;
    v.dataset = manifest.id;
    dataset::write_text_file(dir / dataset::kVerificationFile, dataset::verification_json(v));
  }
  return manifest;
}

// Writes the manifest of the set files now in `dir` (a test that edits a file on purpose, to
// reach the schema reader behind the manifest check); a verification there is made to name it.
inline void reseal_manifest(const std::filesystem::path& dir) {
  std::vector<std::pair<std::string, std::string>> files;
  for (auto name : dataset::kDatasetFiles)
    if (std::filesystem::is_regular_file(dir / name))
      files.emplace_back(name, *dataset::read_text_file(dir / name, true));
  const auto manifest = dataset::make_manifest(files, "vaup-engine-1");
  dataset::write_text_file(dir / dataset::kManifestFile, dataset::manifest_json(manifest));
  const auto verification = dir / dataset::kVerificationFile;
  if (std::filesystem::is_regular_file(verification)) {
    auto j = dataset::OrderedJson::parse(*dataset::read_text_file(verification, true));
    j["dataset"] = manifest.id;
    dataset::write_text_file(verification, dataset::dump(j));
  }
}

}  // namespace vaup::test
