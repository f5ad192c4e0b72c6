#pragma once

#include <string>
#include <vector>

namespace vaup::report {

// The commands `make report` runs, in order, as the Makefile writes them (its default build
// directory, build/): "build/src/vaup run --config experiments/thesis.json ...". Read from the
// Makefile when the build is configured.
const std::vector<std::string>& make_report_steps();

}  // namespace vaup::report
