#include "cli/paths.hpp"

#include <fmt/format.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <system_error>
#include <utility>

#include "cli/usage_error.hpp"
#include "study/store/store_lock.hpp"

// Set by src/cli/CMakeLists.txt for this file alone: the source tree, the directory the build
// tree's binary lands in, and the share directory relative to an installed binary.
#ifndef VAUP_SOURCE_DIR
#error "VAUP_SOURCE_DIR must be defined by the build"
#endif

namespace vaup::cli::paths {

namespace fs = std::filesystem;

namespace {

bool same_directory(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return fs::equivalent(a, b, ec);
}

fs::path find_share_dir() {
  std::error_code ec;
  const fs::path exe = fs::canonical("/proc/self/exe", ec);
  if (ec) throw CommandExit(1, "cannot find the vaup binary (/proc/self/exe): " + ec.message());
  const fs::path installed = (exe.parent_path() / VAUP_SHARE_FROM_BIN).lexically_normal();
  if (fs::is_directory(installed, ec)) return installed;
  if (same_directory(exe.parent_path(), VAUP_BUILD_BIN_DIR)) {
    if (fs::is_directory(VAUP_SOURCE_DIR, ec)) return VAUP_SOURCE_DIR;
    throw CommandExit(
        1, fmt::format("cannot find vaup's shared files: the source tree {} of this "
                       "build: {}",
                       VAUP_SOURCE_DIR,
                       std::make_error_code(std::errc::no_such_file_or_directory).message()));
  }
  throw CommandExit(1, fmt::format("cannot find vaup's shared files: {} is neither installed "
                                   "(no {}) nor the binary of a build tree ({})",
                                   exe.string(), installed.string(), VAUP_BUILD_BIN_DIR));
}

}  // namespace

const fs::path& share_dir() {
  static const fs::path dir = find_share_dir();
  return dir;
}

Input input(const std::string& given, std::string_view fallback) {
  if (given.empty()) return {std::string(fallback), share_dir() / fallback};
  return {given, named_input(given)};
}

std::vector<Input> inputs(const std::vector<std::string>& given, std::string_view fallback) {
  if (given.empty()) return {input("", fallback)};
  std::vector<Input> out;
  for (const auto& g : given) out.push_back(input(g, fallback));
  return out;
}

fs::path named_input(const fs::path& named) {
  std::error_code ec;
  if (named.empty() || named.is_absolute() || fs::exists(named, ec)) return named;
  // Only then is the share directory needed: a missing one leaves the path as given, whose
  // error names it.
  try {
    const fs::path shipped = share_dir() / named;
    if (fs::exists(shipped, ec)) return shipped;
  } catch (const CommandExit&) {
  }
  return named;
}

namespace {

// An environment variable's value, empty when it is not set.
std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

// The store's root for no --results: $VAUP_STORE, else the user's cache directory. A relative
// XDG_CACHE_HOME is ignored, as the XDG base directory specification asks.
std::pair<fs::path, Store::Source> shared_root() {
  if (const auto v = env("VAUP_STORE"); !v.empty()) return {v, Store::Source::Environment};
  if (const auto xdg = env("XDG_CACHE_HOME"); !xdg.empty() && fs::path(xdg).is_absolute())
    return {fs::path(xdg) / "vaup" / "units", Store::Source::Shared};
  if (const auto home = env("HOME"); !home.empty())
    return {fs::path(home) / ".cache" / "vaup" / "units", Store::Source::Shared};
  throw UsageError(
      "no unit store: name one with --results DIR or VAUP_STORE=DIR (neither XDG_CACHE_HOME "
      "nor HOME is set, so there is no user cache for the shared store)");
}

// Whether `dir` is a store some vaup run has used: its lock file is there.
bool used_store(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(study::StoreLock::file_of(dir), ec);
}

}  // namespace

fs::path shared_store() {
  return shared_root().first;
}

Store locate_store(const std::string& results, const std::string& data,
                   std::string_view results_option) {
  Store s;
  if (!results.empty()) {
    s = {results, Store::Source::Option, fmt::format("{} {}", results_option, results)};
  } else if (const fs::path beside = fs::path(data) / "units"; used_store(beside)) {
    s = {beside, Store::Source::BesideData, "--data " + data};
  } else {
    auto [root, source] = shared_root();
    s = {root, source,
         source == Store::Source::Environment ? "VAUP_STORE" : std::string("the shared store")};
  }
  std::error_code ec;
  const auto st = fs::status(s.root, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw UsageError(fmt::format("{}: the store {} cannot be used: {}", s.placed_by,
                                 s.root.string(), ec.message()));
  if (!ec && !fs::is_directory(st))
    throw UsageError(fmt::format("{}: the store {} cannot be used: {}", s.placed_by,
                                 s.root.string(),
                                 std::make_error_code(std::errc::not_a_directory).message()));
  return s;
}

fs::path store(const std::string& results, const std::string& data,
               std::string_view results_option) {
  return locate_store(results, data, results_option).root;
}

void check_writable_dir(const fs::path& dir, const std::string& option) {
  const auto fail = [&](const std::string& why) {
    throw UsageError(fmt::format("{}: cannot write in {}: {}", option, dir.string(), why));
  };
  // The nearest ancestor that is there: what creating `dir` needs to be a writable directory.
  fs::path at = dir.empty() ? fs::path(".") : dir;
  std::error_code ec;
  for (;;) {
    const auto st = fs::status(at, ec);
    if (!ec) {
      if (!fs::is_directory(st))
        fail(std::make_error_code(std::errc::not_a_directory).message() + " (" + at.string() +
             " is not a directory)");
      break;
    }
    if (ec != std::errc::no_such_file_or_directory) fail(ec.message());
    at = at.has_relative_path() && at.has_parent_path() && at.parent_path() != at ? at.parent_path()
                                                                                  : fs::path(".");
  }
  // A name of its own (mkostemp's), so a probe left by a killed process, whose pid may come
  // round again, is never in the way; removed at once.
  std::string probe = (at / ".vaup-write-check-XXXXXX").string();
  const int fd = ::mkostemp(probe.data(), O_CLOEXEC);
  if (fd < 0) {
    const std::string why = std::strerror(errno);
    fail(at == dir ? why : fmt::format("cannot create it in {}: {}", at.string(), why));
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

void check_writable_file(const fs::path& file, const std::string& option) {
  std::error_code ec;
  if (fs::is_directory(file, ec))
    throw UsageError(fmt::format("{}: cannot write {}: {}", option, file.string(),
                                 std::make_error_code(std::errc::is_a_directory).message()));
  check_writable_dir(file.has_parent_path() ? file.parent_path() : fs::path("."), option);
}

std::string shipped_default(std::string_view relative) {
  return fmt::format("(default: the shipped {})", relative);
}

}  // namespace vaup::cli::paths
