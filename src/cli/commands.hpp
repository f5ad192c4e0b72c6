#pragma once

#include <CLI/CLI.hpp>

namespace vaup::cli {

// Each subcommand registers itself from its own file, after the function that adds it:
//
//   void add_report_command(CLI::App& app) { ... }
//   VAUP_REGISTER_COMMAND(add_report_command, 100);
//
// The function adds its subcommand to the application (its callback throws UsageError on bad
// input); `position` places it in `vaup --help`'s list, and so in the man page, the completion
// and docs/reference/commands.md. A new command is its file and nothing else.
using AddCommand = void (*)(CLI::App&);
bool register_command(AddCommand add, int position, const char* name);

// Every registered command added to `app`, in position order. Two commands at one position are
// a programming error: std::logic_error naming both.
void add_commands(CLI::App& app);

// `status`, added by add_run_commands right after `run`.
void add_status_command(CLI::App& app);

}  // namespace vaup::cli

#define VAUP_REGISTER_COMMAND(add, position)                  \
  [[maybe_unused]] const bool vaup_command_registered_##add = \
      ::vaup::cli::register_command(&add, position, #add)
