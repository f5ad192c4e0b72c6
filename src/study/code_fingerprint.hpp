#pragma once

#include <string_view>

namespace vaup::study {

// 16 hex digits hashing the sources that determine results (their paths and contents, sorted),
// the compiler and its flags: computed by the build (src/study/CMakeLists.txt lists what is
// hashed), so it changes with any such source and is never bumped by hand. Every stored unit
// records the fingerprint of the binary that computed (or last re-checked) it.
std::string_view code_fingerprint();
// How many source files it hashes.
int code_fingerprint_sources();

}  // namespace vaup::study
