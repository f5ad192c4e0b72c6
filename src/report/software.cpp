#include "report/software.hpp"

#include <fmt/core.h>
#include <oneapi/tbb/version.h>

#include <array>
#include <boost/version.hpp>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "report/figures/drawing_libraries.hpp"
#include "report/latex_build.hpp"

namespace vaup::report {

namespace {

// The first line `pdflatex --version` prints: "pdfTeX 3.141592653-2.6-1.40.24 (TeX Live
// 2022/Debian)".
std::string tex_version() {
  if (!latex_available()) return "not installed";
  FILE* pipe = ::popen("pdflatex --version 2>/dev/null", "r");
  if (!pipe) return "not installed";
  std::array<char, 256> line{};
  std::string first;
  if (std::fgets(line.data(), static_cast<int>(line.size()), pipe)) first = line.data();
  ::pclose(pipe);
  while (!first.empty() && (first.back() == '\n' || first.back() == '\r')) first.pop_back();
  return first.empty() ? std::string("not installed") : first;
}

}  // namespace

std::vector<SoftwareItem> rendering_software() {
  std::vector<SoftwareItem> out{
      {"g++", __VERSION__},
      {"fmt",
       fmt::format("{}.{}.{}", FMT_VERSION / 10000, FMT_VERSION / 100 % 100, FMT_VERSION % 100)},
      {"nlohmann-json", fmt::format("{}.{}.{}", NLOHMANN_JSON_VERSION_MAJOR,
                                    NLOHMANN_JSON_VERSION_MINOR, NLOHMANN_JSON_VERSION_PATCH)},
      {"Boost", fmt::format("{}.{}", BOOST_VERSION / 100000, BOOST_VERSION / 100 % 1000)},
      {"oneTBB", fmt::format("{}.{}", TBB_VERSION_MAJOR, TBB_VERSION_MINOR)}};
  for (const auto& [name, version] : figures::drawing_libraries()) out.push_back({name, version});
  // "pdfTeX 3.141592653-2.6-1.40.24 (TeX Live 2022/Debian)": its name, then its version.
  const auto tex = tex_version();
  if (const auto space = tex.find(' '); space != std::string::npos)
    out.push_back({tex.substr(0, space), tex.substr(space + 1)});
  else
    out.push_back({"TeX", tex});
  return out;
}

}  // namespace vaup::report
