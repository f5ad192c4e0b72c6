#include "report/report_writer.hpp"

#include <fmt/core.h>
#include <tbb/parallel_for.h>

#include <iterator>
#include <optional>
#include <regex>
#include <set>
#include <utility>
#include <vector>

#include "base/atomic_file.hpp"
#include "base/owned_file.hpp"
#include "published/published_tables.hpp"
#include "report/latex_build.hpp"
#include "report/markdown_links.hpp"
#include "report/markdown_toc.hpp"
#include "report/report_dataset.hpp"
#include "report/report_model.hpp"
#include "report/template_renderer.hpp"
#include "report/trial_band.hpp"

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
  base::write_file_atomically(out / kMarkerFile, text, base::Dirs::Create);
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

// One rendered document: the article ("report") or its companion.
struct Document {
  std::string name;
  std::string markdown;
  std::string tex;
};

// The line of a LaTeX template where the labels of the other document are declared.
constexpr std::string_view kOtherLabels = "% vaup: the other document's labels";

std::set<std::string> labels_of(const std::string& tex) {
  static const std::regex kLabel(R"(\\label\{([^}]+)\})");
  std::set<std::string> labels;
  for (auto it = std::sregex_iterator(tex.begin(), tex.end(), kLabel); it != std::sregex_iterator();
       ++it)
    labels.insert((*it)[1].str());
  return labels;
}

// Each document's \xref to a label only the other defines becomes a link into the other PDF
// (the preamble's \otherlabel declares it): the line kOtherLabels of each template is
// replaced by the other's labels, sorted, so the bytes depend on the labels alone.
void link_documents(std::string& article, std::string& companion) {
  const auto in_article = labels_of(article);
  const auto in_companion = labels_of(companion);
  const auto declare = [](std::string& tex, const std::set<std::string>& own,
                          const std::set<std::string>& other) {
    const auto at = tex.find(kOtherLabels);
    if (at == std::string::npos) return;
    std::string lines;
    for (const auto& l : other)
      if (!own.count(l)) lines += "\\otherlabel{" + l + "}\n";
    const auto end = tex.find('\n', at);
    tex.replace(at, end == std::string::npos ? tex.size() - at : end - at + 1, lines);
  };
  declare(article, in_article, in_companion);
  declare(companion, in_companion, in_article);
}

// Templates first: a broken one fails before anything is drawn or written. The article and
// its companion render one context; the companion's adds in_companion, which the partials
// both documents share test to show their article or their companion part.
std::vector<Document> render_documents(const ReportModel& model, const ReportOptions& options,
                                       bool latex) {
  nlohmann::ordered_json companion_context = model.context;
  companion_context["in_companion"] = true;
  std::vector<Document> documents;
  for (const auto& [name, context] :
       {std::pair<std::string, const nlohmann::ordered_json*>{"report", &model.context},
        {"companion", &companion_context}}) {
    Document d;
    d.name = name;
    if (options.markdown)
      d.markdown = insert_markdown_toc(
          render_document(options.templates, DocumentFormat::Markdown, *context, name));
    if (latex) d.tex = render_document(options.templates, DocumentFormat::Latex, *context, name);
    documents.push_back(std::move(d));
  }
  if (latex) link_documents(documents[0].tex, documents[1].tex);
  if (options.markdown) {
    // References first (a caption line is left alone), then the captions' anchors.
    auto& article = documents[0].markdown;
    auto& companion = documents[1].markdown;
    const auto in_article = markdown_caption_anchors(article);
    const auto in_companion = markdown_caption_anchors(companion);
    article = anchor_markdown_captions(
        link_markdown_references(article, in_article, in_companion, "companion.md"));
    companion = anchor_markdown_captions(
        link_markdown_references(companion, in_companion, in_article, "report.md"));
  }

  return documents;
}

// Where the report writes, checked before it writes anything: figures/ a folder (never a
// link to one elsewhere), and each file it replaces one it wrote (`listed`). Returns the files
// it writes, relative to the output folder.
std::vector<std::string> checked_targets(const ReportOptions& options,
                                         const std::set<std::string>& listed,
                                         const std::set<fs::path>& drawn,
                                         const std::vector<Document>& documents, bool latex) {
  const fs::path figures = options.out / "figures";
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
  for (const auto& d : documents) {
    if (options.markdown) targets.push_back(d.name + ".md");
    if (latex) targets.push_back(d.name + ".tex");
    if (options.pdf) targets.push_back(d.name + ".pdf");
  }
  for (const auto& t : targets)
    base::check_replaceable(
        options.out / t, [&](const fs::path& p) { return listed.count(t) > 0 && of_its_kind(p); },
        "vaup report (" + (options.out / kMarkerFile).string() + " does not list it)");
  return targets;
}

// Figures of an earlier render the report no longer names: only those the marker lists, and
// only the formats drawn now (a Markdown-only run keeps the PDFs report.tex names). Removed
// from `listed` too, as are listed files no longer there.
void remove_stale_figures(const ReportOptions& options, const std::set<fs::path>& drawn, bool latex,
                          std::set<std::string>& listed) {
  const fs::path figures = options.out / "figures";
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
}

// The documents, each format asked for; the PDFs built last, from the .tex just written.
void write_documents(const ReportOptions& options, const std::vector<Document>& documents,
                     bool latex, long epoch, ReportFiles& files) {
  const auto step = [&](const std::string& what) {
    if (options.progress) options.progress(what);
  };
  for (const auto& d : documents) {
    if (options.markdown) {
      const auto path = options.out / (d.name + ".md");
      base::write_file_atomically(path, d.markdown, base::Dirs::Create);
      files.documents.push_back(path);
    }
    if (latex) {
      const auto path = options.out / (d.name + ".tex");
      base::write_file_atomically(path, d.tex, base::Dirs::Create);
      files.documents.push_back(path);
    }
  }
  if (options.pdf)
    for (const auto& d : documents) {
      const auto path = options.out / (d.name + ".pdf");
      step("building " + path.string() + " with LaTeX");
      build_pdf(options.out / (d.name + ".tex"), options.out / ".tex-build", path, epoch);
      files.documents.push_back(path);
    }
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
  published::Published published;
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

  std::vector<Document> documents = render_documents(model, options, latex);
  ReportFiles files;
  const fs::path figures = options.out / "figures";
  std::set<fs::path> drawn;
  std::vector<std::pair<const FigureJob*, fs::path>> draws;
  for (const auto& job : model.figures)
    for (const auto& ext : figure_extensions(job, options.markdown, latex)) {
      drawn.insert(figures / (job.stem + ext));
      draws.emplace_back(&job, figures / (job.stem + ext));
    }

  std::set<std::string> listed = listed_files(options.out);
  const auto targets = checked_targets(options, listed, drawn, documents, latex);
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
  remove_stale_figures(options, drawn, latex, listed);
  files.figures = static_cast<int>(drawn.size());

  write_documents(options, documents, latex, source_date_epoch(data.provenance.last_finished),
                  files);
  listed.insert(targets.begin(), targets.end());
  write_marker(options.out, listed);
  return files;
}

}  // namespace vaup::report
