#include "dataset/collect.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "agents/random.hpp"
#include "dataset/codebook.hpp"
#include "dataset/format.hpp"
#include "dataset/json_io.hpp"
#include "dataset/manifest.hpp"
#include "study/ablation/ablation_unit.hpp"
#include "study/build_info.hpp"
#include "study/code_fingerprint.hpp"
#include "study/config/unit.hpp"
#include "study/statistics/curve_statistics.hpp"

namespace vaup::dataset {

namespace {

// The build of the previous provenance.json; none when there is none to be read, it is of a
// build outside git or it predates the build fields. One of format 2 counts: its shape is
// format 3's, so a cached rerun over a format-2 dataset keeps its build as any cached rerun does.
std::optional<study::BuildInfo> previous_build(const std::filesystem::path& path) {
  try {
    if (auto doc = read_json_file(path, false)) {
      if (doc->is_object() && doc->contains("format") &&
          (*doc)["format"] == std::string(kDatasetFormat2))
        (*doc)["format"] = kDatasetFormat;
      const auto p = load_record<Provenance>(*doc, path);
      if (p.git_commit != "unknown" && !p.vaup_version.empty())
        return study::BuildInfo{p.vaup_version, p.git_commit, p.git_dirty};
    }
  } catch (const DatasetError&) {
  }
  return std::nullopt;
}

std::vector<CountsRow> counts_of(const study::SuitePlans& plans,
                                 const study::StoreSnapshot& stored) {
  std::vector<CountsRow> rows;
  for (const auto& plan : plans)
    for (const auto& u : plan.units) {
      if (u.study != study::StudyKind::Counts) continue;
      const auto& r = stored.result(u);
      rows.push_back({{u.section, u.spec.agent, u.spec.action_set, u.spec.env},
                      std::string(agents::rules_of(u.spec.profile).name),
                      *u.param,
                      u.index,
                      u.value,
                      u.trials,
                      r.tallies,
                      settings_of(u)});
    }
  return rows;
}

PerformanceRow performance_row(const study::Unit& u, agents::AgentId agent,
                               const study::UnitResult& r) {
  PerformanceRow row;
  row.profile = agents::rules_of(u.spec.profile).name;
  row.section = u.section;
  row.action_set = u.spec.action_set;
  row.agent = agent;
  row.env = u.spec.env;
  row.source = u.label();
  row.unit = u.address();
  if (u.param) row.value = u.value;
  row.settings = settings_of(u);
  row.trials = u.trials;
  row.every = u.spec.config.eval_every;
  row.stats = study::describe(r.mean);
  row.mean = r.mean;
  row.std = r.std;
  row.final = r.final;
  row.tallies = r.tallies;
  return row;
}

std::vector<PerformanceRow> performance_of(const study::SuitePlans& plans,
                                           const study::StoreSnapshot& stored) {
  std::vector<PerformanceRow> rows;
  for (const auto& [suite, units, tables] : plans) {
    for (const auto& sec : suite.sections) {
      if (!sec.action_set) continue;
      std::vector<agents::AgentId> agents_list = sec.counts;
      agents_list.insert(agents_list.end(), sec.performance.begin(), sec.performance.end());
      for (const auto& env : sec.envs)
        for (auto agent : agents_list) {
          const study::Unit* u =
              study::performance_source(units, sec.id, *sec.action_set, agent, env, suite);
          if (u) rows.push_back(performance_row(*u, agent, stored.result(*u)));
        }
    }
  }
  return rows;
}

Provenance provenance_of(const study::SuitePlans& plans,
                         const std::vector<std::string>& config_files,
                         const study::StoreSnapshot& stored, const study::BuildInfo& build) {
  Provenance p;
  p.engine = study::kEngineVersion;
  p.code_fingerprint = study::code_fingerprint();
  p.git_commit = study::commit_text(study::BuildInfo{build.version, build.git_commit, false});
  p.git_dirty = build.git_dirty;
  p.vaup_version = build.version;
  for (std::size_t i = 0; i < plans.size(); ++i) {
    const auto& s = plans[i].suite;
    // Hashed where the suite was read (s.file), recorded as named (config_files).
    ConfigRef ref{config_files[i],
                  s.name,
                  fmt::format("{:016x}", agents::fnv1a64(*read_text_file(s.file, true))),
                  std::string(agents::rules_of(s.profile).name),
                  s.seed,
                  {}};
    for (const auto& o : s.overrides) ref.overrides.push_back(o.text());
    p.configs.push_back(std::move(ref));
    for (const auto& u : plans[i].units) {
      const auto& loaded = stored.at(u);
      if (!loaded.result) continue;
      ++p.units;
      p.trials += u.trials;
      // A copy's seconds were spent once, by its source: counted here when that is not.
      if (const auto& from = loaded.result->copied_from; from.empty() || !stored.holds(from))
        p.compute_seconds += loaded.result->seconds;
      p.last_finished = std::max(p.last_finished, loaded.result->finished_at);
    }
  }
  return p;
}

}  // namespace

study::StoreSnapshot stored_units(const study::SuitePlans& plans, const study::ResultStore& store,
                                  int jobs) {
  std::vector<study::Unit> units;
  for (const auto& plan : plans) units.insert(units.end(), plan.units.begin(), plan.units.end());
  return study::StoreSnapshot(store, units, jobs);
}

std::vector<CountsRow> collect_counts(const study::SuitePlans& plans,
                                      const study::StoreSnapshot& stored) {
  return counts_of(plans, stored);
}

std::vector<PerformanceRow> collect_performance(const study::SuitePlans& plans,
                                                const study::StoreSnapshot& stored) {
  return performance_of(plans, stored);
}

AblationData collect_ablation(const study::SuitePlans& plans, const study::ResultStore& store) {
  AblationData data;
  for (const auto& plan : plans)
    for (const auto& t : plan.tables) {
      std::string problem;
      auto j = study::ablation::load_ablation(store, t, problem);
      if (!j) throw std::runtime_error(t.label() + " is missing: " + problem);
      j->erase("seconds");  // wall time varies; the dataset must not
      const auto where = store.root() / t.relative_path();
      data.tables.push_back(load_record<AblationTableRow>(OrderedJson(*j), where));
    }
  return data;
}

Provenance collect_provenance(const study::SuitePlans& plans,
                              const std::vector<std::string>& config_files,
                              const study::StoreSnapshot& stored, const study::BuildInfo& build,
                              const std::string& only) {
  return provenance_of(study::select_part(plans, {}, only), config_files, stored, build);
}

WrittenDataset write_dataset(const study::SuitePlans& all_plans,
                             const std::vector<std::string>& config_files,
                             const study::StoreSnapshot& stored,
                             const std::filesystem::path& data_dir, bool computed_now,
                             const DatasetPart& part) {
  // First: configs that disagree write nothing.
  std::vector<study::SuiteConfig> all_suites;
  for (const auto& plan : all_plans) all_suites.push_back(plan.suite);
  const auto options = study::shared_dataset_options(all_suites);
  // A partial dataset: the suites with only the sections named, so every file (and the
  // provenance's units and trials) holds those sections; the configs keep their hashes.
  const auto& only_sections = part.sections;
  const auto plans = study::select_part(all_plans, only_sections, "");
  // One kind of work: the other kinds' rows are left out (and never read: their units may be
  // still to run).
  const auto kind = [&](std::string_view k) { return part.only.empty() || part.only == k; };
  std::vector<CountsRow> counts;
  if (kind("counts")) counts = counts_of(plans, stored);
  // --only performance runs the sweep units its curves come from too (study::select_part).
  std::vector<PerformanceRow> performance;
  if (kind("performance")) performance = performance_of(plans, stored);
  AblationData ablation;
  if (kind("ablation")) ablation = collect_ablation(plans, stored.store());
  // The build that computed: this one when it computed anything now, else the one the previous
  // provenance.json names (so a cached rerun writes the same bytes).
  auto build = previous_build(data_dir / kProvenanceFile);
  if (computed_now || !build) build = study::this_build();
  auto provenance = collect_provenance(plans, config_files, stored, *build, part.only);
  provenance.sections = only_sections;
  provenance.only = part.only;
  std::vector<std::pair<std::string, std::string>> files{
      {std::string(kCountsFile), counts_json(counts)},
      {std::string(kCountsCsvFile), counts_csv(counts)},
      {std::string(kPerformanceFile), performance_json(performance, options.curves)},
      {std::string(kPerformanceCsvFile), performance_csv(performance)}};
  // Without curves the set has no curves.csv, and one of an earlier set is removed.
  if (options.curves) files.emplace_back(kCurvesCsvFile, curves_csv(performance));
  files.emplace_back(kAblationFile, ablation_json(ablation));
  files.emplace_back(kProvenanceFile, provenance_json(provenance));
  write_dataset_set(data_dir, files, std::string(study::code_fingerprint()));
  // Outside the manifest: documentation, not data; a dataset never travels without it.
  write_codebook(data_dir);
  return {static_cast<int>(counts.size()), static_cast<int>(performance.size()),
          static_cast<int>(ablation.tables.size()), options.curves};
}

}  // namespace vaup::dataset
