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

// Each suite's units (study::plan_units), in suite order: planned once for all a dataset reads.
using PlannedUnits = std::vector<std::vector<study::Unit>>;

PlannedUnits plan_suites(const std::vector<study::SuiteConfig>& suites,
                         const study::UnitFilter& filter = {}) {
  PlannedUnits planned;
  planned.reserve(suites.size());
  for (const auto& suite : suites) planned.push_back(study::plan_units(suite, filter));
  return planned;
}

// The units of one kind of work (DatasetPart::only), as `vaup run --only` selects them: a
// study's, for performance with the sweep units its curves come from; none for the ablation
// tables; every unit for none.
PlannedUnits plan_part(const std::vector<study::SuiteConfig>& suites, const std::string& only) {
  study::UnitFilter filter;
  if (only == "counts") filter.only = study::StudyKind::Counts;
  if (only == "performance") filter.only = study::StudyKind::Performance;
  if (only == "ablation") return PlannedUnits(suites.size());
  return plan_suites(suites, filter);
}

std::vector<CountsRow> counts_of(const PlannedUnits& planned, const study::StoreSnapshot& stored) {
  std::vector<CountsRow> rows;
  for (const auto& units : planned)
    for (const auto& u : units) {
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

std::vector<PerformanceRow> performance_of(const std::vector<study::SuiteConfig>& suites,
                                           const PlannedUnits& planned,
                                           const study::StoreSnapshot& stored) {
  std::vector<PerformanceRow> rows;
  for (std::size_t i = 0; i < suites.size(); ++i) {
    const auto& suite = suites[i];
    for (const auto& sec : suite.sections) {
      if (!sec.action_set) continue;
      std::vector<agents::AgentId> agents_list = sec.counts;
      agents_list.insert(agents_list.end(), sec.performance.begin(), sec.performance.end());
      for (const auto& env : sec.envs)
        for (auto agent : agents_list) {
          const study::Unit* u =
              study::performance_source(planned[i], sec.id, *sec.action_set, agent, env, suite);
          if (u) rows.push_back(performance_row(*u, agent, stored.result(*u)));
        }
    }
  }
  return rows;
}

Provenance provenance_of(const std::vector<study::SuiteConfig>& suites, const PlannedUnits& planned,
                         const std::vector<std::string>& config_files,
                         const study::StoreSnapshot& stored, const study::BuildInfo& build) {
  Provenance p;
  p.engine = study::kEngineVersion;
  p.code_fingerprint = study::code_fingerprint();
  p.git_commit = study::commit_text(study::BuildInfo{build.version, build.git_commit, false});
  p.git_dirty = build.git_dirty;
  p.vaup_version = build.version;
  for (std::size_t i = 0; i < suites.size(); ++i) {
    const auto& s = suites[i];
    // Hashed where the suite was read (s.file), recorded as named (config_files).
    ConfigRef ref{config_files[i],
                  s.name,
                  fmt::format("{:016x}", agents::fnv1a64(*read_text_file(s.file, true))),
                  std::string(agents::rules_of(s.profile).name),
                  s.seed,
                  {}};
    for (const auto& o : s.overrides) ref.overrides.push_back(o.text());
    p.configs.push_back(std::move(ref));
    for (const auto& u : planned[i]) {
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

study::StoreSnapshot stored_units(const std::vector<study::SuiteConfig>& suites,
                                  const study::ResultStore& store, int jobs) {
  std::vector<study::Unit> units;
  for (auto& planned : plan_suites(suites))
    units.insert(units.end(), std::make_move_iterator(planned.begin()),
                 std::make_move_iterator(planned.end()));
  return study::StoreSnapshot(store, units, jobs);
}

std::vector<CountsRow> collect_counts(const std::vector<study::SuiteConfig>& suites,
                                      const study::StoreSnapshot& stored) {
  return counts_of(plan_suites(suites), stored);
}

std::vector<PerformanceRow> collect_performance(const std::vector<study::SuiteConfig>& suites,
                                                const study::StoreSnapshot& stored) {
  return performance_of(suites, plan_suites(suites), stored);
}

AblationData collect_ablation(const std::vector<study::SuiteConfig>& suites,
                              const study::ResultStore& store) {
  AblationData data;
  for (const auto& s : suites)
    for (const auto& t : study::ablation::plan_ablation_units(s)) {
      std::string problem;
      auto j = study::ablation::load_ablation(store, t, problem);
      if (!j) throw std::runtime_error(t.label() + " is missing: " + problem);
      j->erase("seconds");  // wall time varies; the dataset must not
      const auto where = store.root() / t.relative_path();
      data.tables.push_back(load_record<AblationTableRow>(OrderedJson(*j), where));
    }
  return data;
}

Provenance collect_provenance(const std::vector<study::SuiteConfig>& suites,
                              const std::vector<std::string>& config_files,
                              const study::StoreSnapshot& stored, const study::BuildInfo& build,
                              const std::string& only) {
  return provenance_of(suites, plan_part(suites, only), config_files, stored, build);
}

WrittenDataset write_dataset(const std::vector<study::SuiteConfig>& all_suites,
                             const std::vector<std::string>& config_files,
                             const study::StoreSnapshot& stored,
                             const std::filesystem::path& data_dir, bool computed_now,
                             const DatasetPart& part) {
  // First: configs that disagree write nothing.
  const auto options = study::shared_dataset_options(all_suites);
  // A partial dataset: the suites with only the sections named, so every file (and the
  // provenance's units and trials) holds those sections; the configs keep their hashes.
  std::vector<study::SuiteConfig> suites = all_suites;
  const auto& only_sections = part.sections;
  if (!only_sections.empty())
    for (auto& s : suites)
      std::erase_if(s.sections, [&](const study::Section& sec) {
        return std::find(only_sections.begin(), only_sections.end(), sec.id) == only_sections.end();
      });
  const auto planned = plan_suites(suites);
  // One kind of work: the other kinds' rows are left out (and never read: their units may be
  // still to run).
  const auto kind = [&](std::string_view k) { return part.only.empty() || part.only == k; };
  std::vector<CountsRow> counts;
  if (kind("counts")) counts = counts_of(planned, stored);
  // --only performance runs the sweep units its curves come from too (study::plan_units).
  std::vector<PerformanceRow> performance;
  if (kind("performance")) performance = performance_of(suites, planned, stored);
  AblationData ablation;
  if (kind("ablation")) ablation = collect_ablation(suites, stored.store());
  // The build that computed: this one when it computed anything now, else the one the previous
  // provenance.json names (so a cached rerun writes the same bytes).
  auto build = previous_build(data_dir / kProvenanceFile);
  if (computed_now || !build) build = study::this_build();
  auto provenance =
      provenance_of(suites, part.only.empty() ? planned : plan_part(suites, part.only),
                    config_files, stored, *build);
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
