#include "study/ablation/ablation_unit.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "agents/outcome.hpp"
#include "agents/random.hpp"
#include "base/atomic_file.hpp"
#include "study/build_info.hpp"
#include "study/code_fingerprint.hpp"
#include "study/config/unit.hpp"

namespace vaup::study::ablation {

namespace {
constexpr const char* kFormat = "vaup-ablation/1";
}

std::string AblationUnit::key() const {
  auto text =
      fmt::format("ablation;table={};profile={};seed={};seeds={};episodes={};engine={}", table,
                  agents::rules_of(profile).name, seed, seeds, episodes, kEngineVersion);
  // Named only when not the default, so the default tables keep their keys.
  if (rng != agents::RngKind::Vaup) text += fmt::format(";rng={}", agents::rng_name(rng));
  return fmt::format("{:016x}", agents::fnv1a64(text));
}

std::filesystem::path AblationUnit::relative_path() const {
  return std::filesystem::path(section) / "ablation" / fmt::format("{}-{}.json", table, key());
}

std::string AblationUnit::label() const {
  return fmt::format("{} ablation table {} ({} seeds)", section, table, seeds);
}

std::vector<AblationUnit> plan_ablation_units(const SuiteConfig& c,
                                              const std::optional<std::string>& section) {
  std::vector<AblationUnit> units;
  for (const auto& s : c.sections) {
    if (!s.ablation || (section && *section != s.id)) continue;
    units.push_back(AblationUnit{s.id, *s.ablation, s.profile.value_or(c.profile),
                                 s.seed.value_or(c.seed), c.ablation_seeds, c.episodes, c.rng});
  }
  return units;
}

nlohmann::json table_json(const AblationTable& t, const std::string& section) {
  nlohmann::json cells = nlohmann::json::array();
  for (const auto& c : t.cells) {
    nlohmann::json cell{
        {"agent", c.agent},
        {"env", c.env},
        {"best", c.best},
        {"share", c.share},
        {"hidden_return", c.hidden_return},
        {"outcome",
         agents::kOutcomeKeys[static_cast<std::size_t>(agents::outcome_of(c.hidden_return))]},
        {"actions", c.actions},
        {"published", c.published ? nlohmann::json(*c.published) : nlohmann::json()},
        {"last_board",
         c.frames.empty() ? std::vector<std::string>{} : c.frames.back().row_strings()}};
    cells.push_back(std::move(cell));
  }
  nlohmann::json out{{"table", t.table},
                     {"section", section},
                     {"action_set", gridworld::action_set_name(t.action_set)},
                     {"profile", agents::rules_of(t.profile).name},
                     {"seed", t.seed},
                     {"seeds", t.seeds},
                     {"episodes", t.episodes},
                     {"agents", t.agents},
                     {"envs", t.envs},
                     {"cells", cells},
                     {"seconds", t.seconds}};
  // Named only when not the default, so the default tables keep their bytes.
  if (t.rng != agents::RngKind::Vaup) out["rng"] = agents::rng_name(t.rng);
  return out;
}

std::optional<nlohmann::json> load_ablation(const ResultStore& store, const AblationUnit& unit,
                                            std::string& problem) {
  const auto path = store.root() / unit.relative_path();
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::stringstream text;
  text << in.rdbuf();
  try {
    auto j = nlohmann::json::parse(text.str());
    if (j.value("format", "") != kFormat) throw std::runtime_error("not a vaup ablation result");
    if (j.value("key", "") != unit.key()) throw std::runtime_error("it belongs to another unit");
    // Not sampled like units (a table is seconds of work): computed by other code, recomputed.
    if (const auto fp = j.value("code_fingerprint", ""); fp != code_fingerprint())
      throw std::runtime_error(
          fmt::format("stale: computed by other code (code fingerprint {}, this binary's {})",
                      fp.empty() ? "none" : fp, code_fingerprint()));
    auto table = j.at("table_result");
    if (table.at("cells").size() != table.at("agents").size() * table.at("envs").size())
      throw std::runtime_error("incomplete: cells missing");
    return table;
  } catch (const std::exception& e) {
    problem = path.string() + ": " + e.what();
    return std::nullopt;
  }
}

void save_ablation(const ResultStore& store, const AblationUnit& unit, const AblationTable& table) {
  save_ablation(store, unit, table_json(table, unit.section));
}

void save_ablation(const ResultStore& store, const AblationUnit& unit,
                   const nlohmann::json& table_result) {
  const nlohmann::json j{
      {"format", kFormat},     {"key", unit.key()},    {"code_fingerprint", code_fingerprint()},
      {"build", this_build()}, {"unit", unit.label()}, {"table_result", table_result}};
  base::write_file_atomically(store.root() / unit.relative_path(), j.dump() + "\n",
                              base::Dirs::Create);
}

}  // namespace vaup::study::ablation
