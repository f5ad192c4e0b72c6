#include "study/store/stored_curves.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "study/config/unit.hpp"
#include "study/store/unit_result.hpp"

namespace vaup::study {

namespace fs = std::filesystem;

namespace {

bool same_curve(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (std::abs(a[k] - b[k]) > 1e-12) return false;
  return true;
}

// The entry's curves when `j` is its unit's result, else nullopt.
std::optional<std::vector<std::vector<float>>> curves_of(const nlohmann::json& j,
                                                         const CurveEntry& e) {
  const auto& s = e.source;
  if (!j.is_object() || j.value("format", "") != "vaup-unit/1") return {};
  const auto& u = j.value("unit", nlohmann::json::object());
  if (u.value("profile", "") != e.profile || j.value("trials", -1) != e.trials) return {};
  if (s.param && (u.value("param", "") != param_name(*s.param) || u.value("index", -2) != s.index))
    return {};
  if (!s.param && u.contains("param")) return {};
  if (!same_curve(j.value("mean", std::vector<double>{}), e.mean)) return {};
  std::vector<std::vector<float>> curves;
  for (const auto& c : j.at("curves")) curves.push_back(decode_curve(c.get<std::string>()));
  if (curves.size() != static_cast<std::size_t>(e.trials)) return {};
  for (const auto& c : curves)
    if (c.size() != e.mean.size()) return {};
  return curves;
}

}  // namespace

StoredCurves find_stored_curves(const fs::path& store_root, const CurveEntry& entry) {
  StoredCurves out;
  const fs::path dir = store_root / entry.source.directory();
  // File names as Unit::relative_path() builds them: "<stem>-<key>.json".
  const std::string prefix = entry.source.stem() + "-";
  std::vector<fs::path> candidates;
  std::error_code ec;
  for (const auto& f : fs::directory_iterator(dir, ec)) {
    const auto name = f.path().filename().string();
    if (f.is_regular_file() && name.rfind(prefix, 0) == 0 && f.path().extension() == ".json")
      candidates.push_back(f.path());
  }
  std::sort(candidates.begin(), candidates.end());
  // Results of the current engine first; an older file with the same mean curve is a fallback.
  std::optional<std::pair<fs::path, std::vector<std::vector<float>>>> older;
  for (const auto& path : candidates) {
    std::ifstream in(path);
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(in);
      auto curves = curves_of(j, entry);
      if (!curves) continue;
      if (j.value("engine", "") == kEngineVersion) {
        out.curves = std::move(*curves);
        out.file = path;
        return out;
      }
      if (!older) older.emplace(path, std::move(*curves));
    } catch (const std::exception&) {
      continue;  // a corrupt or foreign file is not this entry's unit
    }
  }
  if (older) {
    out.file = older->first;
    out.curves = std::move(older->second);
    return out;
  }
  out.problem = candidates.empty()
                    ? fmt::format("no unit file {}*.json in {}", prefix, dir.string())
                    : fmt::format(
                          "none of the {} unit files {}*.json in {} holds this entry's "
                          "{} trials and mean curve",
                          candidates.size(), prefix, dir.string(), entry.trials);
  return out;
}

}  // namespace vaup::study
