#include <fmt/core.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "base/atomic_file.hpp"
#include "base/shell_quote.hpp"
#include "cli/commands.hpp"
#include "cli/numeric_checks.hpp"
#include "cli/paths.hpp"
#include "cli/suite_options.hpp"
#include "cli/suite_selection.hpp"
#include "cli/usage_error.hpp"
#include "study/config/limits.hpp"
#include "study/plan/plan.hpp"
#include "study/store/result_store.hpp"

namespace vaup::cli {

namespace fs = std::filesystem;

namespace {

struct SlurmArgs {
  // --config, --data, --store (as results: empty, paths::store's rule 4) and --set, passed on to
  // every vaup the scripts run.
  SuiteOptions suite;
  int tasks = 0;
  int max_running = 0;  // 0: as many as the cluster gives
  std::string partition;
  std::string time;
  int cpus = 1;
  std::string job_name;
  std::vector<std::string> setup;  // site lines run before vaup, e.g. "module load gcc/12"
  bool report = false;
  std::string report_out{paths::kReportOut};
  bool dry_run = false;
  bool wait = false;
};

// A word for the shell, whatever it holds (the one quoting the report's commands use too).
std::string quote(const std::string& s) {
  return base::shell_quote(s);
}

// None given: the jobs' vaup reads the same shipped default.
std::string config_args(const SlurmArgs& a) {
  std::string out;
  for (const auto& c : a.suite.configs) out += " --config " + quote(c);
  for (const auto& v : a.suite.sets) out += " --set " + quote(v);
  return out;
}

std::string header(const SlurmArgs& a, const std::string& name, const fs::path& logs,
                   const std::string& log_pattern) {
  std::string h = "#!/bin/bash\n";
  h += fmt::format("#SBATCH --job-name={}\n", name);
  h += fmt::format("#SBATCH --cpus-per-task={}\n", a.cpus);
  if (!a.time.empty()) h += fmt::format("#SBATCH --time={}\n", a.time);
  if (!a.partition.empty()) h += fmt::format("#SBATCH --partition={}\n", a.partition);
  h += fmt::format("#SBATCH --output={}\n", (logs / log_pattern).string());
  return h;
}

// The site's lines (module load ...) first: such scripts are often not safe under `set -u`.
std::string prelude(const SlurmArgs& a, const fs::path& cwd) {
  std::string s;
  for (const auto& line : a.setup) s += line + "\n";
  s += "set -euo pipefail\n";
  s += fmt::format("cd {}\n", quote(cwd.string()));
  return s;
}

// Each task runs its shard into the shared store. The shard count is written out rather than
// taken from $SLURM_ARRAY_TASK_COUNT, so resubmitting some tasks only (sbatch --array=3,5)
// still splits the plan the same way.
std::string array_script(const SlurmArgs& a, const std::string& vaup, const fs::path& cwd,
                         const std::string& name, const fs::path& logs) {
  std::string s = header(a, name, logs, name + "-%A_%a.out");
  s += fmt::format("#SBATCH --array=0-{}{}\n", a.tasks - 1,
                   a.max_running > 0 ? fmt::format("%{}", a.max_running) : "");
  s += "# Written by `vaup slurm submit`: task K runs shard K of the plan (`vaup plan --shards\n"
       "# N`) into the shared store and writes no dataset; finished units stay when a task is\n"
       "# killed, and a resubmission computes only what is missing.\n";
  s += prelude(a, cwd);
  s += fmt::format(
      "exec {} run{} --results {} --shard \"${{SLURM_ARRAY_TASK_ID}}/{}\" --no-dataset "
      "--jobs \"${{SLURM_CPUS_PER_TASK:-{}}}\"\n",
      quote(vaup), config_args(a), quote(a.suite.results), a.tasks, a.cpus);
  return s;
}

// After every task succeeded: the dataset from the store (all cached), and the report.
std::string dataset_script(const SlurmArgs& a, const std::string& vaup, const fs::path& cwd,
                           const std::string& name, const fs::path& logs) {
  std::string s = header(a, name + "-dataset", logs, name + "-dataset-%j.out");
  s += "# Written by `vaup slurm submit`: runs once the array has succeeded.\n";
  s += prelude(a, cwd);
  // --wait-lock: a task of a cancelled array may still hold the store (shared) as it exits.
  s += fmt::format(
      "{} run{} --results {} --data {} --wait-lock --jobs \"${{SLURM_CPUS_PER_TASK:-{}}}\"\n",
      quote(vaup), config_args(a), quote(a.suite.results), quote(a.suite.data), a.cpus);
  if (a.report) {
    s += fmt::format("{} verify --data {} --results {} --write --min-agreement 0\n", quote(vaup),
                     quote(a.suite.data), quote(a.suite.results));
    s += fmt::format("{} report --data {} --out {}\n", quote(vaup), quote(a.suite.data),
                     quote(a.report_out));
  }
  return s;
}

// Runs a shell command; returns its standard output, throws with it on failure.
std::string run_captured(const std::string& command) {
  std::string out;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) throw std::runtime_error("cannot run " + command);
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int status = pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  if (status != 0) {
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
    std::string line = out;  // one line: sbatch's own lines joined
    for (auto& c : line)
      if (c == '\n') c = ';';
    throw CommandExit(code == 0 ? 1 : code, fmt::format("`{}` failed: {}", command, line));
  }
  return out;
}

// `sbatch --parsable` prints "jobid" or "jobid;cluster".
std::string job_id(const std::string& parsable) {
  const auto line = parsable.substr(parsable.find_last_of('\n') + 1);
  return line.substr(0, line.find(';'));
}

// The jobs' name, checked: what Slurm and the scripts' file names take as they are.
std::string job_name(const SlurmArgs& a, const std::vector<study::SuiteConfig>& suites) {
  std::string name = a.job_name;
  if (name.empty()) {
    name = "vaup";
    for (const auto& s : suites) name += "-" + s.name;
  }
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.')
      throw UsageError(fmt::format("--job-name {}: use letters, digits, '-', '_', '.'", name));
  // #SBATCH lines take their values as they are: a space or a line break there would end
  // the directive or start another line of the script.
  for (const auto& [option, value] :
       {std::pair<std::string, std::string>{"--partition", a.partition}, {"--time", a.time}})
    for (char c : value)
      if (static_cast<unsigned char>(c) <= ' ' || c == 0x7f)
        throw UsageError(fmt::format("--{} {}: holds a space or a control character",
                                     option.substr(2), quote(value)));
  return name;
}

// Runs the dependent job's sbatch --wait, its lines passed on as they come; exits with the
// job's code when it did not succeed.
void wait_for_dataset_job(const std::string& dependent, const std::string& array_id,
                          const fs::path& logs) {
  // sbatch --wait prints the job id at once and exits when the job has ended.
  FILE* p = popen((dependent + " 2>&1").c_str(), "r");
  if (!p) throw std::runtime_error("cannot run " + dependent);
  char buf[512];
  for (bool first = true; std::fgets(buf, sizeof buf, p); first = false) {
    std::string line = buf;
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
    if (first)
      fmt::print("submitted dataset job {} (runs when array job {} has succeeded); waiting\n",
                 job_id(line), array_id);
    else
      fmt::print("{}\n", line);
    std::fflush(stdout);
  }
  const int status = pclose(p);
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
  if (code != 0)
    throw CommandExit(code, fmt::format("the dataset job did not succeed (sbatch --wait exit "
                                        "{}); logs in {}; `vaup status` shows what is done",
                                        code, logs.string()));
}

// `vaup slurm submit`: the scripts written into the store's slurm/ and submitted (or, with
// --dry-run, printed).
void submit_suite(SlurmArgs& a) {
  a.suite.results = a.suite.store().string();  // the scripts name it
  const auto suites = a.suite.suites();
  (void)dataset_options(suites);  // the dataset job writes them into one dataset
  auto work = select_work(study::plan_suites(suites), "", "");
  const auto plan = study::make_plan(std::move(work.units), std::move(work.tables), a.tasks);
  const std::string name = job_name(a, suites);
  std::error_code ec;
  const fs::path vaup = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the vaup binary: " + ec.message());
  const fs::path cwd = fs::current_path();
  const fs::path dir = fs::absolute(a.suite.results) / "slurm";
  const fs::path logs = dir / "logs";
  const auto array = array_script(a, vaup.string(), cwd, name, logs);
  const auto dataset = dataset_script(a, vaup.string(), cwd, name, logs);

  const auto costs = plan.shard_costs();
  double most = 0, total = 0;
  for (double c : costs) {
    most = std::max(most, c);
    total += c;
  }
  const auto summary = fmt::format(
      "{} items ({} units, {} ablation seeds) in {} shards; largest shard {:.4g} trial-steps "
      "({:.3f} x the mean; `vaup plan --shards {}` lists them)",
      plan.items.size(), plan.units.size(), plan.pieces.size(), a.tasks, most,
      total > 0 ? most * a.tasks / total : 0.0, a.tasks);
  const fs::path array_file = dir / (name + "-array.sh");
  const fs::path dataset_file = dir / (name + "-dataset.sh");
  if (a.dry_run) {
    fmt::print(
        "# {}\n# would run: sbatch --parsable {}\n#            sbatch --parsable "
        "--dependency=afterok:<array job> --kill-on-invalid-dep=yes {}\n# {}\n{}\n# {}\n{}",
        summary, quote(array_file.string()), quote(dataset_file.string()), array_file.string(),
        array, dataset_file.string(), dataset);
    return;
  }
  if (std::system("command -v sbatch >/dev/null 2>&1") != 0)
    throw CommandExit(1,
                      "sbatch is not on PATH: submit from a Slurm login node, or use "
                      "--dry-run to see the scripts");
  fs::create_directories(logs, ec);
  if (ec)
    throw CommandExit(1, fmt::format("--store {}: cannot create {}: {}", a.suite.results,
                                     logs.string(), ec.message()));
  base::write_file_atomically(array_file, array, base::Dirs::Create);
  base::write_file_atomically(dataset_file, dataset, base::Dirs::Create);
  fmt::print("{}\n", summary);
  const auto array_id = job_id(run_captured("sbatch --parsable " + quote(array_file.string())));
  fmt::print("submitted array job {} ({} tasks): {}\n", array_id, a.tasks, array_file.string());
  std::fflush(stdout);
  const std::string dependent =
      fmt::format("sbatch --parsable --dependency=afterok:{} --kill-on-invalid-dep=yes{} {}",
                  array_id, a.wait ? " --wait" : "", quote(dataset_file.string()));
  if (!a.wait) {
    const auto id = job_id(run_captured(dependent));
    fmt::print("submitted dataset job {} (runs when array job {} has succeeded): {}\n", id,
               array_id, dataset_file.string());
    fmt::print("logs in {}; `vaup status` shows what is done\n", logs.string());
    return;
  }
  wait_for_dataset_job(dependent, array_id, logs);
  fmt::print("dataset written to {}\n", a.suite.data);
}

}  // namespace

