#pragma once

#include <string>
#include <vector>

namespace vaup::report {

// The software that renders the report, for the article's provenance: the compiler of this
// build, the libraries it runs (as they report themselves, else the headers' version) and the
// TeX that typesets the PDF.
struct SoftwareItem {
  std::string name;
  std::string version;  // "not installed" for a TeX not found
};
std::vector<SoftwareItem> rendering_software();

}  // namespace vaup::report
