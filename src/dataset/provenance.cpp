#include "dataset/provenance.hpp"

#include "dataset/format.hpp"
#include "dataset/ids.hpp"

namespace vaup::dataset {

void to_json(Json& j, const ConfigRef& c) {
  j = Json{{"file", c.file},
           {"name", c.name},
           {"hash", c.hash},
           {"profile", c.profile},
           {"seed", c.seed}};
  if (!c.overrides.empty()) j["overrides"] = c.overrides;
}

void from_json(const OrderedJson& j, ConfigRef& c) {
  field(j, "file", c.file);
  field(j, "name", c.name);
  field(j, "hash", c.hash);
  read_profile(j, "profile", c.profile);
  field(j, "seed", c.seed);
  optional_field(j, "overrides", c.overrides);
}

void to_json(Json& j, const Provenance& p) {
  j = Json{{"format", kDatasetFormat},
           {"configs", p.configs},
           {"engine", p.engine},
           {"code_fingerprint", p.code_fingerprint},
           {"git_commit", p.git_commit},
           {"git_dirty", p.git_dirty},
           {"vaup_version", p.vaup_version},
           {"units", p.units},
           {"trials", p.trials},
           {"compute_seconds", p.compute_seconds},
           {"last_finished", p.last_finished}};
  // Only a partial dataset has the key, so a whole one's bytes are as they always were.
  if (!p.sections.empty()) j["sections"] = p.sections;
  if (!p.only.empty()) j["only"] = p.only;
}

void from_json(const OrderedJson& j, Provenance& p) {
  read_format(j);
  field(j, "configs", p.configs);
  field(j, "engine", p.engine);
  field(j, "code_fingerprint", p.code_fingerprint);
  field(j, "git_commit", p.git_commit);
  optional_field(j, "git_dirty", p.git_dirty);
  optional_field(j, "vaup_version", p.vaup_version);
  field(j, "units", p.units);
  field(j, "trials", p.trials);
  field(j, "compute_seconds", p.compute_seconds);
  field(j, "last_finished", p.last_finished);
  optional_field(j, "sections", p.sections);
  optional_field(j, "only", p.only);
}

std::string provenance_json(const Provenance& p) {
  return dump(Json(p));
}

}  // namespace vaup::dataset
