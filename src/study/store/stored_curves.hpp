#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "study/config/unit.hpp"

namespace vaup::study {

// The per-trial evaluation curves behind one entry of the dataset's performance.json, read back
// from the unit store: the dataset keeps only their mean, std and final points, the store keeps
// every trial. An entry names its unit by its address, which gives the unit's directory and file
// stem in the store exactly as Unit::relative_path() builds them. A file there is taken only
// when its profile, setting and trial count are the entry's and its mean curve is the entry's,
// so a stale file of an older config or engine is never used.
struct CurveEntry {
  UnitAddress source;
  std::string profile;
  int trials = 0;
  std::vector<double> mean;
};

struct StoredCurves {
  std::vector<std::vector<float>> curves;  // per trial, per evaluation point; empty: not found
  std::filesystem::path file;              // the unit file they came from
  std::string problem;                     // why none were found
};

StoredCurves find_stored_curves(const std::filesystem::path& store_root, const CurveEntry& entry);

}  // namespace vaup::study
