#pragma once

// The options by which a command names its suite configs, its dataset and its unit store
// (--config, --data, --results and --set), added and resolved in one place for every command
// that has them (run, status, plan, gc, differences, slurm submit), so that each says and
// resolves them alike (paths.hpp's rules).
#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "cli/paths.hpp"
#include "study/config/suite_config.hpp"

namespace vaup::cli {

struct SuiteOptions {
  std::vector<std::string> configs;  // empty: the shipped default
  std::string data{paths::kData};
  std::string results;            // empty: paths::store's rule 4
  std::vector<std::string> sets;  // --set key=value

  // How the command adds them: its help for --config, one config or several, the name and help
  // of its store option (slurm submit's is --store), whether it takes --set.
  struct Spec {
    std::string config_help{};  // empty: "Suite config(s) (default: the shipped <fallback>)"
    std::string_view fallback = paths::kThesisConfig;
    bool one_config = false;
    std::string data_help = "The dataset directory (default report/data)";
    std::string results_name = "--results";
    std::string results_help = std::string(paths::kStoreHelp);
    bool sets = true;
  };

  // The config files named, or the shipped default (paths::inputs).
  std::vector<paths::Input> config_files() const;
  // Whether --config was given (not the default).
  bool configs_given() const { return !configs.empty(); }
  // The suites of config_files() with --set applied (load_suite_files).
  std::vector<study::SuiteConfig> suites() const;
  // The store (paths::store: checked to be usable).
  std::filesystem::path store() const;
  // The option that placed the store, with its value, for errors: "--data D" or "--results R".
  std::string store_option() const;

  std::string_view fallback = paths::kThesisConfig;
  std::string results_name = "--results";
};

// Adds --config, --data, the store option and --set (in that order) to `cmd`, into `o`.
void add_suite_options(CLI::App* cmd, SuiteOptions& o, const SuiteOptions::Spec& spec = {});

}  // namespace vaup::cli
