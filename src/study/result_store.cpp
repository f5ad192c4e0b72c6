#include "study/result_store.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

namespace vaup::study {

namespace fs = std::filesystem;

namespace {

std::string this_host() {
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0 || !*host) return "host";
  return host;
}

[[noreturn]] void fail(const std::string& what, const fs::path& path, int error) {
  throw std::runtime_error(
      fmt::format("cannot {} {}: {}", what, path.string(), std::strerror(error)));
}

bool all_digits(std::string_view s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string_view::npos;
}

struct Owner {
  std::string host;
  long pid = -1;  // -1: not a name vaup writes
};

// owner: "<host>.<pid>-<n>" (or "<host>.<pid>" from before writers were numbered).
Owner parse_owner(std::string_view owner) {
  const auto dot = owner.rfind('.');
  if (dot == std::string_view::npos) return {};
  std::string_view pid_text = owner.substr(dot + 1);
  if (const auto dash = pid_text.find('-'); dash != std::string_view::npos) {
    if (!all_digits(pid_text.substr(dash + 1))) return {};
    pid_text = pid_text.substr(0, dash);
  }
  long pid = 0;
  if (!all_digits(pid_text) ||
      std::from_chars(pid_text.data(), pid_text.data() + pid_text.size(), pid).ec != std::errc())
    return {};
  return {std::string(owner.substr(0, dot)), pid};
}

bool alive_here(const Owner& o) {
  return o.pid > 0 && o.host == this_host() &&
         (o.pid == ::getpid() || ::kill(static_cast<pid_t>(o.pid), 0) == 0 || errno == EPERM);
}

// A temporary whose writer is gone: its process is not alive on this host, or it was written on
// another host more than a day ago (a live writer renames its temporary within seconds).
bool owner_gone(const fs::path& tmp, std::string_view owner) {
  const auto o = parse_owner(owner);
  if (o.pid < 0) return true;
  if (o.host == this_host()) return !alive_here(o);
  std::error_code ec;
  const auto written = fs::last_write_time(tmp, ec);
  return !ec && fs::file_time_type::clock::now() - written > std::chrono::hours(24);
}

// The owner part of a temporary's name, or nullopt when the file is not a temporary.
std::optional<std::string_view> temporary_owner(const std::string& name) {
  static constexpr std::string_view mark = ".json.tmp.";
  const auto at = name.find(mark);
  if (at == std::string::npos) return std::nullopt;
  return std::string_view(name).substr(at + mark.size());
}

}  // namespace

std::string temporary_suffix() {
  static const std::string owner = ".tmp." + this_host() + "." + std::to_string(::getpid());
  static std::atomic<long> written{0};
  return owner + "-" + std::to_string(written.fetch_add(1));
}

void write_atomically(const fs::path& path, const std::string& text) {
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  if (ec) fail("create", path.parent_path(), ec.value());
  fs::path tmp = path;
  tmp += temporary_suffix();
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("write", tmp, errno);
  std::size_t done = 0;
  while (done < text.size()) {
    const auto n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : EIO;
      ::close(fd);
      ::unlink(tmp.c_str());
      fail("write", tmp, error);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(tmp.c_str());
    fail("write", tmp, error);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(tmp.c_str());
    fail("rename " + tmp.string() + " to", path, error);
  }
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

void ResultStore::restamp(const Unit& unit, std::string_view code_fingerprint) const {
  const fs::path path = path_of(unit);
  std::ifstream in(path);
  if (!in) fail("read", path, errno);
  auto j = nlohmann::json::parse(in);
  // The result as it is stored (so its bytes stay), with the fingerprints it lacked.
  const auto r = from_json(j, unit);
  nlohmann::json fingerprints = nlohmann::json::array();
  for (std::size_t t = 0; t < r.curves.size(); ++t)
    fingerprints.push_back(trial_fingerprint(r.final[t], r.curves[t]));
  j["trial_fingerprints"] = fingerprints;
  j["code_fingerprint"] = code_fingerprint;
  write_atomically(path, j.dump() + "\n");
}

std::vector<fs::path> ResultStore::strays(const std::set<fs::path>& known) const {
  std::vector<fs::path> out;
  if (!fs::exists(root_)) return out;
  for (const auto& entry : fs::recursive_directory_iterator(root_)) {
    if (!entry.is_regular_file()) continue;
    const auto rel = fs::relative(entry.path(), root_);
    // The store's own files (its lock, the staleness record) are not results.
    if (rel.parent_path().empty() && rel.filename().string().starts_with(".vaup-")) continue;
    if (!known.count(rel)) out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

int ResultStore::remove_temporaries() const {
  int removed = 0;
  if (!fs::exists(root_)) return 0;
  std::vector<fs::path> doomed;
  for (const auto& entry : fs::recursive_directory_iterator(root_)) {
    if (!entry.is_regular_file()) continue;
    const auto name = entry.path().filename().string();
    if (const auto owner = temporary_owner(name); owner && owner_gone(entry.path(), *owner))
      doomed.push_back(entry.path());
  }
  std::error_code ec;
  for (const auto& p : doomed) removed += fs::remove(p, ec) ? 1 : 0;
  return removed;
}

int ResultStore::remove_temporaries_of(const Unit& unit) const {
  const fs::path path = path_of(unit);
  const std::string prefix = path.filename().string() + ".tmp.";
  std::error_code ec;
  std::vector<fs::path> doomed;
  for (const auto& entry : fs::directory_iterator(path.parent_path(), ec)) {
    const auto name = entry.path().filename().string();
    // The unit is this shard's alone: a temporary of it is a leftover unless its writer is a
    // live process here (another shard given the same unit twice).
    if (name.starts_with(prefix) && !alive_here(parse_owner(*temporary_owner(name))))
      doomed.push_back(entry.path());
  }
  int removed = 0;
  for (const auto& p : doomed) removed += fs::remove(p, ec) ? 1 : 0;
  return removed;
}

}  // namespace vaup::study
