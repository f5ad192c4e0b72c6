#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace vaup::report {

// Turning report.tex into report.pdf with the TeX Live the Makefile installs (latexmk and
// pdflatex). The bytes depend only on the .tex and its figures: pdflatex takes its dates from
// SOURCE_DATE_EPOCH (FORCE_SOURCE_DATE=1), and the template omits the info date and trailer id.

// No latexmk on PATH, or the build failed; one line, naming the log to read.
class LatexError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// True when latexmk and pdflatex are on PATH.
bool latex_available();

// Seconds since 1970 of an ISO 8601 UTC time ("2026-12-12T21:37:43Z"); 0 when empty or not
// of that form.
long source_date_epoch(const std::string& iso_utc);

// Compiles `tex` (from its own directory, so relative figure paths resolve) into `build_dir`,
// then copies the PDF to `pdf`. Throws LatexError.
void build_pdf(const std::filesystem::path& tex, const std::filesystem::path& build_dir,
               const std::filesystem::path& pdf, long epoch);

}  // namespace vaup::report
