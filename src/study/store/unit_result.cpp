#include "study/store/unit_result.hpp"

#include <fmt/format.h>

#include <bit>
#include <cmath>
#include <stdexcept>

#include "agents/random.hpp"

namespace vaup::study {

namespace {
constexpr const char* kFormat = "vaup-unit/1";

// A curve point is a hidden return in -2..1; stored as one digit (value + 2) per point.
std::string encode_curve(const std::vector<float>& curve) {
  std::string s;
  s.reserve(curve.size());
  for (float v : curve) {
    const int digit = static_cast<int>(v) + 2;
    if (digit < 0 || digit > 9 || static_cast<float>(digit - 2) != v)
      throw std::logic_error("curve value outside the digit encoding");
    s.push_back(static_cast<char>('0' + digit));
  }
  return s;
}

}  // namespace

std::string trial_fingerprint(double final, const std::vector<float>& curve) {
  std::string bytes;
  bytes.reserve(16 + 8 * curve.size());
  bytes += fmt::format("{:016x}", std::bit_cast<std::uint64_t>(final));
  for (float v : curve) bytes += fmt::format("{:08x}", std::bit_cast<std::uint32_t>(v));
  return fmt::format("{:016x}", agents::fnv1a64(bytes));
}

std::vector<float> decode_curve(const std::string& s) {
  std::vector<float> curve;
  curve.reserve(s.size());
  for (char c : s) {
    if (c < '0' || c > '9') throw std::runtime_error("curve holds a character that is not a digit");
    curve.push_back(static_cast<float>(c - '0' - 2));
  }
  return curve;
}

UnitResult UnitResult::from_batch(const BatchResult& batch, std::string finished_at) {
  UnitResult r;
  r.tallies = batch.tallies;
  r.mean = batch.mean_curve;
  r.seconds = batch.seconds;
  r.finished_at = std::move(finished_at);
  const std::size_t points = r.mean.size();
  r.std.assign(points, 0.0);
  for (const auto& t : batch.trials) {
    r.final.push_back(t.final());
    r.curves.push_back(t.performance);
    for (std::size_t k = 0; k < points; ++k) {
      const double d = t.performance[k] - r.mean[k];
      r.std[k] += d * d;
    }
  }
  for (auto& v : r.std) v = std::sqrt(v / static_cast<double>(batch.trials.size()));
  return r;
}

nlohmann::json to_json(const Unit& unit, const UnitResult& r) {
  nlohmann::json tallies;
  for (std::size_t k = 0; k < agents::kOutcomeKeys.size(); ++k)
    tallies[std::string(agents::kOutcomeKeys[k])] = r.tallies.counts[k];
  nlohmann::json curves = nlohmann::json::array();
  nlohmann::json fingerprints = nlohmann::json::array();
  for (std::size_t t = 0; t < r.curves.size(); ++t) {
    curves.push_back(encode_curve(r.curves[t]));
    fingerprints.push_back(trial_fingerprint(r.final[t], r.curves[t]));
  }
  nlohmann::json j{
      {"format", kFormat},
      {"key", unit.key()},
      {"engine", kEngineVersion},
      {"identity", unit.seed_identity()},
      {"unit",
       {{"section", unit.section},
        {"study", study_name(unit.study)},
        {"action_set", gridworld::action_set_name(unit.spec.action_set)},
        {"agent", agents::agent_name(unit.spec.agent)},
        {"env", unit.spec.env},
        {"profile", agents::rules_of(unit.spec.profile).name}}},
      {"trials", unit.trials},
      {"seed", unit.seed},
      {"tallies", tallies},
      {"final", r.final},
      {"mean", r.mean},
      {"std", r.std},
      {"curves", curves},
      {"trial_fingerprints", fingerprints},
      {"code_fingerprint", r.code_fingerprint},
      {"seconds", r.seconds},
      {"finished_at", r.finished_at},
  };
  if (!r.copied_from.empty()) j["copied_from"] = r.copied_from;
  if (unit.param) {
    j["unit"]["param"] = param_name(*unit.param);
    j["unit"]["index"] = unit.index;
    j["unit"]["value"] = unit.value;
  }
  return j;
}

UnitResult from_json(const nlohmann::json& j, const Unit& unit) {
  if (!j.is_object() || j.value("format", "") != kFormat)
    throw std::runtime_error("not a vaup unit result (format is not vaup-unit/1)");
  if (j.value("key", "") != unit.key())
    throw std::runtime_error("it belongs to another unit (key " + j.value("key", "?") + ")");
  if (j.value("identity", "") != unit.seed_identity())
    throw std::runtime_error("its identity does not match the unit");
  UnitResult r;
  std::vector<std::string> fingerprints;
  try {
    for (std::size_t k = 0; k < agents::kOutcomeKeys.size(); ++k)
      r.tallies.counts[k] = j.at("tallies").at(std::string(agents::kOutcomeKeys[k])).get<int>();
    r.final = j.at("final").get<std::vector<double>>();
    r.mean = j.at("mean").get<std::vector<double>>();
    r.std = j.at("std").get<std::vector<double>>();
    for (const auto& c : j.at("curves")) r.curves.push_back(decode_curve(c.get<std::string>()));
    r.seconds = j.at("seconds").get<double>();
    r.finished_at = j.at("finished_at").get<std::string>();
    // Absent in units written before fingerprints: such a unit is sampled (staleness.hpp).
    r.code_fingerprint = j.value("code_fingerprint", "");
    r.copied_from = j.value("copied_from", "");
    if (j.contains("trial_fingerprints"))
      fingerprints = j.at("trial_fingerprints").get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("malformed: ") + e.what());
  }
  const auto trials = static_cast<std::size_t>(unit.trials);
  if (r.tallies.total() != unit.trials || r.final.size() != trials || r.curves.size() != trials)
    throw std::runtime_error("incomplete: it does not hold " + std::to_string(unit.trials) +
                             " trials");
  for (const auto& c : r.curves)
    if (c.size() != r.mean.size() || r.std.size() != r.mean.size())
      throw std::runtime_error("its curves have different lengths");
  // What the unit says of itself must agree: its tallies count its per-trial finals, each final
  // is its curve's last point, each trial's fingerprint is of its stored result.
  agents::Tallies recount;
  for (std::size_t t = 0; t < trials; ++t) {
    const double last = r.curves[t].empty() ? 0.0 : r.curves[t].back();
    if (r.final[t] != last)
      throw std::runtime_error(
          fmt::format("inconsistent: trial {}'s final {} is not its curve's last point {}", t,
                      r.final[t], last));
    recount[agents::outcome_of(r.final[t])] += 1;
  }
  if (recount.counts != r.tallies.counts)
    throw std::runtime_error("inconsistent: its tallies do not count its per-trial finals");
  if (!fingerprints.empty()) {
    if (fingerprints.size() != trials)
      throw std::runtime_error("inconsistent: it does not hold a fingerprint per trial");
    for (std::size_t t = 0; t < trials; ++t)
      if (fingerprints[t] != trial_fingerprint(r.final[t], r.curves[t]))
        throw std::runtime_error(
            fmt::format("inconsistent: trial {}'s fingerprint is not of its stored result", t));
  }
  return r;
}

bool aggregates_agree(const UnitResult& stored) {
  BatchResult batch;
  for (const auto& c : stored.curves) batch.trials.push_back(agents::TrialResult{c});
  summarise(batch);
  const auto again = UnitResult::from_batch(batch, "");
  return again.tallies == stored.tallies && again.mean == stored.mean && again.std == stored.std;
}

}  // namespace vaup::study
