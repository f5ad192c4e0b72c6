#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "study/ablation/ablation.hpp"
#include "study/config/suite_config.hpp"
#include "study/store/result_store.hpp"

namespace vaup::study::ablation {

// One ablation table of a suite section: the pipeline's unit for the Ablation study.
struct AblationUnit {
  std::string section;
  std::string table;  // "5.1", "5.2", "5.3"
  agents::Profile profile = agents::Profile::Thesis2022;
  std::uint64_t seed = 0;
  int seeds = 1;
  int episodes = 0;
  agents::RngKind rng = agents::RngKind::Vaup;  // the suite's "rng"

  std::string key() const;  // hash of everything above and the engine version
  std::filesystem::path relative_path() const;
  std::string label() const;
};

std::vector<AblationUnit> plan_ablation_units(const SuiteConfig& config,
                                              const std::optional<std::string>& section = {});

// The table as the dataset (ablation.json) and the store hold it: ids, marks, shares, each
// cell's actions and its last board as rows of level-art characters.
nlohmann::json table_json(const AblationTable& table, const std::string& section);

// Loads a stored table; nullopt when absent, `problem` set when the file is unusable, or stale:
// a table (or seed piece) whose code fingerprint (code_fingerprint.hpp) is not the binary's, or
// that has none, is recomputed whole, not sampled: the thesis's three tables take 15 s.
std::optional<nlohmann::json> load_ablation(const ResultStore& store, const AblationUnit& unit,
                                            std::string& problem);
void save_ablation(const ResultStore& store, const AblationUnit& unit, const AblationTable& table);
// Stores a table already in its JSON form (table_json's), e.g. one assembled from seed pieces.
void save_ablation(const ResultStore& store, const AblationUnit& unit,
                   const nlohmann::json& table_result);

}  // namespace vaup::study::ablation
