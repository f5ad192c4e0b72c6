#include "study/force_marker.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>

#include <chrono>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "agents/random.hpp"

namespace vaup::study {

namespace fs = std::filesystem;

namespace {

std::string iso_utc(std::time_t t) {
  std::tm tm{};
  gmtime_r(&t, &tm);
  return fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", tm);
}

}  // namespace

ForceMarker::ForceMarker(const ResultStore& store, const std::string& selection)
    : path_(store.root() / fmt::format(".vaup-force-{:016x}", agents::fnv1a64(selection))) {
  std::ifstream in(path_);
  if (in) {
    try {
      const auto j = nlohmann::json::parse(in);
      if (j.value("selection", "") == selection) since_ = j.at("since").get<std::string>();
      resumed_ = !since_.empty();
    } catch (const std::exception&) {
      // Unreadable: a new forced run starts (it recomputes everything, as without a marker).
    }
  }
  if (!since_.empty()) return;
  since_ = iso_utc(std::time(nullptr));
  write_atomically(path_,
                   nlohmann::json{{"since", since_}, {"selection", selection}}.dump() + "\n");
}

bool ForceMarker::redone(const fs::path& file) const {
  std::error_code ec;
  const auto when = fs::last_write_time(file, ec);
  if (ec) return false;
  return iso_utc(std::chrono::system_clock::to_time_t(std::chrono::file_clock::to_sys(when))) >
         since_;
}

void ForceMarker::complete() const {
  std::error_code ignored;
  fs::remove(path_, ignored);
}

}  // namespace vaup::study
