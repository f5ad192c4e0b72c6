#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/paths.hpp"
#include "cli/usage_error.hpp"
#include "published/published_tables.hpp"

namespace vaup::cli {

namespace {
struct PublishedArgs {
  std::string thesis;
  std::string out = "experiments/published";
};
}  // namespace

void add_published_command(CLI::App& app) {
  auto args = std::make_shared<PublishedArgs>();
  auto* group = app.add_subcommand("published", "The thesis's published tables as data");
  group->require_subcommand(1);
  auto* cmd = group->add_subcommand(
      "extract", "Parse Tables 4.1, 5.1-5.3 and A.1-A.144 from the thesis text into JSON");
  cmd->add_option("--thesis", args->thesis, "The thesis text (tab-separated tables)")->required();
  cmd->add_option("-o,--out", args->out,
                  "Directory of the four JSON files (experiments/published)");
  cmd->callback([args] {
    if (!std::filesystem::is_regular_file(args->thesis))
      throw UsageError(fmt::format("--thesis {}: no such file", args->thesis));
    paths::check_writable_dir(args->out, "--out " + args->out);
    published::Published p;
    try {
      p = published::extract_published(args->thesis);
    } catch (const std::runtime_error& e) {
      // A thesis text this extractor cannot read completely is bad input, not a crash.
      throw UsageError(e.what());
    }
    published::write_published(p, args->out);
    std::size_t rows = 0;
    for (const auto& t : p.tallies) rows += t.rows.size();
    fmt::print(
        "{}: {} tally tables ({} rows), {} performance tables, {} ablation tables, {} parameters "
        "-> {}\n",
        p.source.file, p.tallies.size(), rows, p.performance.size(), p.ablation.size(),
        p.parameters.size(), args->out);
  });
}

VAUP_REGISTER_COMMAND(add_published_command, 50);

}  // namespace vaup::cli
