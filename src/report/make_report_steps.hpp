#pragma once

#include <string>
#include <vector>

namespace vaup::report {

// The commands `make report` runs, in order, as the Makefile writes them (its default build
// directory, build/): "build/src/vaup run --config experiments/thesis.json ...". Read from the
// Makefile when the build is configured.
const std::vector<std::string>& make_report_steps();

// The repository's public address, CITATION.cff's top-level `repository-code` when the build
// was configured; empty when it names none.
const std::string& repository_address();

}  // namespace vaup::report
