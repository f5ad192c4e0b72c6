#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "dataset/json_io.hpp"

namespace vaup::dataset {

// provenance.json: which configs made the dataset, the engine and the commit of the code that
// computed it, how many units and trials, their compute time and when the last one finished.
// All of it comes from the store, so a cached rerun writes the same bytes.
struct ConfigRef {
  std::string file;
  std::string name;
  std::string hash;  // FNV-1a of the config's bytes, 16 hex digits
  std::string profile;
  std::uint64_t seed = 0;
  // The `--set key=value` overrides applied on top of the file ("defaults.gamma=0.9", the value
  // as JSON); written only when there are any, so a run without them writes the same bytes.
  std::vector<std::string> overrides;
  friend bool operator==(const ConfigRef&, const ConfigRef&) = default;
};

struct Provenance {
  std::vector<ConfigRef> configs;
  std::string engine;
  std::string code_fingerprint;  // of the code that computed (or re-checked) every unit
  std::string git_commit;        // of the build that computed the units; "unknown" outside git
  int units = 0;
  long trials = 0;
  double compute_seconds = 0;
  std::string last_finished;  // ISO 8601, UTC; empty when nothing ran
  // The rest of that build (study/build_info.hpp): whether its tracked files differed from
  // git_commit, and its version. Absent from files written before they were recorded.
  bool git_dirty = false;
  std::string vaup_version;
  // A partial dataset's sections (`vaup run --section`): the dataset holds these sections of
  // the configs only. Empty, and absent from the file: every section, the whole suites.
  std::vector<std::string> sections;
  // A partial dataset's one kind of work (`vaup run --only`): "counts", "performance" or
  // "ablation". Empty, and absent from the file: every kind.
  std::string only;
  friend bool operator==(const Provenance&, const Provenance&) = default;
};

void to_json(Json& j, const ConfigRef& c);
void from_json(const OrderedJson& j, ConfigRef& c);
void to_json(Json& j, const Provenance& p);
void from_json(const OrderedJson& j, Provenance& p);

inline constexpr std::string_view kProvenanceFile = "provenance.json";

std::string provenance_json(const Provenance& p);

}  // namespace vaup::dataset
