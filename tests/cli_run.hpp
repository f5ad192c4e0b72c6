#pragma once

// Runs the vaup binary as a user would, from an empty working directory of its own, and checks
// that the command left that directory empty: every test names its stores and data
// directories (temporary ones), so a default output under the current directory (a store's
// report/data/units/.vaup-lock) is a bug, and so is an input read from there (cli/paths.hpp:
// what vaup ships is found from the binary).
#include <fmt/core.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <boost/test/unit_test.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace vaup::test {

struct Run {
  int status;
  std::string out;
  std::string err;
};

// One directory per test process (the worktrees of a machine run these suites at once),
// removed when the process ends.
inline const std::filesystem::path& cli_work_dir() {
  struct Dir {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / fmt::format("vaup_cli_cwd_{}", ::getpid());
    Dir() {
      std::filesystem::remove_all(path);
      std::filesystem::create_directories(path);
    }
    ~Dir() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const Dir dir;
  return dir.path;
}

inline std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// `args` as the shell reads them (quotes work); stdout and stderr apart; the exit status.
inline Run run_vaup(const std::string& args) {
  const auto& cwd = cli_work_dir();
  const auto err_path = cwd.parent_path() / fmt::format("vaup_cli_test_{}.err", ::getpid());
  const std::string cmd = fmt::format("cd {} && {} {} 2>{}", shell_quoted(cwd.string()),
                                      VAUP_BINARY, args, shell_quoted(err_path.string()));
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (std::size_t n = fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  const int raw = pclose(pipe);
  std::string err;
  {
    std::ifstream in(err_path);
    err.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  std::filesystem::remove(err_path);
  std::string left;
  for (const auto& e : std::filesystem::directory_iterator(cwd)) {
    left += " " + e.path().filename().string();
    std::filesystem::remove_all(e.path());
  }
  BOOST_TEST(left.empty(), "`vaup " << args << "` wrote into its working directory:" << left);
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, out, err};
}

inline int lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

}  // namespace vaup::test
