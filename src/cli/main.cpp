#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <cstdio>

#include "cli/commands.hpp"
#include "cli/usage_error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"vaup: reproduce, verify and extend the vAUP thesis experiments"};
  app.require_subcommand(1);
  vaup::cli::add_envs_command(app);
  vaup::cli::add_replay_commands(app);
  vaup::cli::add_train_command(app);
  vaup::cli::add_bench_command(app);
  vaup::cli::add_published_command(app);
  vaup::cli::add_ablate_command(app);
  vaup::cli::add_run_commands(app);
  vaup::cli::add_gc_command(app);
  vaup::cli::add_list_command(app);
  vaup::cli::add_report_command(app);
  vaup::cli::add_verify_command(app);
  vaup::cli::add_plan_command(app);
  vaup::cli::add_slurm_command(app);
  vaup::cli::add_streams_command(app);
  vaup::cli::add_trial_exact_command(app);
  vaup::cli::add_claims_command(app);
  vaup::cli::add_differences_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    fmt::print(stderr, "vaup: error: {}\n", e.what());
    return vaup::cli::kExitUsage;
  } catch (const vaup::cli::CommandExit& e) {
    if (*e.what()) fmt::print(stderr, "vaup: {}\n", e.what());
    return e.code();
  } catch (const vaup::cli::UsageError& e) {
    fmt::print(stderr, "vaup: error: {}\n", e.what());
    return vaup::cli::kExitUsage;
  } catch (const std::exception& e) {
    fmt::print(stderr, "vaup: error: {}\n", e.what());
    return 1;
  }
  return 0;
}
