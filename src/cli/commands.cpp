#include "cli/commands.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace vaup::cli {

namespace {

struct Registered {
  int position;
  AddCommand add;
  const char* name;
};

// Filled during static initialisation, from each command's file; a function-local static, so
// it exists before the first file registers whatever the order the files initialise in.
std::vector<Registered>& registry() {
  static std::vector<Registered> commands;
  return commands;
}

}  // namespace

bool register_command(AddCommand add, int position, const char* name) {
  registry().push_back({position, add, name});
  return true;
}

void add_commands(CLI::App& app) {
  auto commands = registry();
  std::sort(commands.begin(), commands.end(),
            [](const Registered& a, const Registered& b) { return a.position < b.position; });
  for (std::size_t i = 1; i < commands.size(); ++i)
    if (commands[i].position == commands[i - 1].position)
      throw std::logic_error(std::string(commands[i - 1].name) + " and " + commands[i].name +
                             " are registered at position " + std::to_string(commands[i].position));
  for (const auto& c : commands) c.add(app);
}

}  // namespace vaup::cli
