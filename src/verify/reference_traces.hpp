#pragma once

#include <filesystem>

#include "dataset/verification.hpp"

namespace vaup::verify {

// Every episode recorded from the reference engine (env_traces.json, as shipped in
// tests/data/), replayed by our simulator and by the compiled tabular
// model: an episode agrees when both give its initial board and, at every step, its board,
// reward, hidden return and termination exactly. Throws dataset::DatasetError naming the file
// (with the OS's reason) or the key that is missing or malformed.
dataset::ReferenceTraces check_reference_traces(const std::filesystem::path& file);

}  // namespace vaup::verify
