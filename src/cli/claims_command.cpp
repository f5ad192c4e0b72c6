#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <string>

#include "base/owned_file.hpp"
#include "cli/commands.hpp"
#include "cli/paths.hpp"
#include "cli/usage_error.hpp"
#include "dataset/claims.hpp"
#include "dataset/dataset.hpp"
#include "dataset/manifest.hpp"
#include "verify/claims.hpp"

namespace vaup::cli {

namespace {

struct ClaimsArgs {
  std::string data{paths::kData};
  std::string published;  // empty: the shipped experiments/published
  std::string claims;     // empty: the shipped experiments/claims.json
  bool write = false;
};

std::string verdict(dataset::ClaimVerdict v) {
  return dataset::name_of(v);
}

}  // namespace

void add_claims_command(CLI::App& app) {
  auto args = std::make_shared<ClaimsArgs>();
  auto* cmd = app.add_subcommand(
      "claims",
      "Judge the thesis's claims (Sections 5-7) on the dataset and on the published tables");
  cmd->add_option("--data", args->data, "The dataset of `vaup run` (default report/data)");
  cmd->add_option("--published", args->published,
                  "The published tables " + paths::shipped_default(paths::kPublished));
  cmd->add_option("--claims", args->claims,
                  "The claims and their tests " + paths::shipped_default(paths::kClaims));
  cmd->add_flag("--write", args->write, "Write claims.json into the data directory");
  cmd->callback([args] {
    if (args->write) {
      const auto file = std::filesystem::path(args->data) / dataset::kClaimsFile;
      paths::check_writable_file(file, "--data " + args->data);
      try {
        base::check_replaceable(file, dataset::written_by_vaup, "vaup claims");
      } catch (const base::ForeignFile& e) {
        throw UsageError(e.what());
      }
    }
    dataset::ClaimsRecord record;
    as_usage_error([&] {
      const auto claims = paths::input(args->claims, paths::kClaims);
      auto config = verify::load_claims(claims.path);
      config.file = claims.label;  // claims.json names it as the user did (paths.hpp)
      const auto published =
          published::load_published(paths::input(args->published, paths::kPublished).path);
      dataset::Wanted wanted;
      wanted.verification = false;
      wanted.claims = false;  // the one it rewrites may have judged another dataset
      wanted.reference_evidence = false;
      const auto data = dataset::load_dataset(args->data, {}, wanted);
      record = verify::evaluate_claims(config, data, published);
    });
    fmt::print("{:<5} {:<8} {:<15} {:<15}\n", "claim", "section", "ours", "published");
    for (const auto& c : record.claims)
      fmt::print("{:<5} {:<8} {:<15} {:<15}\n", c.id, c.section, verdict(c.ours.verdict),
                 verdict(c.published.verdict));
    const std::pair<const char*, dataset::VerdictCounts> sides[] = {
        {"ours", record.ours}, {"published", record.published}};
    for (const auto& [name, n] : sides)
      fmt::print("{}: {} supported, {} not supported, {} mixed, {} not judged of {}\n", name,
                 n.supported, n.not_supported, n.mixed, n.not_judged, n.total());
    if (args->write) {
      const auto path = std::filesystem::path(args->data) / dataset::kClaimsFile;
      try {
        dataset::write_text_file(path, dataset::claims_json(record));
      } catch (const dataset::DatasetError& e) {
        throw UsageError(e.what());
      }
      fmt::print("wrote {}\n", path.string());
    }
  });
}

VAUP_REGISTER_COMMAND(add_claims_command, 160);

}  // namespace vaup::cli
