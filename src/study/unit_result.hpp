#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "agents/outcome.hpp"
#include "study/trial_batch.hpp"
#include "study/unit.hpp"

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

  static UnitResult from_batch(const BatchResult& batch, std::string finished_at);
};

// A stored curve, one digit (hidden return + 2) per evaluation point, back as hidden returns.
// Throws std::runtime_error for a character that is not a digit.
std::vector<float> decode_curve(const std::string& digits);

nlohmann::json to_json(const Unit& unit, const UnitResult& result);
// Throws std::runtime_error naming what is wrong when the JSON is not this unit's result.
UnitResult from_json(const nlohmann::json& j, const Unit& unit);

}  // namespace vaup::study
