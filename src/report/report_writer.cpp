#include "report/report_writer.hpp"

#include <fmt/core.h>
#include <tbb/parallel_for.h>

#include <iterator>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "base/owned_file.hpp"
#include "published/published_tables.hpp"
#include "report/latex_build.hpp"
#include "report/markdown_toc.hpp"
#include "report/report_dataset.hpp"
#include "report/report_model.hpp"
#include "report/template_renderer.hpp"
#include "report/trial_band.hpp"
#include "study/result_store.hpp"

namespace vaup::report {

namespace fs = std::filesystem;

namespace {

// OUT/.vaup-report: every file `vaup report` wrote into OUT, one path a line below its title.
// A file is replaced or removed only when listed there and of the kind its name says; any
// other file where the report writes is the user's, and the report refuses it, naming it.
constexpr std::string_view kMarkerFile = ".vaup-report";
constexpr std::string_view kMarkerTitle =
    "# Written by `vaup report`: the files it wrote here, which it alone replaces or removes.";

// The names the marker in `out` lists; none when there is no marker. A marker that is not
// vaup's (a link, a directory, other content) is refused: it would vouch for anything.
std::set<std::string> listed_files(const fs::path& out) {
  const auto path = out / kMarkerFile;
  std::set<std::string> names;
  if (base::entry_kind(path) == base::EntryKind::Absent) return names;
  const auto text = base::read_head(path, std::size_t{1} << 20);
  if (!text || !text->starts_with(kMarkerTitle))
    throw base::ForeignFile(path.string() + ": " + base::entry_description(path) +
                            " not written by vaup report; vaup replaces only files it wrote: "
                            "move it away or choose another --out");
  std::size_t at = text->find('\n');
  while (at != std::string::npos && at + 1 < text->size()) {
    const auto end = text->find('\n', at + 1);
    const auto line = text->substr(at + 1, end == std::string::npos ? end : end - at - 1);
    if (!line.empty() && line.find("..") == std::string::npos && line.front() != '/')
      names.insert(line);
    at = end;
  }
  return names;
}

void write_marker(const fs::path& out, const std::set<std::string>& names) {
  std::string text(kMarkerTitle);
  text += '\n';
  for (const auto& n : names) text += n + '\n';
  study::write_atomically(out / kMarkerFile, text);
}

// Whether the bytes at `path` are of the kind its extension names (a figure vaup draws, a
// document it renders).
bool of_its_kind(const fs::path& path) {
  const auto ext = path.extension().string();
  const auto head = base::read_head(path, 8);
  if (!head) return false;
  if (ext == ".png") return head->starts_with("\x89PNG");
  if (ext == ".pdf") return head->starts_with("%PDF");
  if (ext == ".gif") return head->starts_with("GIF8");
  return ext == ".md" || ext == ".tex";
}

}  // namespace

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
  const ReportModel model = build_report_model(
      data, published,
      {options.config_path, reference ? &*reference : nullptr, options.rendered_commit,
       options.rendered_dirty, options.data.string(), load_raw_beside(options.published)});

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
  std::set<fs::path> drawn;
  std::vector<std::pair<const FigureJob*, fs::path>> draws;
  for (const auto& job : model.figures)
    for (const auto& ext : figure_extensions(job, options.markdown, latex)) {
      drawn.insert(figures / (job.stem + ext));
      draws.emplace_back(&job, figures / (job.stem + ext));
    }

  // Where the report writes, checked before it writes anything: figures/ a folder (never a
  // link to one elsewhere), and each file it replaces one it wrote.
  std::set<std::string> listed = listed_files(options.out);
  const auto figures_kind = base::entry_kind(figures);
  if (figures_kind != base::EntryKind::Absent && figures_kind != base::EntryKind::Directory)
    throw base::ForeignFile(figures.string() + ": " + base::entry_description(figures) +
                            "; vaup report writes its figures only into a folder of its own: "
                            "move it away or choose another --out");
  if (const auto build = options.out / ".tex-build";
      options.pdf && base::entry_kind(build) != base::EntryKind::Absent &&
      base::entry_kind(build) != base::EntryKind::Directory)
    throw base::ForeignFile(build.string() + ": " + base::entry_description(build) +
                            "; the PDF is built only in a folder of vaup's own");
  std::vector<std::string> targets;
  for (const auto& d : drawn) targets.push_back(d.lexically_relative(options.out).string());
  if (options.markdown) targets.emplace_back("report.md");
  if (latex) targets.emplace_back("report.tex");
  if (options.pdf) targets.emplace_back("report.pdf");
  for (const auto& t : targets)
    base::check_replaceable(
        options.out / t, [&](const fs::path& p) { return listed.count(t) > 0 && of_its_kind(p); },
        "vaup report (" + (options.out / kMarkerFile).string() + " does not list it)");
  // Listed before they are written: a render killed midway leaves no file of its own unlisted.
  listed.insert(targets.begin(), targets.end());
  write_marker(options.out, listed);
  fs::create_directories(figures);
  // Told once the inputs are read, the templates rendered and the places checked, so bad input
  // stays one line.
  step(options.data.string() + " read and the text rendered; drawing " +
       std::to_string(draws.size()) + " figure files into " + figures.string());
  // Each file on its own surface and task (PNG compression is most of the time); the bytes of
  // a figure do not depend on which thread draws it.
  tbb::parallel_for(std::size_t{0}, draws.size(),
                    [&](std::size_t i) { write_figure(*draws[i].first, draws[i].second); });
  // Figures of an earlier render the report no longer names: only those the marker lists, and
  // only the formats drawn now (a Markdown-only run keeps the PDFs report.tex names).
  for (auto it = listed.begin(); it != listed.end();) {
    const fs::path path = options.out / *it;
    const auto ext = path.extension();
    const bool stale =
        path.parent_path() == figures && !drawn.count(path) &&
        (((ext == ".png" || ext == ".gif") && options.markdown) || (ext == ".pdf" && latex));
    if (stale) base::remove_if_ours(path, of_its_kind);
    it = stale || base::entry_kind(path) == base::EntryKind::Absent ? listed.erase(it)
                                                                    : std::next(it);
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
  listed.insert(targets.begin(), targets.end());
  write_marker(options.out, listed);
  return files;
}

}  // namespace vaup::report
