#pragma once

// The parts of `verify` (verification.hpp) kept in their own files: each adds its verdicts, and
// notes on what it could not judge, to `v`.
#include "verify/verification.hpp"

namespace vaup::verify {

void verify_performance(const Dataset& data, const Published& published, const VerifyOptions& o,
                        Verification& v);  // verification_performance.cpp
void verify_ablation(const Dataset& data, const Published& published, const VerifyOptions& o,
                     Verification& v);  // verification_ablation.cpp

}  // namespace vaup::verify
