#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "report/report_dataset.hpp"

namespace vaup::report {

// The directories are the caller's to set (the command line's defaults: cli/paths.hpp).
struct ReportOptions {
  std::filesystem::path data;
  std::filesystem::path published;
  std::filesystem::path templates;
  std::filesystem::path out;
  // Each for the article (report.*) and its companion (companion.*):
  bool markdown = true;  // out/report.md, out/companion.md with out/figures/*.png
  bool latex = true;     // out/report.tex, out/companion.tex with out/figures/*.pdf
  bool pdf = true;  // out/report.pdf, out/companion.pdf, built in out/.tex-build (implies latex)
  // see ModelOptions
  std::function<std::filesystem::path(const std::filesystem::path&)> config_path =
      [](const std::filesystem::path& recorded) { return recorded; };
  // Runs of the reference code (see ReferenceRuns), empty for none; a missing file is only an
  // error when `reference_required` (the user named it).
  std::filesystem::path reference;
  bool reference_required = false;
  std::string rendered_commit;  // see ModelOptions
  bool rendered_dirty = false;
  // Told each long step as it starts (drawing the figures, building the PDF), once the inputs
  // are read and the templates rendered, so a render of several seconds is not silent and bad
  // input is still one line; empty: nothing is told.
  std::function<void(const std::string&)> progress;
};

struct ReportFiles {
  // report.md, companion.md, report.tex, companion.tex, report.pdf, companion.pdf
  std::vector<std::filesystem::path> documents;
  int figures = 0;  // files in out/figures
};

// Renders the report: the article (templates/report.*.mustache) and its companion
// (templates/companion.*.mustache) from one model, each linking into the other. Every file depends
// only on the inputs: the same dataset, published tables and templates give the same bytes.
// out/.vaup-report lists every file the report wrote there: figures it no longer names are removed
// from out/figures when listed, and a file where it writes that is not listed (the user's) is
// refused before anything is written. Throws ReportInputError (bad or missing input),
// TemplateError, LatexError and base::ForeignFile.
ReportFiles write_report(const ReportOptions& options);

}  // namespace vaup::report
