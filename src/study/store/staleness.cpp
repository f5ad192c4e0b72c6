#include "study/store/staleness.hpp"

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "base/atomic_file.hpp"
#include "study/trials/trial_batch.hpp"

namespace vaup::study {

namespace {
constexpr const char* kFormat = "vaup-stale/1";

std::filesystem::path record_path(const ResultStore& store) {
  return store.root() / ".vaup-stale.json";
}
}  // namespace

std::string stale_kind(const Unit& unit) {
  return fmt::format("{} {}", study_name(unit.study), agents::agent_name(unit.spec.agent));
}

StaleRecord load_stale_record(const ResultStore& store) {
  StaleRecord r;
  std::ifstream in(record_path(store));
  if (!in) return r;
  try {
    const auto j = nlohmann::json::parse(in);
    if (j.value("format", "") != kFormat) return {};
    r.code_fingerprint = j.at("code_fingerprint").get<std::string>();
    r.kinds = j.at("kinds").get<std::map<std::string, std::string>>();
  } catch (const std::exception&) {
    return {};  // a record is only a shortcut: without it the kinds are sampled again
  }
  return r;
}

void save_stale_record(const ResultStore& store, const StaleRecord& record) {
  const nlohmann::json j{
      {"format", kFormat}, {"code_fingerprint", record.code_fingerprint}, {"kinds", record.kinds}};
  base::write_file_atomically(record_path(store), j.dump(1) + "\n", base::Dirs::Create);
}

Freshness freshness_of(const Unit& unit, const UnitResult& result,
                       std::string_view code_fingerprint, const StaleRecord& record) {
  if (result.code_fingerprint == code_fingerprint) return Freshness::Current;
  if (record.code_fingerprint == code_fingerprint && record.kinds.count(stale_kind(unit)))
    return Freshness::FoundStale;
  return result.code_fingerprint.empty() ? Freshness::Unstamped : Freshness::Differs;
}

bool sample_agrees(const Unit& unit, const UnitResult& stored, const agents::TrialResult& sample,
                   std::string& why) {
  if (stored.final.empty()) {
    why = fmt::format("{} holds no trial", unit.label());
    return false;
  }
  const auto now = trial_fingerprint(sample.final(), sample.performance);
  const auto then = trial_fingerprint(stored.final[0], stored.curves[0]);
  if (now != then) {
    why = fmt::format("trial 0 of {} gives {} (final {}), stored {} (final {})", unit.label(), now,
                      sample.final(), then, stored.final[0]);
    return false;
  }
  if (!aggregates_agree(stored)) {
    why = fmt::format("the tallies, mean or std of {} made from its stored trials differ",
                      unit.label());
    return false;
  }
  return true;
}

}  // namespace vaup::study
