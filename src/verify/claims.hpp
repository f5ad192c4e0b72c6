#pragma once

#include "dataset/claims.hpp"
#include "dataset/dataset.hpp"
#include "published/published_tables.hpp"
#include "verify/claim_spec.hpp"

namespace vaup::verify {

// The thesis's claims (claims.json) judged, each by its test, once on our dataset and once on
// the published tables: ours from counts.json (the sweeps; every unit of vaup has its own
// random stream, so the rows of a sweep are independent) and performance.json (the defaults'
// runs, Q-learning's among them) and ablation.json; the published from Tables A.1-A.135 (the
// defaults: the lambda-sweep row 0.666; Q-learning: the |R| = 0 row of the compared agent's
// table) and Tables 5.1-5.3. Only rows of the config's profile are used. Deterministic: the
// permutation tests draw from the config's seed and the claim's id.
dataset::ClaimsRecord evaluate_claims(const ClaimsConfig& config, const dataset::Dataset& data,
                                      const published::Published& published);

// The verdict of a claim from its checks: supported when every check holds, not supported
// when more than half fail, mixed otherwise; not judged without checks.
dataset::ClaimVerdict verdict_of(const std::vector<dataset::ClaimCheck>& checks);

}  // namespace vaup::verify
