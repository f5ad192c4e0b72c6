#include <fmt/core.h>

#include <cstdio>
#include <memory>
#include <sstream>
#include <string>

#include "base/text_check.hpp"
#include "cli/commands.hpp"
#include "cli/paths.hpp"
#include "cli/usage_error.hpp"
#include "report/latex_build.hpp"
#include "report/report_dataset.hpp"
#include "report/report_writer.hpp"
#include "report/template_renderer.hpp"
#include "study/build_info.hpp"

namespace vaup::cli {

namespace {
struct ReportArgs {
  std::string data{paths::kData};
  std::string published;  // empty: the shipped experiments/published
  std::string reference;  // empty: the shipped file, if it is there
  std::string templates;  // empty: the shipped templates
  std::string out{paths::kReportOut};
  std::string format = "md,tex,pdf";
  bool quiet = false;
};
}  // namespace

void add_report_command(CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  auto* cmd = app.add_subcommand(
      "report",
      "Render the report: an article on chapter 5 and appendix A rebuilt, beside the published, "
      "and its companion with every table and figure");
  cmd->add_option("--data", args->data, "The dataset of `vaup run` (default report/data)");
  cmd->add_option("--published", args->published,
                  "The published tables " + paths::shipped_default(paths::kPublished));
  cmd->add_option("--reference", args->reference,
                  "Runs of the reference Python code shown beside ablation cells " +
                      paths::shipped_default(paths::kReferenceRuns) + ", if present");
  cmd->add_option("--templates", args->templates,
                  "The mustache templates " + paths::shipped_default(paths::kTemplates));
  cmd->add_option("-o,--out", args->out,
                  "Where the article (report.md, .tex, .pdf), its companion (companion.md, .tex, "
                  ".pdf) and figures/ go (report)");
  cmd->add_option("--format", args->format, "Comma-separated: md, tex, pdf (default all)");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress lines on stderr");
  cmd->callback([args] {
    report::ReportOptions options;
    options.data = args->data;
    options.published = paths::input(args->published, paths::kPublished).path;
    options.templates = paths::input(args->templates, paths::kTemplates).path;
    options.out = args->out;
    options.config_path = [](const std::filesystem::path& p) { return paths::named_input(p); };
    options.markdown = options.latex = options.pdf = false;
    // The build that renders (embedded at build time, whatever the current directory), and
    // whether its tracked files outside report/ differed from its commit.
    const auto build = study::this_build();
    options.rendered_commit = build.git_commit;
    options.rendered_dirty = build.git_dirty;
    options.reference = paths::input(args->reference, paths::kReferenceRuns).path;
    options.reference_required = !args->reference.empty();
    if (!args->quiet)
      options.progress = [](const std::string& what) {
        fmt::print(stderr, "vaup report: {}\n", what);
      };
    std::stringstream formats(args->format);
    for (std::string f; std::getline(formats, f, ',');) {
      if (f == "md")
        options.markdown = true;
      else if (f == "tex")
        options.latex = true;
      else if (f == "pdf")
        options.pdf = true;
      else
        throw UsageError(fmt::format("--format: unknown format '{}' (valid: md, tex, pdf)", f));
    }
    if (!options.markdown && !options.latex && !options.pdf)
      throw UsageError("--format: name at least one of md, tex, pdf");
    // Where it writes, checked before anything is rendered.
    paths::check_writable_dir(args->out, "--out " + args->out);
    report::ReportFiles files;
    try {
      files = report::write_report(options);
    } catch (const report::ReportInputError& e) {
      throw UsageError(e.what());
    } catch (const report::TemplateError& e) {
      throw UsageError(e.what());
    } catch (const base::UntypesetText& e) {
      throw UsageError(fmt::format(
          "report.tex: the dataset or a template holds {}, which the PDF cannot typeset; "
          "nothing was written over",
          e.what()));
    } catch (const report::LatexError& e) {
      // A missing TeX or a failed build is not the user's input: exit 1, one line.
      throw CommandExit(1, std::string("error: ") + e.what());
    }
    std::string written;
    for (const auto& d : files.documents) written += (written.empty() ? "" : ", ") + d.string();
    fmt::print("report: {} and {} figure files in {}/figures\n", written, files.figures, args->out);
  });
}

VAUP_REGISTER_COMMAND(add_report_command, 100);

}  // namespace vaup::cli
