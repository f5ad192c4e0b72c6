#include "study/store/force_marker.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>

#include <chrono>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>

#include "base/atomic_file.hpp"

namespace vaup::study {

namespace fs = std::filesystem;

namespace {

std::string iso_utc(std::int64_t ns) {
  std::time_t t = static_cast<std::time_t>(ns / 1'000'000'000);
  if (ns < 0 && ns % 1'000'000'000 != 0) --t;
  std::tm tm{};
  gmtime_r(&t, &tm);
  return fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", tm);
}

std::int64_t ns_since_epoch(std::chrono::system_clock::time_point t) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count();
}

}  // namespace

std::string ForceMarker::selection_text(const std::vector<std::string>& configs,
                                        const std::vector<std::string>& overrides,
                                        const std::string& only, const std::string& section) {
  std::string out;
  for (const auto& c : configs) out += "config=" + c + ";";
  for (const auto& o : overrides) out += "set=" + o + ";";
  return out + "only=" + only + ";section=" + section;
}

std::optional<ForceMarker> ForceMarker::read(const ResultStore& store) {
  ForceMarker m;
  m.path_ = file_of(store.root());
  std::ifstream in(m.path_);
  if (!in) return std::nullopt;
  try {
    const auto j = nlohmann::json::parse(in);
    m.selection_ = j.at("selection").get<std::string>();
    m.since_ns_ = j.at("since_ns").get<std::int64_t>();
    m.since_ = iso_utc(m.since_ns_);
  } catch (const std::exception&) {
    return std::nullopt;  // unreadable (or of an older vaup): as if there were none
  }
  m.resumed_ = true;
  return m;
}

ForceMarker ForceMarker::begin(const ResultStore& store, const std::string& selection) {
  auto found = read(store);
  if (found && found->selection_ == selection) return *found;
  ForceMarker m;
  m.path_ = file_of(store.root());
  m.selection_ = selection;
  if (found) m.replaced_ = found->selection_;
  m.since_ns_ = ns_since_epoch(std::chrono::system_clock::now());
  m.since_ = iso_utc(m.since_ns_);
  base::write_file_atomically(
      m.path_,
      nlohmann::json{{"selection", selection}, {"since", m.since_}, {"since_ns", m.since_ns_}}
              .dump() +
          "\n",
      base::Dirs::Create);
  // Markers of older vaups, one per selection (.vaup-force-<hash>), would never be read again.
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(store.root(), ec))
    if (e.path().filename().string().starts_with(".vaup-force-") &&
        e.path().filename().string().size() == 12 + 16) {
      std::error_code ignored;
      fs::remove(e.path(), ignored);
    }
  return m;
}

bool ForceMarker::redone(const fs::path& file, const std::string& finished_at) const {
  if (!finished_at.empty() && finished_at < since_) return false;
  std::error_code ec;
  const auto when = fs::last_write_time(file, ec);
  if (ec) return false;
  return ns_since_epoch(std::chrono::time_point_cast<std::chrono::system_clock::duration>(
             std::chrono::file_clock::to_sys(when))) > since_ns_;
}

void ForceMarker::complete() const {
  std::error_code ignored;
  fs::remove(path_, ignored);
}

}  // namespace vaup::study
