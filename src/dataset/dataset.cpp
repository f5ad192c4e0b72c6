#include "dataset/dataset.hpp"

namespace vaup::dataset {

namespace {
constexpr std::string_view kHint = "write the dataset with `vaup run`, or pass --data";

template <class T>
std::optional<T> maybe(const std::filesystem::path& path, bool required) {
  auto doc = read_json_file(path, required, kHint);
  if (!doc) return std::nullopt;
  return load_record<T>(*doc, path);
}
}  // namespace

Dataset load_dataset(const std::filesystem::path& dir, const Required& required,
                     const Wanted& wanted) {
  Dataset d;
  d.dir = dir;
  d.counts = *maybe<std::vector<CountsRow>>(dir / kCountsFile, true);
  if (wanted.performance || required.performance)
    d.performance =
        maybe<std::vector<PerformanceRow>>(dir / kPerformanceFile, required.performance);
  if (wanted.ablation || required.ablation)
    d.ablation = maybe<AblationData>(dir / kAblationFile, required.ablation);
  if (wanted.provenance || required.provenance)
    d.provenance = maybe<Provenance>(dir / kProvenanceFile, required.provenance);
  if (wanted.verification || required.verification)
    d.verification = maybe<Verification>(dir / kVerificationFile, required.verification);
  if (wanted.reference_evidence) {
    d.trial_exact = maybe<TrialExact>(dir / kTrialExactFile, false);
    d.shared_streams = maybe<SharedStreams>(dir / kSharedStreamsFile, false);
  }
  if (wanted.claims) d.claims = maybe<ClaimsRecord>(dir / kClaimsFile, false);
  if (wanted.reference_evidence) d.differences = maybe<Differences>(dir / kDifferencesFile, false);
  return d;
}

}  // namespace vaup::dataset
