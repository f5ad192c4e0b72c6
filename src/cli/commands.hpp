#pragma once

#include <CLI/CLI.hpp>

namespace vaup::cli {

// Each adds its subcommand to the application; the callbacks throw UsageError on bad input.
void add_envs_command(CLI::App& app);
void add_replay_commands(CLI::App& app);
void add_train_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_published_command(CLI::App& app);  // published extract
void add_ablate_command(CLI::App& app);
void add_run_commands(CLI::App& app);    // run, status
void add_status_command(CLI::App& app);  // status (added by add_run_commands)
void add_gc_command(CLI::App& app);      // gc: stray files of the store
void add_list_command(CLI::App& app);    // list levels|agents|profiles|tables|sections
void add_report_command(CLI::App& app);
void add_verify_command(CLI::App& app);
void add_plan_command(CLI::App& app);         // plan
void add_slurm_command(CLI::App& app);        // slurm submit
void add_streams_command(CLI::App& app);      // shared random streams in one sweep
void add_trial_exact_command(CLI::App& app);  // --rng reference against the fixtures
void add_claims_command(CLI::App& app);       // the thesis's claims judged
void add_differences_command(CLI::App& app);  // text versus code, one difference at a time
void add_extensions_command(CLI::App& app);   // the chapter "Beyond the thesis"
void add_replicates_command(CLI::App& app);   // settings shown twice, their runs compared
void add_completion_command(CLI::App& app);   // the bash completion script, from the tree

}  // namespace vaup::cli
