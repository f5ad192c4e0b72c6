#include "cli/paths.hpp"

#include <fmt/format.h>

#include <system_error>

#include "cli/usage_error.hpp"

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

fs::path store(const std::string& results, const std::string& data) {
  return results.empty() ? fs::path(data) / "units" : fs::path(results);
}

std::string shipped_default(std::string_view relative) {
  return fmt::format("(default: the shipped {})", relative);
}

}  // namespace vaup::cli::paths
