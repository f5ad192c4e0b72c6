#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "agents/outcome.hpp"
#include "study/config/unit.hpp"
#include "study/trials/trial_batch.hpp"

namespace vaup::study {

// Everything a unit's trials produced, as stored: nothing of a trial is dropped (each trial's
// whole evaluation curve is kept, one digit per point).
struct UnitResult {
  agents::Tallies tallies;
  std::vector<double> final;  // per trial: hidden return of the last evaluation
  std::vector<double> mean;   // per evaluation point: mean over trials
  std::vector<double> std;    // per evaluation point: population std over trials (np.std)
  std::vector<std::vector<float>> curves;  // per trial, per evaluation point
  double seconds = 0;
  std::string finished_at;  // UTC, ISO 8601
  // The code fingerprint (code_fingerprint.hpp) of the binary that computed the unit or last
  // re-checked it by a sample; empty for a unit written before fingerprints were recorded.
  std::string code_fingerprint;
  // The twin (ResultStore::Twin) whose trials these are, its file relative to the store; empty
  // when the unit was computed itself. A copy's seconds are its twin's, not spent again.
  std::string copied_from;

  static UnitResult from_batch(const BatchResult& batch, std::string finished_at);
};

// The full-precision fingerprint of one trial's result (16 hex digits): a hash of the exact
// bits of its final and of every point of its curve. Two trials with equal fingerprints stored
// the same; the unit file keeps one per trial ("trial_fingerprints").
std::string trial_fingerprint(double final, const std::vector<float>& curve);

// A stored curve, one digit (hidden return + 2) per evaluation point, back as hidden returns.
// Throws std::runtime_error for a character that is not a digit.
std::vector<float> decode_curve(const std::string& digits);

nlohmann::json to_json(const Unit& unit, const UnitResult& result);
// Throws std::runtime_error naming what is wrong when the JSON is not this unit's result, or
// when it contradicts itself ("inconsistent: ..."): tallies that do not sum to the trials or do
// not count the per-trial finals, a final that is not its curve's last point, a trial
// fingerprint that does not match the trial's stored result.
UnitResult from_json(const nlohmann::json& j, const Unit& unit);

// Whether the stored tallies, mean and std are, bit for bit, what the current code makes of the
// stored trials (what loading a unit of this code and sampling one of other code check,
// result_store.cpp and staleness.hpp).
bool aggregates_agree(const UnitResult& stored);

}  // namespace vaup::study
