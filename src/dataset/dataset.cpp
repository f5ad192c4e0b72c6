#include "dataset/dataset.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "base/sha256.hpp"
#include "dataset/format.hpp"

namespace vaup::dataset {

namespace {
constexpr std::string_view kHint = "write the dataset with `vaup run`, or pass --data";

// The manifest of `dir`, and each file it lists checked against it as it is read.
class ManifestCheck {
 public:
  explicit ManifestCheck(const std::filesystem::path& dir) : dir_(dir) {
    const auto path = dir / kManifestFile;
    if (!read_text_file(path, false))
      throw DatasetError(fmt::format(
          "{}: no such file: the dataset in {} is incomplete or from an older vaup; run `vaup "
          "run` to write it whole",
          path.string(), dir.string()));
    manifest_ = load_file<Manifest>(path);
    for (auto name : kDatasetFiles) {
      const bool listed = listing(name) != nullptr;
      const bool there = std::filesystem::exists(dir / name);
      if (listed && !there)
        throw DatasetError(fmt::format("{}: no such file, though {} lists it; run `vaup run`",
                                       (dir / name).string(), kManifestFile));
      if (!listed && there)
        throw DatasetError(
            fmt::format("{}: not part of the dataset {} lists (left from another run?); run "
                        "`vaup run`",
                        (dir / name).string(), kManifestFile));
    }
  }

  const Manifest& manifest() const { return manifest_; }
  bool lists(std::string_view name) const { return listing(name) != nullptr; }

  // The parsed file, nullopt when the set has none; throws when its bytes are not the listed.
  std::optional<OrderedJson> read(std::string_view name, bool required) const {
    const auto path = dir_ / name;
    const ManifestFile* listed = listing(name);
    if (!listed) {
      if (required) throw DatasetError(fmt::format("{}: no such file ({})", path.string(), kHint));
      return std::nullopt;
    }
    const auto text = read_text_file(path, true, kHint);
    if (text->size() != listed->bytes || base::sha256_hex(*text) != listed->sha256)
      throw DatasetError(fmt::format(
          "{}: changed since `vaup run` wrote the dataset (its SHA-256 is not the one {} "
          "lists); run `vaup run` to write the dataset again",
          path.string(), kManifestFile));
    return parse_json_text(path, *text);
  }

 private:
  const ManifestFile* listing(std::string_view name) const {
    const auto at = std::find_if(manifest_.files.begin(), manifest_.files.end(),
                                 [&](const ManifestFile& f) { return f.name == name; });
    return at == manifest_.files.end() ? nullptr : &*at;
  }

  std::filesystem::path dir_;
  Manifest manifest_;
};

template <class T>
std::optional<T> maybe(const ManifestCheck& check, const std::filesystem::path& dir,
                       std::string_view name, bool required) {
  auto doc = check.read(name, required);
  if (!doc) return std::nullopt;
  // Before the schema, which would refuse format 1's top-level lists without naming the format.
  try {
    read_format(*doc);
  } catch (const SchemaError& e) {
    throw DatasetError(fmt::format("{}: key '{}': {}", (dir / name).string(),
                                   e.path().empty() ? "." : e.path(), e.reason()));
  }
  return load_record<T>(*doc, dir / name);
}

template <class T>
std::optional<T> maybe_outside(const std::filesystem::path& path) {
  auto doc = read_json_file(path, false, kHint);
  if (!doc) return std::nullopt;
  return load_record<T>(*doc, path);
}

}  // namespace

Dataset load_dataset(const std::filesystem::path& dir, const Required& required,
                     const Wanted& wanted) {
  if (!std::filesystem::exists(dir / kCountsFile))
    throw DatasetError(fmt::format("{}: no such file ({})", (dir / kCountsFile).string(), kHint));
  const ManifestCheck check(dir);
  Dataset d;
  d.dir = dir;
  d.manifest = check.manifest();
  d.counts = maybe<CountsData>(check, dir, kCountsFile, true)->rows;
  if (wanted.performance || required.performance)
    if (auto p = maybe<PerformanceData>(check, dir, kPerformanceFile, required.performance)) {
      d.performance = std::move(p->rows);
      d.performance_curves = p->curves;
      // A set of one write has no curves.csv beside a performance.json without curves.
      if (!p->curves && check.lists(kCurvesCsvFile))
        throw DatasetError(fmt::format(
            "{}: \"curves\": false, though {} lists {}; run `vaup run` to write the dataset "
            "again",
            (dir / kPerformanceFile).string(), kManifestFile, kCurvesCsvFile));
    }
  if (wanted.ablation || required.ablation)
    d.ablation = maybe<AblationData>(check, dir, kAblationFile, required.ablation);
  if (wanted.provenance || required.provenance)
    d.provenance = maybe<Provenance>(check, dir, kProvenanceFile, required.provenance);
  if (wanted.verification || required.verification) {
    const auto path = dir / kVerificationFile;
    auto doc = read_json_file(path, required.verification, "write it with `vaup verify --write`");
    if (doc) {
      d.verification = load_record<Verification>(*doc, path);
      if (d.verification->dataset != d.manifest.id)
        throw DatasetError(fmt::format(
            "{}: judged {} than the one in {}; run `vaup verify --write` to judge this one",
            path.string(), d.verification->dataset.empty() ? "a dataset older" : "another dataset",
            dir.string()));
    }
  }
  if (wanted.reference_evidence) {
    d.trial_exact = maybe_outside<TrialExact>(dir / kTrialExactFile);
    d.shared_streams = maybe_outside<SharedStreams>(dir / kSharedStreamsFile);
  }
  if (wanted.claims) {
    d.claims = maybe_outside<ClaimsRecord>(dir / kClaimsFile);
    if (d.claims && d.claims->dataset != d.manifest.id)
      throw DatasetError(fmt::format(
          "{}: judged {} than the one in {}; run `vaup claims --write` to judge this one",
          (dir / kClaimsFile).string(),
          d.claims->dataset.empty() ? "a dataset older" : "another dataset", dir.string()));
  }
  // Runs of their own store (experiments/text_vs_code.json), not of the dataset's.
  if (wanted.reference_evidence) d.differences = maybe_outside<Differences>(dir / kDifferencesFile);
  // Runs of experiments/extensions.json, in the same store.
  if (wanted.reference_evidence) d.extensions = maybe_outside<Extensions>(dir / kExtensionsFile);
  if (wanted.reference_evidence) d.replicates = maybe_outside<Replicates>(dir / kReplicatesFile);
  return d;
}

}  // namespace vaup::dataset
