#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace vaup::study {

// One `--set key=value` of the command line: a config key by dotted path and its new value,
// applied to the config's JSON before it is validated, so a unit's identity changes exactly as
// editing the file would. The path's parts are object keys ("defaults.gamma"), array indices
// ("sections.0.envs" or "sections[0].envs") or a section id in brackets ("sections[5.2].envs",
// the element of the array whose "id" is that); the value is JSON ("10", "[\"options\"]",
// "true"), and a bare word that is not JSON is a string ("profile=paper-2023").
struct ConfigOverride {
  std::string key;  // the path as given
  nlohmann::json value;
  // "key=<value as compact JSON>": what provenance.json records; parse_override reads it back.
  std::string text() const;
  friend bool operator==(const ConfigOverride&, const ConfigOverride&) = default;
};

// Reads "key=value"; throws ConfigOverrideError naming the argument and the reason.
ConfigOverride parse_override(std::string_view arg);
std::vector<ConfigOverride> parse_overrides(const std::vector<std::string>& args);

class ConfigOverrideError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Sets each override's value in `doc`, in order (a later one wins). Missing objects on the way
// are created; an index must exist. Throws ConfigOverrideError ("--set K=V: 'sections' has 2
// elements, no [3]") when the path cannot be followed; whether the key is allowed there is the
// config reader's to say.
void apply_overrides(nlohmann::json& doc, const std::vector<ConfigOverride>& overrides);

}  // namespace vaup::study
