#pragma once

// Runs the built binary as a user would, with its exit status, stdout and stderr: for the tests
// of the command line.
#include <fmt/core.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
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

inline Run run_vaup(const std::string& args) {
  // One file per test process: the worktrees of a machine run this suite at the same time.
  const auto err_path =
      std::filesystem::temp_directory_path() / fmt::format("vaup_cli_test_{}.err", ::getpid());
  const std::string cmd = fmt::format("{} {} 2>{}", VAUP_BINARY, args, err_path.string());
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (std::size_t n = fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  const int raw = pclose(pipe);
  std::ifstream in(err_path);
  std::string err((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  std::filesystem::remove(err_path);
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, out, err};
}

inline int lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

}  // namespace vaup::test
