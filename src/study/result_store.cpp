#include "study/result_store.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace vaup::study {

namespace fs = std::filesystem;

void write_atomically(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  static const std::string suffix = [] {
    char host[256] = {};
    if (::gethostname(host, sizeof host - 1) != 0 || !*host)
      std::snprintf(host, sizeof host, "host");
    return ".tmp." + std::string(host) + "." + std::to_string(::getpid());
  }();
  fs::path tmp = path;
  tmp += suffix;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
}

ResultStore::Loaded ResultStore::load(const Unit& unit) const {
  const fs::path path = path_of(unit);
  std::ifstream in(path);
  if (!in) return {};
  std::stringstream text;
  text << in.rdbuf();
  try {
    return {from_json(nlohmann::json::parse(text.str()), unit), ""};
  } catch (const nlohmann::json::parse_error&) {
    return {std::nullopt, path.string() + ": corrupt (not valid JSON)"};
  } catch (const std::exception& e) {
    return {std::nullopt, path.string() + ": " + e.what()};
  }
}

void ResultStore::save(const Unit& unit, const UnitResult& result) const {
  write_atomically(path_of(unit), to_json(unit, result).dump() + "\n");
}

std::vector<fs::path> ResultStore::strays(const std::set<fs::path>& known) const {
  std::vector<fs::path> out;
  if (!fs::exists(root_)) return out;
  for (const auto& entry : fs::recursive_directory_iterator(root_))
    if (entry.is_regular_file() && !known.count(fs::relative(entry.path(), root_)))
      out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

int ResultStore::remove_temporaries() const {
  int removed = 0;
  if (!fs::exists(root_)) return 0;
  std::vector<fs::path> doomed;
  for (const auto& entry : fs::recursive_directory_iterator(root_))
    if (entry.is_regular_file() &&
        entry.path().filename().string().find(".json.tmp.") != std::string::npos)
      doomed.push_back(entry.path());
  for (const auto& p : doomed) removed += fs::remove(p) ? 1 : 0;
  return removed;
}

int ResultStore::remove_temporaries_of(const Unit& unit) const {
  const fs::path path = path_of(unit);
  const std::string prefix = path.filename().string() + ".tmp.";
  std::error_code ec;
  std::vector<fs::path> doomed;
  for (const auto& entry : fs::directory_iterator(path.parent_path(), ec))
    if (entry.path().filename().string().starts_with(prefix)) doomed.push_back(entry.path());
  int removed = 0;
  for (const auto& p : doomed) removed += fs::remove(p, ec) ? 1 : 0;
  return removed;
}

}  // namespace vaup::study
