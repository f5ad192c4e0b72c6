#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "agents/train_spec.hpp"
#include "base/id_table.hpp"
#include "study/config/suite_config.hpp"

namespace vaup::study {

// Bumped whenever a change alters what a unit computes; part of every unit's key, so results of
// an older engine are recomputed rather than mixed in.
inline constexpr std::string_view kEngineVersion = "vaup-engine-1";

enum class StudyKind { Counts, Performance };
inline constexpr IdTable<IdName<StudyKind>, 2> kStudyKinds{
    "study", {{{StudyKind::Counts, "counts"}, {StudyKind::Performance, "performance"}}}};
static_assert(kStudyKinds.in_enum_order());
constexpr const auto& id_table(StudyKind) {
  return kStudyKinds;
}
constexpr std::string_view study_name(StudyKind k) {
  return kStudyKinds.name(k);
}

// What names a unit in a store and in the dataset: section, study, action set, agent, level and
// setting. The store path and the label are both built from it, so a dataset entry that names
// its unit (performance.json's "source", the label) leads to the unit's files without a second
// reading of display text.
struct UnitAddress {
  std::string section;
  StudyKind study = StudyKind::Counts;
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  agents::AgentId agent = agents::AgentId::MfAup;
  std::string env;
  std::optional<SweepParam> param;  // counts units only
  int index = -1;                   // position in the sweep

  // section/study/action set/agent/level: the unit's directory in a store.
  std::filesystem::path directory() const;
  // The file name's start: "lambda-05" or "defaults"; the key and ".json" follow.
  std::string stem() const;
  // The unit's file in a store, given its key: directory()/<stem>-<key>.json.
  std::filesystem::path file(std::string_view key) const;
  // "5.2 counts noop mf-aup options lambda[5]=0.6662" (the value with 4 significant digits).
  std::string label(double value) const;
  friend bool operator==(const UnitAddress&, const UnitAddress&) = default;
};

// The address a label names; nullopt when `label` is not one (Unit::label's format).
std::optional<UnitAddress> address_of_label(std::string_view label);

// One (section, study, action set, agent, level, setting) with all its trials: the unit of work,
// of caching and of resumption.
struct Unit {
  std::string section;
  StudyKind study = StudyKind::Counts;
  agents::TrainSpec spec;
  std::optional<SweepParam> param;  // counts units only
  int index = -1;                   // position in the sweep
  double value = 0;                 // the swept value
  int trials = 0;
  std::uint64_t seed = 0;  // the suite's master seed
  agents::RngKind rng = agents::RngKind::Vaup;
  StreamMode streams = StreamMode::Independent;  // with rng == Reference
  int pool_workers = 0;                          // with streams == ForkedPool

  // What the trials' streams derive from: the spec plus which sweep the unit belongs to, so
  // the default setting of two sweeps is sampled twice, independently, as in the thesis.
  std::string seed_identity() const;
  // rng == Reference, independent streams: the unit's np.random.seed / random.seed value.
  std::uint32_t reference_seed() const;
  // Hash of everything the results depend on (16 hex digits), but for a forked pool's tasks
  // (has_twins).
  std::string key() const;
  // Whether every unit of this key computes the same trials, whatever its section: true but for
  // a forked pool's task (--rng reference, forked-pool streams), whose streams continue its
  // chain's and whose pool's Python seed derives from the section (forked_pool.hpp).
  bool has_twins() const {
    return !(rng == agents::RngKind::Reference && streams == StreamMode::ForkedPool);
  }
  // Where its results live inside a store; the key is part of the file name.
  std::filesystem::path relative_path() const;
  UnitAddress address() const;
  // A short human label, e.g. "5.2 counts noop mf-aup options lambda[5]=0.6662".
  std::string label() const;
};

struct UnitFilter {
  std::optional<StudyKind> only;
  std::optional<std::string> section;
};

// The units of a suite in a fixed order (sections, agents, levels, parameters, settings).
std::vector<Unit> plan_units(const SuiteConfig& config, const UnitFilter& filter = {});

// For each counts agent the unit whose trials give its performance curves: the lambda sweep's
// unit at the default lambda (as the reference does), or a performance unit at the defaults.
const Unit* performance_source(const std::vector<Unit>& units, const std::string& section,
                               gridworld::ActionSet set, agents::AgentId agent,
                               const std::string& env, const SuiteConfig& config);

}  // namespace vaup::study
