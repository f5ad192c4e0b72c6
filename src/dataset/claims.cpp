#include "dataset/claims.hpp"

#include "dataset/format.hpp"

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

void to_json(OrderedJson& j, const ClaimCheck& c) {
  j = OrderedJson{{"subject", c.subject}, {"evidence", c.evidence}};
  j["p"] = c.p ? OrderedJson(*c.p) : OrderedJson(nullptr);
  j["effect"] = c.effect ? OrderedJson(*c.effect) : OrderedJson(nullptr);
  j["low"] = c.low ? OrderedJson(*c.low) : OrderedJson(nullptr);
  j["high"] = c.high ? OrderedJson(*c.high) : OrderedJson(nullptr);
  j["result"] = name_of(c.result);
}

void from_json(const OrderedJson& j, ClaimCheck& c) {
  field(j, "subject", c.subject);
  field(j, "evidence", c.evidence);
  field(j, "p", c.p);
  field(j, "effect", c.effect);
  field(j, "low", c.low);
  field(j, "high", c.high);
  field(j, "result", c.result);
}

void to_json(OrderedJson& j, const ClaimJudgement& c) {
  j = OrderedJson{{"verdict", name_of(c.verdict)}, {"checks", c.checks}};
}

void from_json(const OrderedJson& j, ClaimJudgement& c) {
  field(j, "verdict", c.verdict);
  field(j, "checks", c.checks);
}

void to_json(OrderedJson& j, const ClaimSensitivityResult& c) {
  j = OrderedJson{
      {"label", c.label}, {"test", c.test}, {"ours", c.ours}, {"published", c.published}};
}

void from_json(const OrderedJson& j, ClaimSensitivityResult& c) {
  field(j, "label", c.label);
  field(j, "test", c.test);
  field(j, "ours", c.ours);
  field(j, "published", c.published);
}

void to_json(OrderedJson& j, const ClaimResult& c) {
  j = OrderedJson{{"id", c.id},
                  {"section", c.section},
                  {"quote", c.quote},
                  {"part", c.part},
                  {"kind", c.kind},
                  {"test", c.test},
                  {"shows", c.shows},
                  {"ours", c.ours},
                  {"published", c.published},
                  {"note", c.note},
                  {"sensitivity", c.sensitivity}};
}

void from_json(const OrderedJson& j, ClaimResult& c) {
  field(j, "id", c.id);
  field(j, "section", c.section);
  field(j, "quote", c.quote);
  field(j, "part", c.part);
  field(j, "kind", c.kind);
  field(j, "test", c.test);
  field(j, "shows", c.shows);
  field(j, "ours", c.ours);
  field(j, "published", c.published);
  field(j, "note", c.note);
  field(j, "sensitivity", c.sensitivity);
}

void to_json(OrderedJson& j, const VerdictCounts& c) {
  j = OrderedJson{{"supported", c.supported},
                  {"not_supported", c.not_supported},
                  {"mixed", c.mixed},
                  {"not_judged", c.not_judged}};
}

void from_json(const OrderedJson& j, VerdictCounts& c) {
  field(j, "supported", c.supported);
  field(j, "not_supported", c.not_supported);
  field(j, "mixed", c.mixed);
  field(j, "not_judged", c.not_judged);
}

void to_json(OrderedJson& j, const ClaimsRecord& c) {
  j = OrderedJson{{"format", kDatasetFormat},
                  {"dataset", c.dataset},
                  {"source", c.source},
                  {"hash", c.hash},
                  {"profile", c.profile},
                  {"alpha", c.alpha},
                  {"margin", c.margin},
                  {"threshold", c.threshold},
                  {"permutations", c.permutations},
                  {"seed", c.seed},
                  {"counts", {{"ours", c.ours}, {"published", c.published}}},
                  {"claims", c.claims}};
}

void from_json(const OrderedJson& j, ClaimsRecord& c) {
  read_format(j, "run `vaup claims --write` to write it again");
  // Absent in files written before the manifest: they judged no dataset that can be named.
  c.dataset.clear();
  if (j.contains("dataset")) field(j, "dataset", c.dataset);
  field(j, "source", c.source);
  field(j, "hash", c.hash);
  field(j, "profile", c.profile);
  field(j, "alpha", c.alpha);
  field(j, "margin", c.margin);
  field(j, "threshold", c.threshold);
  field(j, "permutations", c.permutations);
  field(j, "seed", c.seed);
  field(j, "claims", c.claims);
  if (!j.contains("counts")) fail_at("counts", "missing");
  try {
    field(j.at("counts"), "ours", c.ours);
    field(j.at("counts"), "published", c.published);
  } catch (SchemaError& e) {
    e.prefix_key("counts");
    throw;
  }
  if (c.ours != count_verdicts(c.claims, false))
    fail_at("counts", "the counts of 'ours' disagree with the claims' verdicts");
  if (c.published != count_verdicts(c.claims, true))
    fail_at("counts", "the counts of 'published' disagree with the claims' verdicts");
}

std::string claims_json(const ClaimsRecord& c) {
  return dump(OrderedJson(c));
}

}  // namespace vaup::dataset
