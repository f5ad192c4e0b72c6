#pragma once

#include <string>
#include <string_view>

namespace vaup::base {

// SHA-256 (FIPS 180-4) of the bytes as 64 lowercase hex digits, as `sha256sum` prints it: names
// exact bytes (the thesis text the published tables come from, each file of a dataset).
// (nettle's sha256)
std::string sha256_hex(std::string_view bytes);

}  // namespace vaup::base
