#include "report/figures/drawing_libraries.hpp"

#include <cairo.h>
#include <fmt/format.h>
#include <gif_lib.h>
#include <pango/pango.h>

namespace vaup::figures {

std::vector<std::pair<std::string, std::string>> drawing_libraries() {
  return {{"Cairo", cairo_version_string()},
          {"Pango", pango_version_string()},
          // giflib has no run-time version: the headers' it was built with.
          {"giflib", fmt::format("{}.{}.{}", GIFLIB_MAJOR, GIFLIB_MINOR, GIFLIB_RELEASE)}};
}

}  // namespace vaup::figures
