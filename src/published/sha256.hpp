#pragma once

#include <string>
#include <string_view>

namespace vaup::published {

// SHA-256 (FIPS 180-4) of the bytes as 64 lowercase hex digits: names the exact thesis text the
// published tables were extracted from, as `sha256sum` prints it.
// (nettle's sha256)
std::string sha256_hex(std::string_view bytes);

}  // namespace vaup::published
