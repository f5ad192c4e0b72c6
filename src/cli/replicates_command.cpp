#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "base/owned_file.hpp"
#include "cli/commands.hpp"
#include "cli/paths.hpp"
#include "cli/usage_error.hpp"
#include "dataset/dataset.hpp"
#include "dataset/manifest.hpp"
#include "dataset/replicates.hpp"
#include "verify/replicates.hpp"

namespace vaup::cli {

namespace {

struct ReplicatesArgs {
  std::string data{paths::kData};
  std::vector<std::string> also;  // empty: <data>/extensions-full when it holds a dataset
  double alpha = 0.05;
  bool write = false;
};

}  // namespace

void add_replicates_command(CLI::App& app) {
  auto args = std::make_shared<ReplicatesArgs>();
  auto* cmd = app.add_subcommand(
      "replicates", "Pair every setting more than one table shows and test whether its runs agree");
  cmd->add_option("--data", args->data, "The dataset of `vaup run` (default report/data)");
  cmd->add_option("--also", args->also,
                  "A further dataset read with it, repeatable (default <data>/extensions-full "
                  "when it holds one)");
  cmd->add_option("--alpha", args->alpha, "The level of Holm's adjustment (default 0.05)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_flag("--write", args->write, "Write replicates.json into the data directory");
  cmd->callback([args] {
    const auto path = std::filesystem::path(args->data) / dataset::kReplicatesFile;
    if (args->write) {
      paths::check_writable_file(path, "--data " + args->data);
      try {
        base::check_replaceable(path, dataset::written_by_vaup, "vaup replicates");
      } catch (const base::ForeignFile& e) {
        throw UsageError(e.what());
      }
    }
    dataset::Replicates record;
    as_usage_error([&] {
      dataset::Wanted wanted;
      wanted.verification = false;
      wanted.claims = false;
      wanted.reference_evidence = false;
      wanted.provenance = false;
      std::vector<dataset::Dataset> data;
      std::vector<std::string> names{"thesis"};
      data.push_back(dataset::load_dataset(args->data, {}, wanted));
      auto also = args->also;
      const auto full = std::filesystem::path(args->data) / "extensions-full";
      if (also.empty() && std::filesystem::exists(full / dataset::kCountsFile))
        also.push_back(full.string());
      for (const auto& dir : also) {
        data.push_back(dataset::load_dataset(dir, {}, wanted));
        names.push_back(std::filesystem::path(dir).lexically_normal().filename().string());
      }
      std::vector<verify::ReplicateSource> sources;
      for (std::size_t i = 0; i < data.size(); ++i) sources.push_back({names[i], &data[i]});
      record = verify::measure_replicates(sources, args->alpha);
    });
    fmt::print(
        "{} settings shown by more than one table: {} pairs of one unit shown twice, {} pairs "
        "of different units tested; {} with p < {:g} (at most {:.1f} expected by chance), {} "
        "rejected "
        "after Holm\n",
        record.settings, record.same_unit, record.tested, record.below_alpha, record.alpha,
        record.expected, record.rejected);
    for (const auto& p : record.pairs)
      if (p.p && *p.p < record.alpha)
        fmt::print("  {}: {} {}/{} vs {} {}/{}, p = {:.3g} (Holm {:.3g})\n", p.setting, p.a.table,
                   p.a.best, p.a.n, p.b.table, p.b.best, p.b.n, *p.p, *p.p_holm);
    if (args->write) {
      try {
        dataset::write_text_file(path, dataset::replicates_json(record));
      } catch (const dataset::DatasetError& e) {
        throw UsageError(e.what());
      }
      fmt::print("wrote {}\n", path.string());
    }
  });
}

VAUP_REGISTER_COMMAND(add_replicates_command, 190);

}  // namespace vaup::cli
