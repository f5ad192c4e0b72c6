#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "agents/isa.hpp"
#include "base/owned_file.hpp"
#include "cli/commands.hpp"
#include "cli/suggest.hpp"
#include "cli/usage_error.hpp"
#include "study/build_info.hpp"

namespace {

using vaup::cli::kExitUsage;

// Under every --help, so in the man page and docs/reference/commands.md too.
constexpr const char* kExitFooter =
    "Exit status: 0 success; 1 failure, or something missing or not agreeing (status, verify, "
    "claims); 2 bad input (options, configs, files) or a busy store; 130 interrupted (run the "
    "same command again to resume). Bare `vaup` prints this help and exits 1, as git does.\n";

// What an option's value is, shown instead of CLI11's TEXT (FILE, DIR, LEVEL, ...): by option,
// then by command and option where a command differs.
void name_path_types(CLI::App& app) {
  static const std::map<std::string, std::string> by_option{
      {"--config", "FILE"},     {"--results", "DIR"},   {"--data", "DIR"},
      {"--store", "DIR"},       {"--templates", "DIR"}, {"--fixtures", "DIR"},
      {"--frames", "DIR"},      {"--suite", "FILE"},    {"--baseline", "FILE"},
      {"--thesis", "FILE"},     {"--claims", "FILE"},   {"--traces", "FILE"},
      {"--reference", "FILE"},  {"--runs", "FILE"},     {"--report-out", "DIR"},
      {"--published", "DIR"},   {"--out", "FILE"},      {"--shard", "K/N"},
      {"--section", "ID"},      {"--env", "LEVEL"},     {"--agent", "AGENT"},
      {"--profile", "PROFILE"}, {"--table", "TABLE"},   {"--rng", "NAME"},
      {"--only", "KIND"},       {"--raw", "FILE"}};
  static const std::map<std::string, std::string> by_command{
      {"report --out", "DIR"}, {"extract --out", "DIR"}, {"streams --published", "FILE"}};
  for (auto* option : app.get_options()) {
    const auto names = option->get_lnames();
    if (names.empty()) continue;
    const std::string name = "--" + names.front();
    if (auto it = by_command.find(app.get_name() + " " + name); it != by_command.end())
      option->type_name(it->second);
    else if (auto jt = by_option.find(name); jt != by_option.end())
      option->type_name(jt->second);
  }
  for (auto* sub : app.get_subcommands({})) name_path_types(*sub);
}

void add_footer(CLI::App& app) {
  app.footer(kExitFooter);
  for (auto* sub : app.get_subcommands({})) add_footer(*sub);
}

std::vector<std::string> command_names(CLI::App& app) {
  std::vector<std::string> out;
  for (auto* sub : app.get_subcommands({})) out.push_back(sub->get_name());
  return out;
}

std::vector<std::string> option_names(CLI::App& app) {
  std::vector<std::string> out;
  for (auto* option : app.get_options()) {
    for (const auto& n : option->get_lnames()) out.push_back("--" + n);
    for (const auto& n : option->get_snames()) out.push_back("-" + n);
  }
  return out;
}

// "vaup run" for the run command.
std::string path_of(const CLI::App& app) {
  std::string out = app.get_name();
  for (auto* p = app.get_parent(); p != nullptr; p = p->get_parent())
    out = p->get_name() + " " + out;
  return out;
}

// One line naming the word that is not a command or not an option, with the nearest one.
std::string not_a(const std::string& word, const std::string& what, const CLI::App& where,
                  const std::vector<std::string>& candidates) {
  const std::string of = where.get_parent() == nullptr ? "" : " of '" + path_of(where) + "'";
  const auto near = vaup::cli::nearest(word, candidates);
  return fmt::format("vaup: '{}' is not {}{}; {}", word, what, of,
                     near ? fmt::format("did you mean '{}'?", *near)
                          : fmt::format("see '{} --help'", path_of(where)));
}

// Before CLI11 parses: the words that select a command (bare `vaup`, `vaup slurm`: the help,
// exit 1; `vaup runn`: not a command), and options given to a command group that has none of
// them (CLI11 would only say "A subcommand is required").
int check_commands(CLI::App& app, int argc, char** argv) {
  CLI::App* at = &app;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--") break;
    if (arg.starts_with("-")) {
      const std::string name = arg.substr(0, arg.find('='));
      if (at->get_option_no_throw(name) != nullptr) return -1;  // --help, --version
      fmt::print(stderr, "{}\n", not_a(name, "an option", *at, option_names(*at)));
      return kExitUsage;
    }
    CLI::App* sub = nullptr;
    try {
      sub = at->get_subcommand(arg);
    } catch (const CLI::OptionNotFound&) {
    }
    if (sub == nullptr) {
      fmt::print(stderr, "{}\n", not_a(arg, "a command", *at, command_names(*at)));
      return kExitUsage;
    }
    at = sub;
    if (at->get_subcommands({}).empty()) return -1;  // a command: CLI11 parses its options
  }
  fmt::print("{}", at->get_parent() == nullptr ? at->help() : at->help(path_of(*at->get_parent())));
  return 1;
}

// An argument CLI11 found no place for: the innermost command chosen names it.
std::string extra_argument(CLI::App& app) {
  CLI::App* at = &app;
  while (!at->get_subcommands().empty()) at = at->get_subcommands().front();
  const auto left = at->remaining();
  if (left.empty()) return {};
  const std::string arg = left.front();
  if (arg.starts_with("-"))
    return not_a(arg.substr(0, arg.find('=')), "an option", *at, option_names(*at));
  return fmt::format("vaup: '{}' is not expected: '{}' takes no such argument (see '{} --help')",
                     arg, path_of(*at), path_of(*at));
}

}  // namespace

int main(int argc, char** argv) {
  // Named, so that usage lines say "vaup ..." whatever the path the binary was started by.
  CLI::App app{"vaup: reproduce, verify and extend the vAUP thesis experiments", "vaup"};
  app.require_subcommand(1);
  app.set_version_flag("-V,--version", vaup::study::version_text(vaup::study::this_build()),
                       "Print the version, the git commit it was built from and exit");
  vaup::cli::add_commands(app);
  name_path_types(app);
  add_footer(app);
  if (const int code = check_commands(app, argc, argv); code >= 0) return code;
  // The training path override (agents/isa.hpp): a misspelt one would silently take the default.
  if (const char* isa = std::getenv("VAUP_ISA");
      isa != nullptr && *isa != '\0' && !vaup::agents::isa_named(isa)) {
    fmt::print(stderr,
               "vaup: error: VAUP_ISA={}: not a training path (portable or avx2; unset, the "
               "widest this CPU runs)\n",
               isa);
    return kExitUsage;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // An unknown option first: a required option "missing" is often the one mistyped.
    const auto line = extra_argument(app);
    fmt::print(stderr, "{}\n", line.empty() ? fmt::format("vaup: error: {}", e.what()) : line);
    return kExitUsage;
  } catch (const vaup::cli::CommandExit& e) {
    if (*e.what()) fmt::print(stderr, "vaup: {}\n", e.what());
    return e.code();
  } catch (const vaup::cli::UsageError& e) {
    fmt::print(stderr, "vaup: error: {}\n", e.what());
    return kExitUsage;
  } catch (const vaup::base::ForeignFile& e) {
    // A file of the user's where vaup would write: bad input, left as it is.
    fmt::print(stderr, "vaup: error: {}\n", e.what());
    return kExitUsage;
  } catch (const std::exception& e) {
    fmt::print(stderr, "vaup: error: {}\n", e.what());
    return 1;
  }
  return 0;
}
