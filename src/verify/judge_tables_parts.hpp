#pragma once

// The parts of `verify` (judge_tables.hpp) kept in their own files: each adds its verdicts, and
// notes on what it could not judge, to `v`.
#include "verify/judge_tables.hpp"

namespace vaup::verify {

void verify_performance(const Dataset& data, const Published& published, const VerifyOptions& o,
                        Verification& v);  // judge_tables_performance.cpp
void verify_ablation(const Dataset& data, const Published& published, const VerifyOptions& o,
                     Verification& v);  // judge_tables_ablation.cpp

}  // namespace vaup::verify
