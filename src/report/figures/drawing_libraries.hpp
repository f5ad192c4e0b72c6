#pragma once

#include <string>
#include <utility>
#include <vector>

namespace vaup::figures {

// The drawing libraries this build runs, by name and version as they report themselves at run
// time: Cairo, Pango, giflib.
std::vector<std::pair<std::string, std::string>> drawing_libraries();

}  // namespace vaup::figures
