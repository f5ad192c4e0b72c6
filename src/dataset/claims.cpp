#include "dataset/claims.hpp"

#include "dataset/format.hpp"
#include "dataset/record.hpp"

namespace vaup::dataset {

VerdictCounts count_verdicts(const std::vector<ClaimResult>& claims, bool published) {
  VerdictCounts n;
  for (const auto& c : claims) {
    switch ((published ? c.published : c.ours).verdict) {
      case ClaimVerdict::Supported:
        ++n.supported;
        break;
      case ClaimVerdict::NotSupported:
        ++n.not_supported;
        break;
      case ClaimVerdict::Mixed:
        ++n.mixed;
        break;
      case ClaimVerdict::NotJudged:
        ++n.not_judged;
        break;
    }
  }
  return n;
}

template <>
struct Record<ClaimCheck> {
  using T = ClaimCheck;
  static constexpr auto fields =
      std::tuple{key("subject", &T::subject), key("evidence", &T::evidence), key("p", &T::p),
                 key("effect", &T::effect),   key("low", &T::low),           key("high", &T::high),
                 key("result", &T::result)};
};
VAUP_JSON_RECORD(OrderedJson, ClaimCheck)

template <>
struct Record<ClaimJudgement> {
  using T = ClaimJudgement;
  static constexpr auto fields = std::tuple{key("verdict", &T::verdict), key("checks", &T::checks)};
};
VAUP_JSON_RECORD(OrderedJson, ClaimJudgement)

template <>
struct Record<ClaimSensitivityResult> {
  using T = ClaimSensitivityResult;
  static constexpr auto fields = std::tuple{key("label", &T::label), key("test", &T::test),
                                            key("ours", &T::ours), key("published", &T::published)};
};
VAUP_JSON_RECORD(OrderedJson, ClaimSensitivityResult)

template <>
struct Record<ClaimResult> {
  using T = ClaimResult;
  static constexpr auto fields = std::tuple{key("id", &T::id),
                                            key("section", &T::section),
                                            key("quote", &T::quote),
                                            key("part", &T::part),
                                            key("kind", &T::kind),
                                            key("test", &T::test),
                                            key("shows", &T::shows),
                                            key("ours", &T::ours),
                                            key("published", &T::published),
                                            key("note", &T::note),
                                            key("sensitivity", &T::sensitivity)};
};
VAUP_JSON_RECORD(OrderedJson, ClaimResult)

template <>
struct Record<VerdictCounts> {
  using T = VerdictCounts;
  static constexpr auto fields =
      std::tuple{key("supported", &T::supported), key("not_supported", &T::not_supported),
                 key("mixed", &T::mixed), key("not_judged", &T::not_judged)};
};
VAUP_JSON_RECORD(OrderedJson, VerdictCounts)

template <>
struct Record<ClaimsSettings> {
  using T = ClaimsSettings;
  static constexpr auto fields = std::tuple{key("profile", &T::profile),
                                            key("alpha", &T::alpha),
                                            key("margin", &T::margin),
                                            key("threshold", &T::threshold),
                                            key("permutations", &T::permutations),
                                            key("seed", &T::seed)};
};

template <>
struct Record<ClaimsRecord> {
  using T = ClaimsRecord;
  static constexpr auto fields = std::tuple{
      format_key("run `vaup claims --write` to write it again"),
      // Absent in files written before the manifest: they judged no dataset that can be named.
      key("dataset", &T::dataset).optional(), key("source", &T::source), key("hash", &T::hash),
      flat<ClaimsSettings>(),  // profile, alpha, margin, threshold, permutations, seed
      nested("counts", key("ours", &T::ours), key("published", &T::published)),
      key("claims", &T::claims),
      // The counts are the claims' verdicts counted, so a file edited in one place is refused.
      check_record([](const ClaimsRecord& c) {
        if (c.ours != count_verdicts(c.claims, false))
          fail_at("counts", "the counts of 'ours' disagree with the claims' verdicts");
        if (c.published != count_verdicts(c.claims, true))
          fail_at("counts", "the counts of 'published' disagree with the claims' verdicts");
      })};
};
VAUP_JSON_RECORD(OrderedJson, ClaimsRecord)

std::string claims_json(const ClaimsRecord& c) {
  return dump(OrderedJson(c));
}

}  // namespace vaup::dataset