void add_slurm_command(CLI::App& app) {
  auto* slurm = app.add_subcommand("slurm", "Run a suite as a Slurm job array");
  slurm->require_subcommand(1);
  auto args = std::make_shared<SlurmArgs>();
  auto* submit = slurm->add_subcommand(
      "submit", "Submit the suite's shards as an array, then a job writing the dataset");
  add_suite_options(
      submit, args->suite,
      {.data_help = "Where the dataset goes (default report/data)",
       .results_name = "--store",
       .results_help =
           "Unit store on a filesystem all nodes share (default: as for run --results)"});
  submit->add_option("--tasks", args->tasks, "Array tasks = shards")
      ->required()
      ->transform(count_in(1, study::limits::kShards));
  submit
      ->add_option("--max-running", args->max_running,
                   "At most this many tasks at once (sbatch --array=...%M)")
      ->transform(count_in(1, study::limits::kShards));
  submit->add_option("--partition", args->partition, "Slurm partition (default: the cluster's)");
  submit->add_option("--time", args->time, "Time limit per task, e.g. 00:30:00");
  submit->add_option("--cpus-per-task", args->cpus, "Threads per task (default 1)")
      ->transform(count_in(1, study::limits::kJobs));
  submit->add_option("--job-name", args->job_name, "Job name (default vaup-<suite names>)");
  submit->add_option("--setup", args->setup,
                     "A line each script runs before vaup, e.g. 'module load gcc' (repeatable)");
  submit->add_flag("--report", args->report, "The dependent job also renders the report");
  submit->add_option("--report-out", args->report_out, "With --report: its --out (report)");
  submit->add_flag("-n,--dry-run", args->dry_run, "Print the scripts; submit nothing");
  submit->add_flag("--wait", args->wait, "Return when the dataset job has ended, with its code");
  submit->callback([args] { submit_suite(*args); });
}

VAUP_REGISTER_COMMAND(add_slurm_command, 130);

}  // namespace vaup::cli
