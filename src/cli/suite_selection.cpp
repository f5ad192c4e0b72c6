#include "cli/suite_selection.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <set>

#include "cli/usage_error.hpp"
#include "study/config/config_error.hpp"
#include "study/store/force_marker.hpp"

namespace vaup::cli {

std::vector<study::SuiteConfig> load_suite_files(const std::vector<paths::Input>& files,
                                                 const std::vector<std::string>& sets) {
  std::vector<study::ConfigOverride> overrides;
  try {
    overrides = study::parse_overrides(sets);
  } catch (const study::ConfigOverrideError& e) {
    throw UsageError(e.what());
  }
  const auto selected_id = [](const study::ConfigOverride& o) -> std::optional<std::string> {
    static const std::regex by_id(R"(^sections\[([^\]]*[^0-9\]][^\]]*)\].*)");
    std::smatch m;
    if (std::regex_match(o.key, m, by_id)) return m[1].str();
    return std::nullopt;
  };
  // An override that picks a section by id (`sections[5.2].envs=...`) applies to the config
  // that defines that section: ids are unique across the configs of one command.
  // The configs are read for their ids only when such an override is given with several.
  std::vector<std::set<std::string>> ids_of(files.size());
  const bool any_by_id =
      files.size() > 1 && std::any_of(overrides.begin(), overrides.end(),
                                      [&](const auto& o) { return selected_id(o).has_value(); });
  for (std::size_t i = 0; any_by_id && i < files.size(); ++i) {
    std::ifstream in(files[i].path);
    const auto doc = nlohmann::json::parse(in, nullptr, false);  // errors: load_suite names them
    if (doc.is_object() && doc.contains("sections") && doc["sections"].is_array())
      for (const auto& sec : doc["sections"])
        if (sec.is_object() && sec.contains("id") && sec["id"].is_string())
          ids_of[i].insert(sec["id"].get<std::string>());
  }
  if (files.size() > 1)
    for (const auto& o : overrides)
      if (const auto id = selected_id(o);
          id && std::none_of(ids_of.begin(), ids_of.end(),
                             [&](const std::set<std::string>& ids) { return ids.count(*id); }))
        throw UsageError(
            fmt::format("--set {}: no config given defines section '{}'", o.text(), *id));
  std::vector<study::SuiteConfig> suites;
  std::set<std::string> sections;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const auto& f = files[i];
    std::vector<study::ConfigOverride> mine;
    for (const auto& o : overrides) {
      const auto id = selected_id(o);
      if (files.size() == 1 || !id || ids_of[i].count(*id)) mine.push_back(o);
    }
    try {
      suites.push_back(study::load_suite(f.path, mine));
    } catch (const study::ConfigError& e) {
      throw UsageError(e.what());
    }
    for (const auto& s : suites.back().sections)
      if (!sections.insert(s.id).second)
        throw UsageError(
            fmt::format("{}: key 'sections': section '{}' is already defined by another config",
                        f.path.string(), s.id));
  }
  return suites;
}

study::DatasetOptions dataset_options(const std::vector<study::SuiteConfig>& suites) {
  try {
    return study::shared_dataset_options(suites);
  } catch (const study::ConfigError& e) {
    throw UsageError(e.what());
  }
}

std::vector<std::string> override_texts(const std::vector<study::SuiteConfig>& suites) {
  // Every suite's, in order, once each (an override of one section is only in its suite's).
  std::vector<std::string> out;
  for (const auto& s : suites)
    for (const auto& o : s.overrides)
      if (std::find(out.begin(), out.end(), o.text()) == out.end()) out.push_back(o.text());
  return out;
}

std::vector<std::string> config_labels(const std::vector<study::SuiteConfig>& suites) {
  std::vector<std::string> out;
  for (const auto& s : suites) out.push_back(s.file.string());
  return out;
}

void add_set_option(CLI::App* cmd, std::vector<std::string>& sets) {
  cmd->add_option("--set", sets,
                  "KEY=VALUE: override a config key by dotted path with a JSON value, e.g. "
                  "trials=10, defaults.gamma=0.9, 'sections[5.2].envs=[\"options\"]' "
                  "(repeatable; a bare word is a string)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
}

std::string force_selection(const std::vector<study::SuiteConfig>& suites, const std::string& only,
                            const std::string& section) {
  // The files read, made canonical: `./q.json`, `q.json` and its absolute path (and no --config
  // and the shipped thesis.json named) are one selection.
  std::vector<std::string> files;
  for (const auto& s : suites) {
    std::error_code ec;
    const auto canonical = std::filesystem::weakly_canonical(std::filesystem::absolute(s.file), ec);
    files.push_back((ec ? s.file : canonical).string());
  }
  return study::ForceMarker::selection_text(files, override_texts(suites), only, section);
}

Selection select_work(const study::SuitePlans& plans, const std::string& only,
                      const std::string& section) {
  Selection out;
  for (const auto& plan : study::select_part(
           plans, section.empty() ? std::vector<std::string>{} : std::vector{section}, only)) {
    out.units.insert(out.units.end(), plan.units.begin(), plan.units.end());
    out.tables.insert(out.tables.end(), plan.tables.begin(), plan.tables.end());
  }
  if (out.units.empty() && out.tables.empty() && !section.empty()) {
    // Name what is wrong: no section of that id, or one without work of the kind asked for.
    std::vector<std::string> ids;
    for (const auto& plan : plans)
      for (const auto& sec : plan.suite.sections) {
        if (sec.id != section) {
          ids.push_back(sec.id);
          continue;
        }
        std::vector<std::string> has;
        if (!sec.counts.empty()) has.push_back("counts");
        if (!sec.performance.empty()) has.push_back("performance");
        if (sec.ablation) has.push_back("ablation (Table " + *sec.ablation + ")");
        std::string kinds;
        for (const auto& h : has) kinds += (kinds.empty() ? "" : ", ") + h;
        throw UsageError(fmt::format("--section {}{}: the section has no {} work{}", section,
                                     only.empty() ? "" : " --only " + only,
                                     only.empty() ? "planned" : only,
                                     kinds.empty() ? "" : " (it has " + kinds + ")"));
      }
    std::string known;
    for (const auto& id : ids) known += (known.empty() ? "" : ", ") + id;
    throw UsageError(
        fmt::format("--section {}: no section of that id in the config(s) (they "
                    "define {})",
                    section, known.empty() ? "none" : known));
  }
  return out;
}

}  // namespace vaup::cli
