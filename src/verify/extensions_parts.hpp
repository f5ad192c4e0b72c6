#pragma once

// What measure_extensions (extensions.hpp) takes from the files beside extensions.cpp.
#include "verify/extensions.hpp"

namespace vaup::verify {

// Question 5 (extensions_reseeds.cpp): the reseeded suites' datasets, read from `store`, each
// judged on the claims, then pooled, into `e`.
void question_5(const study::SuiteConfig& suite, const study::ResultStore& store,
                const ClaimsConfig& claims, const published::Published& published,
                dataset::Extensions& e);

}  // namespace vaup::verify
