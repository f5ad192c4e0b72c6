#include "report/report_writer.hpp"

#include <fmt/core.h>
#include <tbb/parallel_for.h>

#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "published/published_tables.hpp"
#include "report/latex_build.hpp"
#include "report/markdown_toc.hpp"
#include "report/report_dataset.hpp"
#include "report/report_model.hpp"
#include "report/template_renderer.hpp"
#include "study/result_store.hpp"

namespace vaup::report {

namespace fs = std::filesystem;

ReportFiles write_report(const ReportOptions& options) {
  const bool latex = options.latex || options.pdf;
  const auto step = [&](const std::string& what) {
    if (options.progress) options.progress(what);
  };
  // Fail before any drawing when the PDF cannot be built.
  if (options.pdf && !latex_available()) build_pdf({}, {}, {}, 0);

  const ReportInputs data = load_report_inputs(options.data);
  Published published;
  try {
    published = published::load_published(options.published);
  } catch (const std::runtime_error& e) {
    throw ReportInputError(e.what());
  }
  std::optional<ReferenceRuns> reference;
  if (!options.reference.empty() && (options.reference_required || fs::exists(options.reference)))
    reference = load_reference_runs(options.reference);
  const ReportModel model =
      build_report_model(data, published,
                         {options.config_path, reference ? &*reference : nullptr,
                          options.rendered_commit, options.rendered_dirty});

  // Templates first: a broken one fails before anything is drawn or written.
  const std::string markdown =
      options.markdown ? insert_markdown_toc(render_document(
                             options.templates, DocumentFormat::Markdown, model.context))
                       : std::string();
  const std::string tex =
      latex ? render_document(options.templates, DocumentFormat::Latex, model.context)
            : std::string();

  ReportFiles files;
  const fs::path figures = options.out / "figures";
  fs::create_directories(figures);
  std::set<fs::path> drawn;
  std::vector<std::pair<const FigureJob*, fs::path>> draws;
  for (const auto& job : model.figures)
    for (const auto& ext : figure_extensions(job, options.markdown, latex)) {
      drawn.insert(figures / (job.stem + ext));
      draws.emplace_back(&job, figures / (job.stem + ext));
    }
  // Told once the inputs are read and the templates rendered, so bad input stays one line.
  step(options.data.string() + " read and the text rendered; drawing " +
       std::to_string(draws.size()) + " figure files into " + figures.string());
  // Each file on its own surface and task (PNG compression is most of the time); the bytes of
  // a figure do not depend on which thread draws it.
  tbb::parallel_for(std::size_t{0}, draws.size(),
                    [&](std::size_t i) { write_figure(*draws[i].first, draws[i].second); });
  for (const auto& entry : fs::directory_iterator(figures)) {
    const auto ext = entry.path().extension();
    // Only the formats drawn now: a Markdown-only run keeps the PDFs report.tex names.
    const bool ours =
        ((ext == ".png" || ext == ".gif") && options.markdown) || (ext == ".pdf" && latex);
    if (ours && !drawn.count(entry.path())) fs::remove(entry.path());
  }
  files.figures = static_cast<int>(drawn.size());

  if (options.markdown) {
    const auto path = options.out / "report.md";
    study::write_atomically(path, markdown);
    files.documents.push_back(path);
  }
  if (latex) {
    const auto path = options.out / "report.tex";
    study::write_atomically(path, tex);
    files.documents.push_back(path);
  }
  if (options.pdf) {
    const auto path = options.out / "report.pdf";
    step("building " + path.string() + " with LaTeX");
    build_pdf(options.out / "report.tex", options.out / ".tex-build", path,
              source_date_epoch(data.provenance.last_finished));
    files.documents.push_back(path);
  }
  return files;
}

}  // namespace vaup::report
