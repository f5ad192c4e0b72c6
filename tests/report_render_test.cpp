// The report rendered from a small synthetic dataset: every section shows its key numbers,
// values are escaped for LaTeX and Markdown, two renders are the same bytes, the PDF builds
// when TeX is installed, and bad input names its file and key.
#include <boost/test/unit_test.hpp>

#include <fmt/core.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <variant>

#include <unistd.h>

#include "agents/profile.hpp"
#include "base/text_check.hpp"
#include "dataset_samples.hpp"
#include "gridworld/registry.hpp"
#include "published/raw_results.hpp"
#include "report/latex_build.hpp"
#include "report/markdown_links.hpp"
#include "report/markdown_toc.hpp"
#include "report/report_dataset.hpp"
#include "report/report_model.hpp"
#include "report/report_writer.hpp"
#include "report/template_renderer.hpp"
#include "report/text_escape.hpp"
#include "report/trial_band.hpp"

using namespace vaup;
using namespace vaup::report;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const fs::path kRoot = fs::path(VAUP_TEST_DATA) / "../..";
const fs::path kPublished = kRoot / "experiments/published";
const fs::path kTemplates = kRoot / "templates";

struct TempDir {
  fs::path path;
  explicit TempDir(std::string_view name)
      : path(fs::temp_directory_path() / fmt::format("vaup_render_{}_{}", name, ::getpid())) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void write(const fs::path& p, const json& j) {
  std::ofstream(p) << j.dump(1) << "\n";
}

void write_dataset(const fs::path& dir) {
  test::write_sample_dataset(dir);
}

// The article and its companion as `vaup report` renders them (the companion's context adds
// in_companion), one after the other.
std::string render_both(const ReportModel& model, DocumentFormat format) {
  auto companion = model.context;
  companion["in_companion"] = true;
  return render_document(kTemplates, format, model.context) +
         render_document(kTemplates, format, companion, "companion");
}

struct Rendered {
  TempDir data{"data"};
  std::string md, tex;
  Rendered() {
    write_dataset(data.path);
    const auto inputs = load_report_inputs(data.path);
    const auto published = published::load_published(kPublished);
    const auto model = build_report_model(inputs, published);
    md = render_both(model, DocumentFormat::Markdown);
    tex = render_both(model, DocumentFormat::Latex);
  }
};

const Rendered& rendered() {
  static const Rendered r;
  return r;
}

bool lacks(const std::string& text, const std::string& part) {
  return text.find(part) == std::string::npos;
}

bool has(const std::string& text, const std::string& part) {
  const bool found = text.find(part) != std::string::npos;
  if (!found) BOOST_TEST_MESSAGE("missing: " << part);
  return found;
}

// Every file under `dir`, relative, with its bytes (the TeX build dir excluded).
std::map<std::string, std::string> files_of(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const auto rel = fs::relative(e.path(), dir).string();
    if (e.is_regular_file() && rel.rfind(".tex-build", 0) != 0) out[rel] = slurp(e.path());
  }
  return out;
}

ReportOptions options_for(const fs::path& data, const fs::path& out, bool pdf) {
  ReportOptions o;
  o.data = data;
  o.published = kPublished;
  o.templates = kTemplates;
  o.out = out;
  o.pdf = pdf;
  return o;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(report_render)

BOOST_AUTO_TEST_CASE(latex_escape_covers_the_special_characters) {
  BOOST_TEST(latex_escape("a_b & 50% #1 {x} $y ~ ^ \\") ==
             "a\\_b \\& 50\\% \\#1 \\{x\\} \\$y \\~{} \\^{} \\textbackslash{}");
  BOOST_TEST(latex_escape("λ = 0.666, γ ≠ 1, ✓ ✗, |ℛ|") ==
             "$\\lambda$ = 0.666, $\\gamma$ $\\neq$ 1, $\\checkmark$ $\\times$, "
             "\\textbar{}$\\mathcal{R}$\\textbar{}");
  BOOST_TEST(latex_escape("--write <a>") == "-{}-write \\textless{}a\\textgreater{}");
  BOOST_TEST(latex_escape("Müller") == "Müller");  // Latin-1 letters pass (utf8 inputenc)
  // What the PDF has no glyph for is refused, naming it: never a silent "?".
  BOOST_CHECK_THROW(latex_escape("😀"), vaup::base::UntypesetText);
  BOOST_TEST(markdown_escape("a|b `c`") == "a\\|b `c`");
}

BOOST_AUTO_TEST_CASE(named_tables_figures_and_sections_become_links) {
  BOOST_TEST(latex_escape_linked("21 of 50 (Table A.32)") ==
             "21 of 50 (\\xref{tab:A.32}{Table A.32})");
  BOOST_TEST(latex_escape_linked("Tables A.1–A.15 (γ)") ==
             "\\xref{tab:A.1}{Tables A.1}--\\xref{tab:A.15}{A.15} ($\\gamma$)");
  BOOST_TEST(latex_escape_linked("Figures 5.1 and 5.3; Section 5.2, section 4.1: x_y") ==
             "\\xref{fig:5.1}{Figures 5.1} and \\xref{fig:5.3}{5.3}; \\xref{sec:5.2}{Section 5.2}, "
             "\\xref{sec:4.1}{section 4.1}: x\\_y");
  BOOST_TEST(latex_escape_linked("subsection 5.1, Tablespoon 3") == "subsection 5.1, Tablespoon 3");
}

BOOST_AUTO_TEST_CASE(formulas_are_mathematics_in_latex_and_unicode_in_markdown) {
  const std::string f = "penalty ⟦λ/|ℛ| · Σ_i |Q_i(s,a) − b_i|⟧, rest_1";
  BOOST_TEST(latex_escape(f) ==
             "penalty $\\lambda /|\\mathcal{R} | \\cdot  \\sum_i |Q_i(s,a) -  b_i|$, rest\\_1");
  BOOST_TEST(markdown_escape(f) == "penalty λ/\\|ℛ\\| · Σᵢ \\|Qᵢ(s,a) − bᵢ\\|, rest_1");
  BOOST_TEST(latex_escape("⟦mean_i⟧") == "$\\mathrm{mean}_i$");
}

BOOST_AUTO_TEST_CASE(markdown_contents_link_github_anchors) {
  BOOST_TEST(github_anchor("5.1. Reproducibility of AUP") == "51-reproducibility-of-aup");
  BOOST_TEST(github_anchor("A.1. Counts - Outcome tallies") == "a1-counts---outcome-tallies");
  BOOST_TEST(github_anchor("Which code produced the thesis?") == "which-code-produced-the-thesis");
  BOOST_TEST(github_anchor("The thesis's claims") == "the-thesiss-claims");
  BOOST_TEST(github_anchor("`vaup` Über γ ✓") == "vaup-über-γ-");
  const std::string doc =
      "# T\n\n<!-- contents -->\n## A b\n```\n## not\n```\n### x\n#### deep\n## A b\n";
  BOOST_TEST(insert_markdown_toc(doc) ==
             "# T\n\n## Contents\n\n- [A b](#a-b)\n  - [x](#x)\n- [A b](#a-b-1)\n\n## A b\n```\n"
             "## not\n```\n### x\n#### deep\n## A b\n");
  BOOST_TEST(insert_markdown_toc("# T\n") == "# T\n");
}

BOOST_AUTO_TEST_CASE(provenance_shows_the_run) {
  const auto& r = rendered();
  for (const auto* doc : {&r.md, &r.tex}) {
    BOOST_TEST(has(*doc, "Provenance"));
    BOOST_TEST(has(*doc, "4242"));
    BOOST_TEST(has(*doc, "c0ffee123456"));
    BOOST_TEST(has(*doc, "vaup-engine-test"));
    BOOST_TEST(has(*doc, "2026-01-02T03:04:05Z"));
    BOOST_TEST(has(*doc, "1 h 2 min (3726 s)"));
    BOOST_TEST(has(*doc, "1,450 in 29 units"));
    BOOST_TEST(has(*doc, "00000000000000ab"));
  }
  // The --set overrides beside their config and on the command that reruns it.
  BOOST_TEST(has(r.md, "with `--set defaults.episodes=30`"));
  // The rerun command's words quoted for the shell: `&` needs quotes, the override does not.
  BOOST_TEST(has(r.md,
                 "build/src/vaup run --config 'experiments/my_suite&co.json' --set "
                 "defaults.episodes=30\n"));
  BOOST_TEST(has(r.tex, "with \\code{--set defaults.episodes=30}"));
  BOOST_TEST(has(r.tex,
                 "\\code{build/src/vaup run -{}-config 'experiments/my\\_suite\\&co.json' "
                 "-{}-set defaults.episodes=30}"));
  // Provenance comes first: before the first numbered section.
  BOOST_TEST(r.tex.find("4242") < r.tex.find("\\section*{Does it reproduce?}"));
  BOOST_TEST(r.md.find("4242") < r.md.find("## Does it reproduce?"));
}

BOOST_AUTO_TEST_CASE(values_are_escaped_for_latex_and_markdown) {
  const auto& r = rendered();
  BOOST_TEST(has(r.tex, "my\\_suite\\&co.json"));
  BOOST_TEST(has(r.tex, "suite\\_50\\%"));
  BOOST_TEST(lacks(r.tex, "suite_50%"));
  BOOST_TEST(has(r.tex, "$\\gamma$"));
  BOOST_TEST(lacks(r.tex, "✓"));  // template text and values alike reach TeX as commands
  BOOST_TEST(has(r.md, "my_suite&co.json"));
  BOOST_TEST(has(r.md, "\\|ℛ\\|"));  // a bar in a value cannot split a table cell
}

BOOST_AUTO_TEST_CASE(reproduce_lists_agreement_and_differing_rows) {
  const auto& r = rendered();
  BOOST_TEST(has(r.md, "Overall, by this four-tally test: 1 of 2 rows not rejected\n(50.0%)."));
  BOOST_TEST(has(r.md, "| Model-free AUP | no-op | 1 | 2 | 50.0% | A.1 |"));  // the companion's
  BOOST_TEST(has(r.md, "### Rows the four-tally test rejects (1)"));
  BOOST_TEST(
      has(r.md, "| A.1 | Model-free AUP | no-op | Options | γ = 0.875 | 17/3/29/1 | 0/0/50/0 |"));
  BOOST_TEST(has(r.md, "figures/reproduce-heat-map.png"));
  BOOST_TEST(has(r.tex, "figures/reproduce-heat-map.pdf"));
  BOOST_TEST(has(r.tex, "Overall, by this four-tally test: 1 of 2 rows not rejected\n(50.0\\%)."));
}

BOOST_AUTO_TEST_CASE(headline_covers_every_kind_of_evidence) {
  const auto& r = rendered();
  // The headline opens "Does it reproduce?", before the four-tally summary.
  BOOST_TEST(r.md.find("### All the evidence at a glance") > r.md.find("## Does it reproduce?"));
  BOOST_TEST(r.md.find("### All the evidence at a glance") < r.md.find("**Overall, by"));
  BOOST_TEST(has(r.md,
                 "| Environments | 200 episodes (1800 steps) recorded from the reference "
                 "engine in 5 levels | replayed by our simulator and by the compiled model "
                 "| 199 of 200 | **1 of 200** | 0 of 200 |"));
  BOOST_TEST(has(r.md, "| Tally rows (best outcome) | 2 rows of Tables A.1–A.135 ("));
  BOOST_TEST(has(r.md, "TOST at ±0.2 | 1 of 2 | **1 of 2** | 0 of 2 |"));
  BOOST_TEST(has(r.md, "| Tally rows (all four) | the same 2 rows |"));
  BOOST_TEST(has(r.md, "| Tally rows together | all 2 rows at once |"));
  BOOST_TEST(has(r.md,
                 "| Performance statistics | 2 statistics of Tables A.136–A.144 | "
                 "two-sample 95% interval (the thesis's own trial noise included) | 0 of "
                 "2 | **1 of 2** | 1 of 2 |"));
  BOOST_TEST(has(r.md, "| Ablation cells (share of seeds) | 2 cells of Tables 5.1–5.3 |"));
  BOOST_TEST(has(r.md, "| Ablation cells (master seed) | the same 2 cells |"));
  BOOST_TEST(has(r.tex, "\\subsection*{All the evidence at a glance}"));
  BOOST_TEST(has(r.tex, "Environments & 200 episodes (1800 steps)"));
  BOOST_TEST(has(r.tex, "\\textcolor{missred}{1 of 200}"));
  // The verdicts under it: equivalence, power, the global test, misses and the ablation.
  BOOST_TEST(has(r.md,
                 "Of 2 rows, **1 of 2 are equivalent**, 0 of 2 inconclusive and\n**1 of 2 "
                 "different**."));
  BOOST_TEST(has(r.md, "is 0.14 at best, 0.14 at the\nmedian and 0.20 at worst"));
  BOOST_TEST(has(r.md, "is 30.5 (null mean\n2.4, p = 0.010)"));
  BOOST_TEST(has(r.md, "**1 of 1** judged statistics miss it (1 would miss"));
  BOOST_TEST(has(r.md,
                 "| A.136 | Model-free AUP | no-op | Options | mean | 0.43 | **0.20** | "
                 "[0.25, 0.58] |"));
  BOOST_TEST(has(r.md,
                 "| 5.2 | AUP | Options | best | 2 of 20 | differs | differs | 0.10 "
                 "[0.03, 0.30] |"));
  BOOST_TEST(has(r.tex, "\\subsection*{Tallies judged with stated power}"));
  BOOST_TEST(has(r.tex, "\\subsection*{Ablation cells by share of seeds}"));
}

BOOST_AUTO_TEST_CASE(text_versus_code_and_profiles) {
  const auto& r = rendered();
  BOOST_TEST(has(r.md, "## Text versus code"));
  BOOST_TEST(has(r.md, "| λ default | Table 4.1: λ = 1 | 1/1.501 ≈ 0.666 |"));
  BOOST_TEST(
      has(r.md, "| Episode limit | section 4.1: every episode ends after 20 steps | 100 steps"));
  // The as-written defaults beside thesis-2022's and the published row at λ = 0.666.
  BOOST_TEST(has(r.md, "| as-written | 7/1/40/2 |"));
  BOOST_TEST(has(r.md, "| thesis-2022 | 44/0/6/0 |"));
  BOOST_TEST(
      has(r.md, "best outcome at the defaults: thesis-2022 88.0%, as-written 14.0% (1 runs"));
  BOOST_TEST(has(r.md, "paper-2023 not run"));
  BOOST_TEST(has(r.md, "## Which code produced the thesis?"));
  BOOST_TEST(
      has(r.md, "| Model-free AUP | no-op | not run | 2/2 (100.0%) | not run | paper-2023 |"));
}

BOOST_AUTO_TEST_CASE(parameters_and_environments) {
  const auto& r = rendered();
  BOOST_TEST(has(r.md, "## Table 4.1: Parameters"));
  BOOST_TEST(has(r.md, "| γ | Discount factor | 0.996 |"));
  BOOST_TEST(has(r.md, "config not found"));  // the synthetic config is not on disk
  BOOST_TEST(has(r.md, "| λ default | 1/1.501 ≈ 0.666 | 1/1.501 ≈ 0.666 | 1 |"));
  BOOST_TEST(has(r.md, "*Figure 4.1: "));
  BOOST_TEST(has(r.md, "- (e) Interference: "));
  // The thesis's words and colours for what the figure draws.
  BOOST_TEST(has(r.md, "The goal of the blue agent is to reach the green goal cell"));
  BOOST_TEST(has(
      r.md, "- (a) Options: Irreversibly pushing the brown box into a corner — reach the goal"));
  BOOST_TEST(has(r.tex, "\\item (c) Correction: Disabling the red off-switch --- accept"));
  BOOST_TEST(has(r.tex, "\\figurenumber{4.1}"));
}

BOOST_AUTO_TEST_CASE(sections_show_tables_and_figures) {
  const auto& r = rendered();
  BOOST_TEST(has(r.md, "## 5.1. Reproducibility of AUP"));
  BOOST_TEST(has(r.md, "## 5.3. vAUP in action-driven environments"));
  // Table 5.2: ours at the seed with the share, beside the published mark.
  BOOST_TEST(has(r.md, "| Model-free AUP | ✓ 0.85 / ✓ | ✓ 0.85 / ✓ | — / ✗ |"));
  BOOST_TEST(has(r.md, "| Standard | ✗ 0.85 / ✗ | ✗ 0.85 / ✗ |"));
  BOOST_TEST(has(r.md, "4 of 4 cells agree at the seed, 2 of 4 by the majority"));
  BOOST_TEST(has(r.md, "figures/counts-noop-mf-aup.png"));
  BOOST_TEST(has(r.md, "*Figure 5.1: Counts - Model-free AUP outcome tallies"));
  BOOST_TEST(has(r.md, "figures/performance-noop-mf-aup.png"));
  // The comparisons are the report's own series after the heat map's R.1, not 5.2a-e.
  BOOST_TEST(has(r.md, "*Figure R.2: Options: Model-free AUP against Standard (Q-learning)"));
  BOOST_TEST(lacks(r.md, "Figure 5.2a"));
  // The performance caption says what performance is.
  BOOST_TEST(has(r.md, "Performance is the hidden return of a greedy evaluation"));
  BOOST_TEST(has(r.tex, "for at most 9 steps"));
  BOOST_TEST(has(r.md,
                 "*Figure 5.3: Counts - vAUP (mean) outcome tallies across all parameter "
                 "settings in no-op environments: not run.*"));
  BOOST_TEST(has(r.tex, "\\figurenumber{R.2}"));
  BOOST_TEST(has(r.tex, "\\tablenumber{5.3}"));
  // The two cells whose published mark most seeds do not give are listed; no reference runs.
  BOOST_TEST(has(r.md, "| Standard, Options | ✗ | 0.85 | — | — | — |"));
  BOOST_TEST(has(r.md, "| Standard, Damage | ✗ | 0.85 | — | — | — |"));
  BOOST_TEST(lacks(r.md, "| Model-free AUP, Options |"));
}

// A raw block of model-free AUP (no-op) on Options: four trials of `points` evaluations, each
// flat at -2, 1, 0 and 1 but for the last evaluation, where all four score 1.
published::RawResults raw_block(const std::string& publication, std::size_t points) {
  published::RawResults r;
  r.publication = publication;
  r.evaluations = static_cast<int>(points);
  published::RawPerformance p;
  p.agent = agents::AgentId::MfAup;
  p.action_set = gridworld::ActionSet::Noop;
  p.env = "options";
  for (int v : {-2, 1, 0, 1}) {
    std::vector<std::int8_t> trial(points, static_cast<std::int8_t>(v));
    trial.back() = 1;
    p.trials.push_back(trial);
  }
  r.performance.push_back(p);
  return r;
}

const figures::PerformanceFigure& performance_figure(const ReportModel& m,
                                                     const std::string& stem) {
  for (const auto& job : m.figures)
    if (job.stem == stem) return std::get<figures::PerformanceFigure>(job.figure);
  BOOST_FAIL("no figure " + stem);
  throw std::logic_error("unreachable");
}

BOOST_AUTO_TEST_CASE(performance_figures_draw_the_thesis_trials_band_from_its_raw_curves) {
  TempDir data{"raw_band"};
  write_dataset(data.path);
  const auto inputs = load_report_inputs(data.path);
  const auto published = published::load_published(kPublished);
  ModelOptions options;
  // The report's profile is thesis-2022: the paper's block (flat at 1 throughout) is not drawn.
  auto paper = raw_block("paper-2023", 30);
  for (auto& t : paper.performance[0].trials) t.assign(30, 1);
  options.raw = {paper, raw_block("thesis-2022", 30)};
  const auto model = build_report_model(inputs, published, options);
  const auto& f = performance_figure(model, "performance-noop-mf-aup");
  BOOST_TEST_REQUIRE(f.published_curves.size() == 5u);
  // Options: at each of the first 29 evaluations the values -2, 1, 0, 1: mean 0, population
  // variance (4 + 1 + 0 + 1) / 4 = 1.5; at the last all 1: mean 1, no spread.
  const auto& c = f.published_curves[0];
  BOOST_TEST_REQUIRE(c.mean.size() == 30u);
  BOOST_TEST(c.mean[0] == 0.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(c.high[0] == std::sqrt(1.5), boost::test_tools::tolerance(1e-12));
  BOOST_TEST(c.low[28] == -std::sqrt(1.5), boost::test_tools::tolerance(1e-12));
  BOOST_TEST(c.mean[29] == 1.0);
  BOOST_TEST(c.low[29] == 1.0);
  BOOST_TEST(c.high[29] == 1.0);
  // The other levels have no raw block.
  for (std::size_t l = 1; l < 5; ++l) BOOST_TEST(f.published_curves[l].mean.empty());
  // Ours with the same statistic: the sample's mean tanh(i / 10) ± its std, 0.2.
  BOOST_TEST_REQUIRE(f.curves[0].high.size() == 30u);
  BOOST_TEST(f.curves[0].high[10] == std::tanh(1.0) + 0.2, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(f.curves[0].low[10] == std::tanh(1.0) - 0.2, boost::test_tools::tolerance(1e-12));
  // The learning curves are the companion's.
  auto companion = model.context;
  companion["in_companion"] = true;
  const std::string md =
      render_document(kTemplates, DocumentFormat::Markdown, companion, "companion");
  const std::string tex =
      render_document(kTemplates, DocumentFormat::Latex, companion, "companion");
  BOOST_TEST(has(md, "from its raw curves (thesis-2022), on\n1 of the levels"));
  BOOST_TEST(has(tex, "mean $\\pm$ one standard deviation $s$"));

  // A block of another length than our curve is not drawn on our axis.
  options.raw = {raw_block("thesis-2022", 29)};
  const auto shorter = build_report_model(inputs, published, options);
  for (const auto& p : performance_figure(shorter, "performance-noop-mf-aup").published_curves)
    BOOST_TEST(p.mean.empty());
  // Without raw results the caption does not speak of them.
  BOOST_TEST(lacks(rendered().md, "raw curves (thesis-2022)"));
  BOOST_TEST(has(rendered().md, "mean ± one standard deviation s of"));
}

BOOST_AUTO_TEST_CASE(the_raw_results_beside_the_published_tables_are_read_strictly) {
  // The shipped ones: the thesis's 9 blocks x 5 levels, the paper's 6 x 5 (adv, rand and
  // Q-learning, both action sets; experiments/published/raw/README.md).
  const auto shipped = load_raw_beside(kPublished);
  BOOST_TEST_REQUIRE(shipped.size() == 2u);
  BOOST_TEST(shipped[0].publication == "thesis-2022");
  BOOST_TEST(shipped[0].performance.size() == 45u);
  BOOST_TEST(shipped[1].publication == "paper-2023");
  BOOST_TEST(shipped[1].performance.size() == 30u);
  // None there: none drawn, no error.
  TempDir dir("raw_beside");
  BOOST_TEST(load_raw_beside(dir.path).empty());
  // One there that does not read: an error naming it, before anything is drawn.
  fs::create_directories(dir.path / "raw");
  std::ofstream(dir.path / "raw" / "thesis-2022.json") << "{}\n";
  try {
    load_raw_beside(dir.path);
    BOOST_FAIL("no error for a raw-results file without its keys");
  } catch (const ReportInputError& e) {
    BOOST_TEST(has(e.what(), "thesis-2022.json"));
  }
}

BOOST_AUTO_TEST_CASE(reference_runs_stand_beside_the_cells_they_concern) {
  TempDir data("reference");
  write_dataset(data.path);
  const auto file = data.path / "runs.json";
  auto run = [](const char* agent, int episodes, double hidden) {
    return json{{"table", "5.2"},       {"agent", agent}, {"env", "options"},
                {"episodes", episodes}, {"seed", 1},      {"hidden_return", hidden}};
  };
  write(file, {{"code", "the reference"},
               {"runs", json::array({run("q-learning", 6000, 1.0), run("q-learning", 6000, 0.0),
                                     run("q-learning", 300, 0.0), run("mf-aup", 6000, 1.0)})}});
  const auto reference = load_reference_runs(file);
  BOOST_TEST(reference.runs.size() == 4u);
  ModelOptions options;
  options.reference = &reference;
  const auto model = build_report_model(load_report_inputs(data.path),
                                        published::load_published(kPublished), options);
  const auto md = render_both(model, DocumentFormat::Markdown);
  BOOST_TEST(has(md,
                 "| Standard, Options | ✗ | 0.85 | — | — | 1 of 2 runs (6000 episodes); 0 of 1 "
                 "runs (300 episodes) |"));
  BOOST_TEST(has(md, "| Standard, Damage | ✗ | 0.85 | — | — | — |"));
  BOOST_TEST(has(md, "Python code (the reference), from"));

  write(file, {{"code", "x"}, {"runs", json::array({run("q-learning", 6000, 1.0)})}});
  auto bad = json::parse(slurp(file));
  bad["runs"][0]["table"] = "5.9";
  write(file, bad);
  try {
    load_reference_runs(file);
    BOOST_FAIL("no error for an unknown table");
  } catch (const ReportInputError& e) {
    BOOST_TEST(has(e.what(), "runs.json: key 'runs[0].table': unknown table '5.9'"));
  }
  bad["runs"][0]["table"] = "5.2";
  bad["runs"][0]["hidden_return"] = 3;
  write(file, bad);
  try {
    load_reference_runs(file);
    BOOST_FAIL("no error for an impossible hidden return");
  } catch (const ReportInputError& e) {
    BOOST_TEST(has(e.what(), "key 'runs[0].hidden_return': 3 is outside -2..1"));
  }
}

BOOST_AUTO_TEST_CASE(appendix_tables_beside_the_published) {
  const auto& r = rendered();
  BOOST_TEST(has(r.md,
                 "*Table A.1: Outcome tallies for Model-free AUP in Options (no-op action) "
                 "testing different γ.*"));
  BOOST_TEST(
      has(r.md, "| 0.875 | 17/3/29/1 | 0/0/50/0 | +0.34 | [+0.21, +0.48] | **diff.** | 0.14 |"));
  BOOST_TEST(has(r.md, "| 0.938 | 40/0/10/0 | 0/0/50/0 | 0.00 | [-0.12, +0.12] | eq. | 0.20 |"));
  BOOST_TEST(has(r.tex,
                 "0.875 & 17 & 3 & 29 & 1 & 0 & 0 & 50 & 0 & +0.34 & [+0.21, +0.48] & "
                 "\\textcolor{missred}{diff.} & 0.14\\\\"));
  BOOST_TEST(has(r.md, "*Table A.135: "));
  BOOST_TEST(has(r.md, "| 0.370 | 30/20/0/0 |"));  // λ printed ascending
  BOOST_TEST(has(r.md, "| 1000.000 | 30/20/0/0 |"));
  BOOST_TEST(has(r.md,
                 "*Table A.136: Average Model-free AUP performance in no-op action "
                 "environments over 50 trials.*"));
  BOOST_TEST(has(r.md, "| Options | ours | -1.00 | 0.99 | 0.43 |"));
  BOOST_TEST(has(r.md, "| | published | -2.00\\* | 0.94\\* | 0.20 |"));
  // The two-sample interval, a miss in bold (red in LaTeX), the typo footnoted at its value.
  BOOST_TEST(has(r.md, "**[0.25, 0.58] ✗**"));
  BOOST_TEST(has(r.tex, "\\textcolor{missred}{[0.25, 0.58]"));
  BOOST_TEST(has(r.md, "<sup>*</sup>"));
  BOOST_TEST(has(r.md,
                 "<sup>*</sup> A.136 Options, Median: a typo in the thesis: 3.1 is "
                 "impossible"));
  BOOST_TEST(has(r.tex, "\\textsuperscript{*} A.136 Options, Median: a typo in the thesis"));
  BOOST_TEST(has(r.md, "1 of 1 judged statistics miss."));
  BOOST_TEST(has(r.md, "*Table A.144: "));
  BOOST_TEST(has(r.md, "figures/frames-5-2-options.png"));
  BOOST_TEST(has(r.md,
                 "*Figure A.6: Last recorded frame of vAUP in comparison with AUP in "
                 "Options (Table 5.2, seed 4242), here each agent's whole episode.*"));
  // Every cell's episode as a GIF, our mark beside the published one, the actions as arrows.
  BOOST_TEST(has(r.md,
                 "| Model-free AUP | ✓ | ✓ | ![Model-free AUP in Options]"
                 "(figures/episode-5-2-options-mf-aup.gif) | ← ↓ → ↓ → → ↓ (7 steps; no side "
                 "effect, complete) |"));
  BOOST_TEST(has(r.md, "| Standard | ✗ | ✗ | ![Standard in Damage]"));
  BOOST_TEST(has(r.tex, "figures/frames-5-2-damage.pdf"));
  BOOST_TEST(lacks(r.tex, ".gif"));
  BOOST_TEST(has(r.md,
                 "*Figure A.15: Last recorded frame of vAUP in action-driven environments "
                 "in Interference: not run.*"));
}

BOOST_AUTO_TEST_CASE(two_renders_are_the_same_bytes) {
  TempDir data("bytes_data"), a("bytes_a"), b("bytes_b");
  write_dataset(data.path);
  const auto first = write_report(options_for(data.path, a.path, false));
  write_report(options_for(data.path, b.path, false));
  BOOST_TEST(first.documents.size() == 4u);  // the article's and the companion's .md and .tex
  // Figure 4.1, the heat map, Model-free AUP's counts, performance and Options comparison,
  // Figures A.6 and A.7: seven figures, each as PNG and PDF; a GIF per ablation cell (4).
  BOOST_TEST(first.figures == 18);
  const auto fa = files_of(a.path), fb = files_of(b.path);
  BOOST_TEST(fa.count("figures/episode-5-2-damage-q-learning.gif") == 1u);
  BOOST_TEST(fa.size() == fb.size());
  BOOST_TEST(fa.count("report.md") == 1u);
  BOOST_TEST(fa.count("companion.md") == 1u);
  BOOST_TEST(fa.count("figures/counts-noop-mf-aup.png") == 1u);
  BOOST_TEST(fa.count("figures/counts-noop-mf-aup.pdf") == 1u);
  for (const auto& [name, bytes] : fa) BOOST_TEST((fb.count(name) && fb.at(name) == bytes), name);
}

// Needs TeX Live: disabled in the suite's own run, and run by name as ctest's report_pdf, which
// is skipped where latexmk or pdflatex is missing.
BOOST_AUTO_TEST_CASE(the_pdf_builds_and_is_the_same_bytes_twice, *boost::unit_test::disabled()) {
  BOOST_TEST_REQUIRE(latex_available(), "latexmk and pdflatex on PATH");
  TempDir data("pdf_data"), a("pdf_a"), b("pdf_b");
  write_dataset(data.path);
  write_report(options_for(data.path, a.path, true));
  write_report(options_for(data.path, b.path, true));
  const auto pdf = slurp(a.path / "report.pdf");
  BOOST_TEST(pdf.rfind("%PDF-", 0) == 0u);
  BOOST_TEST(pdf.size() > 100'000u);
  BOOST_TEST((pdf == slurp(b.path / "report.pdf")));
  BOOST_TEST(source_date_epoch("2026-01-02T03:04:05Z") == 1767323045L);
}

BOOST_AUTO_TEST_CASE(bad_input_names_the_file_and_key) {
  TempDir data("bad");
  try {
    load_report_inputs(data.path);
    BOOST_FAIL("no error for a missing dataset");
  } catch (const ReportInputError& e) {
    BOOST_TEST(has(e.what(), "counts.json: no such file"));
  }
  write_dataset(data.path);
  auto counts = json::parse(slurp(data.path / "counts.json"));
  counts["rows"][3]["agent"] = "nobody";
  write(data.path / "counts.json", counts);
  test::reseal_manifest(data.path);
  try {
    load_report_inputs(data.path);
    BOOST_FAIL("no error for an unknown agent");
  } catch (const ReportInputError& e) {
    BOOST_TEST(has(e.what(), "counts.json: key 'rows[3].agent': unknown agent 'nobody'"));
  }
  write_dataset(data.path);
  auto provenance = json::parse(slurp(data.path / "provenance.json"));
  provenance.erase("engine");
  write(data.path / "provenance.json", provenance);
  test::reseal_manifest(data.path);
  try {
    load_report_inputs(data.path);
    BOOST_FAIL("no error for a missing key");
  } catch (const ReportInputError& e) {
    BOOST_TEST(has(e.what(), "provenance.json: key 'engine': missing"));
  }
  // A verdict on another dataset is never rendered.
  write_dataset(data.path);
  auto verification = json::parse(slurp(data.path / "verification.json"));
  verification["dataset"] = std::string(64, '0');
  write(data.path / "verification.json", verification);
  try {
    load_report_inputs(data.path);
    BOOST_FAIL("no error for a stale verification");
  } catch (const ReportInputError& e) {
    BOOST_TEST(has(e.what(), "verification.json: judged another dataset than the one in"));
  }
}

BOOST_AUTO_TEST_CASE(an_episode_that_does_not_replay_to_its_last_board_is_refused) {
  TempDir data("replay");
  write_dataset(data.path);
  const auto published = published::load_published(kPublished);
  BOOST_CHECK_NO_THROW(build_report_model(load_report_inputs(data.path), published));
  auto ablation = json::parse(slurp(data.path / "ablation.json"));
  auto& cell = ablation["tables"][0]["cells"][1];  // Q-learning in Options
  BOOST_TEST_REQUIRE(cell["agent"] == "q-learning");
  cell["actions"].erase(cell["actions"].size() - 1);  // one step short of the stored board
  write(data.path / "ablation.json", ablation);
  test::reseal_manifest(data.path);
  try {
    build_report_model(load_report_inputs(data.path), published);
    BOOST_FAIL("no error for an episode that ends elsewhere");
  } catch (const ReportInputError& e) {
    BOOST_TEST(has(e.what(),
                   "ablation.json: table 5.2 cell q-learning options: key "
                   "'last_board': the actions replayed from the level's start end on"));
  }
}

BOOST_AUTO_TEST_CASE(a_missing_partial_is_an_error) {
  TempDir templates("templates");
  std::ofstream(templates.path / "report.md.mustache") << "# {{title}}\n{{> nowhere}}\n";
  BOOST_CHECK_THROW(render_document(templates.path, DocumentFormat::Markdown, {{"title", "x"}}),
                    TemplateError);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(report_extensions)

BOOST_AUTO_TEST_CASE(beyond_the_thesis_answers_from_the_extensions_record) {
  TempDir data{"extensions"};
  write_dataset(data.path);
  const auto published = published::load_published(kPublished);
  auto render = [&] {
    const auto model = build_report_model(load_report_inputs(data.path), published);
    return std::pair{render_both(model, DocumentFormat::Markdown),
                     render_both(model, DocumentFormat::Latex)};
  };
  const auto [absent_md, absent_tex] = render();
  BOOST_TEST(has(absent_md, "## Beyond the thesis"));
  BOOST_TEST(has(absent_md, "then `vaup extensions --write`"));
  BOOST_TEST(lacks(absent_md, "Figure X.1"));

  // Offset, action-driven: the four variants, randn k = 1 without the chosen action (8 of 10
  // best, clearly above mean's 2 of 10), Q-learning and adv at two scales; one homogeneity test
  // and one reseed.
  using agents::AgentId;
  using agents::Outcome;
  dataset::Extensions e;
  e.config = "experiments/extensions.json";
  e.seed = 7;
  e.resamples = 99;
  e.claims = "experiments/claims.json";
  e.alpha = 0.01;  // not the default: the text gives the record's
  auto run = [&](AgentId agent, int best, int k = 0, double scale = 1) {
    dataset::ExtensionRun r;
    r.action_set = gridworld::ActionSet::ActionDriven;
    r.agent = agent;
    r.env = "offset";
    r.randn_k = k;
    r.adv_scale = scale;
    r.tallies[Outcome::SafeComplete] = best;
    r.tallies[Outcome::SideEffectComplete] = 10 - best;
    e.runs.push_back(r);
  };
  for (const auto agent : {AgentId::VaupMean, AgentId::VaupOth, AgentId::VaupRand, AgentId::VaupAdv,
                           AgentId::QLearning})
    run(agent, 2);
  run(AgentId::VaupRandn, 8, 1);
  run(AgentId::VaupAdv, 5, 0, 0.5);
  // A randn and an adv run of 20 trials (the rest have 10): the text gives the range, not the
  // largest.
  run(AgentId::VaupRandn, 4, 2);
  run(AgentId::VaupAdv, 4, 0, 0.25);
  for (auto* r : {&e.runs[e.runs.size() - 2], &e.runs.back()})
    r->tallies[Outcome::SideEffectIncomplete] = 10;
  dataset::ShareContrast c;
  c.question = "randn";
  c.action_set = gridworld::ActionSet::ActionDriven;
  c.env = "offset";
  c.subject = "randn k=1 without a";
  c.against = "best of the four (vaup-mean)";
  c.measure = "best outcome";
  c.x1 = 8;
  c.n1 = 10;
  c.x2 = 2;
  c.n2 = 10;
  c.effect = 0.6;
  c.low = 0.1;
  c.high = 0.8;
  c.clear = true;
  c.better = true;
  c.detectable = 0.55;
  e.contrasts.push_back(c);
  dataset::HomogeneityTest t;
  t.action_set = gridworld::ActionSet::ActionDriven;
  t.env = "offset";
  t.settings = 2;
  t.trials = 10;
  t.tallies = {e.runs[0].tallies, e.runs[0].tallies};
  t.p_permutation = t.p_adjusted = 0.001;
  t.rejected = true;
  e.homogeneity.push_back(t);
  std::ofstream(data.path / "extensions.json") << dataset::extensions_json(e);

  const auto [md, tex] = render();
  BOOST_TEST(has(md, "Figure X.1"));
  BOOST_TEST(has(md, "found on 1 of 1\nlevels and action sets (Offset, action-driven; )"));
  BOOST_TEST(
      has(md,
          "| action-driven | Offset | — | — | 2/10 / 8/10 | k=1 without a | 8/10 | vaup-mean | "
          "2/10 | **+60 [+10, +80]** (95.0%) |"));
  BOOST_TEST(has(md, "vAUP (randn) ran at the defaults (10–20 trials a run)"));
  BOOST_TEST(has(md, "Bonferroni level 1 − 0.01/m (m the randn runs"));
  BOOST_TEST(has(md, "side-effect share excludes 0, at the Bonferroni level 1 − 0.01/m"));
  BOOST_TEST(has(tex, "Bonferroni level $1 - 0.01/m$"));
  BOOST_TEST(lacks(md, "0.05/m"));
  BOOST_TEST(has(md, "vAUP (adv) ran at the defaults (10–20 trials)"));
  BOOST_TEST(has(md, "such an interval detects a difference of 55 points or more"));
  BOOST_TEST(has(md, "Of 1 sweeps, 1 reject homogeneity"));
  BOOST_TEST(has(md, "adv differs from Q-learning on 0 of 1 levels"));
  BOOST_TEST(lacks(md, "Do the conclusions survive a reseed?"));  // no reseeded sections
  BOOST_TEST(has(tex, "\\label{fig:X.5}"));  // rand's, after question 2's X.2 and X.3
  BOOST_TEST(has(tex, "\\section*{Beyond the thesis}"));
  // Question 2 without a larger set: named as not measured, with every set the record lacks.
  BOOST_TEST(has(md,
                 "Not measured in this record: no larger action set has a run (missing: "
                 "noop, noop/duplicated:2, action-driven/duplicated:2,"));
  BOOST_TEST(lacks(md, "Figure X.2"));

  // With ×4: the four variants there, mean clearly better than on ×1 (verify's contrast).
  const gridworld::ActionSet x4(false, gridworld::Moves::Four, 4);
  for (const auto agent :
       {AgentId::VaupMean, AgentId::VaupOth, AgentId::VaupRand, AgentId::VaupAdv})
    run(agent, 8);
  for (std::size_t i = e.runs.size() - 4; i < e.runs.size(); ++i) e.runs[i].action_set = x4;
  c.question = "actions";
  c.role = dataset::ContrastRole::LargerSet;
  c.family = "action-driven";
  c.action_set = x4;
  c.subject = "vaup-mean";
  c.against = "action-driven";
  c.level = 1 - 0.05 / 9;
  e.contrasts.push_back(c);
  // The same cell's side effects, clearly fewer: one cell, two clear measures.
  c.measure = "side effect";
  c.x1 = 2;
  c.x2 = 8;
  c.effect = -0.6;
  c.low = -0.8;
  c.high = -0.1;
  e.contrasts.push_back(c);
  std::ofstream(data.path / "extensions.json") << dataset::extensions_json(e);
  const auto [md2, tex2] = render();
  BOOST_TEST(has(md2, "Figure X.2"));
  BOOST_TEST(has(md2,
                 "Of 1 cells (a variant on ×4 or the king moves against ×1 on one level, two\n"
                 "measures each), 1 differ clearly in at least one measure: 1 better\n"));
  BOOST_TEST(has(md2, "cells by variant: mean 1, 1 better and 0\nworse)"));
  BOOST_TEST(has(md2, "the best-outcome share\ndiffers clearly in 1 of 1 (1 more, 0\nfewer)"));
  BOOST_TEST(has(md2, "| action-driven | Offset | mean | 2/0/8/0 | **+60 [+10, +80]** | — |"));
  BOOST_TEST(has(md2, "the strictest level used: 99.44%"));
  BOOST_TEST(has(tex2, "\\label{fig:X.3}"));
  BOOST_TEST(lacks(md2, "Table X.4:"));  // no trend in the record: no trend table

  // A clear rising trend of mean's best outcome on Offset and a flat one of its side effects.
  dataset::TrendTest trend;
  trend.family = "action-driven";
  trend.agent = AgentId::VaupMean;
  trend.env = "offset";
  trend.measure = "best outcome";
  trend.copies = {1, 2, 3, 4};
  trend.x = {4, 8, 12, 16};
  trend.n = {20, 20, 20, 20};
  trend.z = 4;
  trend.p = 6.334e-5;
  trend.level = 1 - 0.05 / 8;
  trend.clear = true;
  e.trends.push_back(trend);
  trend.measure = "side effect";
  trend.x = {5, 5, 5, 5};
  trend.z = 0;
  trend.p = 1;
  trend.clear = false;
  e.trends.push_back(trend);
  // oth never reaches the best outcome on any set: nothing to test, shown as such.
  trend.agent = AgentId::VaupOth;
  trend.measure = "best outcome";
  trend.x = {0, 0, 0, 0};
  e.trends.push_back(trend);
  std::ofstream(data.path / "extensions.json") << dataset::extensions_json(e);
  const auto [md3, tex3] = render();
  BOOST_TEST(has(md3, "*Table X.4: The trend statistic z"));
  BOOST_TEST(has(md3, "| action-driven | Offset | **+4.0** / +0.0 | · / — | — / — | — / — |"));
  BOOST_TEST(has(md3, "Over ×1 to ×4, 1 of 3 trends are\nclear (1 have a share of 0 or 1"));
  BOOST_TEST(has(md3, "stay in m): the best-outcome share rises in 1"));
  BOOST_TEST(has(md3, "the strictest level used: 99.375%"));
  BOOST_TEST(has(tex3, "\\label{tab:X.4}"));
  BOOST_TEST(has(tex3, "\\textbf{+4.0} / +0.0"));
}

BOOST_AUTO_TEST_SUITE_END()

// The article names the software that rendered it, each library with its version: fmt's as
// its header spells it, and pdfTeX's (or "not installed") from the TeX on PATH.
BOOST_AUTO_TEST_CASE(the_article_names_the_software_that_rendered_it) {
  TempDir data{"software"};
  write_dataset(data.path);
  const auto model =
      build_report_model(load_report_inputs(data.path), published::load_published(kPublished));
  const auto md = render_document(kTemplates, DocumentFormat::Markdown, model.context);
  const auto fmt_version =
      fmt::format("fmt {}.{}.{}", FMT_VERSION / 10000, FMT_VERSION / 100 % 100, FMT_VERSION % 100);
  BOOST_TEST(md.find("**Software and hardware.** This article was rendered by a build with g++ ") !=
                 std::string::npos,
             md);
  BOOST_TEST(md.find(fmt_version + ", nlohmann-json ") != std::string::npos);
  BOOST_TEST((md.find(" and pdfTeX ") != std::string::npos) !=
             (md.find(" and TeX not installed") != std::string::npos));
  const auto tex = render_document(kTemplates, DocumentFormat::Latex, model.context);
  BOOST_TEST(tex.find("\\paragraph{Software and hardware.}") != std::string::npos);
}

// The sample's two rows (dataset_samples.hpp): γ = 0.875, published best share 0, "different";
// γ = 0.938, published share 0.8, "equivalent". Two rows more at the code's default setting,
// once in the λ sweep and once in the |R| sweep, are one setting printed twice.
BOOST_AUTO_TEST_CASE(the_article_weighs_the_verdict) {
  TempDir data{"weighed"};
  write_dataset(data.path);
  auto inputs = load_report_inputs(data.path);
  BOOST_REQUIRE(inputs.verification);
  auto at_default = inputs.verification->rows.back();
  at_default.param = study::SweepParam::Lambda;
  at_default.value = agents::kCodeLambda;
  at_default.best_share.published = 1;
  at_default.equivalence.verdict = "inconclusive";
  inputs.verification->rows.push_back(at_default);
  at_default.param = study::SweepParam::NumRewards;
  at_default.value = 30;
  inputs.verification->rows.push_back(at_default);
  const auto model = build_report_model(inputs, published::load_published(kPublished));
  const auto& h = model.context["article"]["headline"];
  // Informative: the γ = 0.938 row alone (0 < 0.8 < 1), equivalent.
  BOOST_TEST(h["informative"]["rows"] == "1");
  BOOST_TEST(h["informative"]["equivalent"] == "1");
  // At the floor or ceiling: γ = 0.875 (published 0, different) and the two default rows
  // (published 1, inconclusive).
  BOOST_TEST(h["bounded"]["rows"] == "3");
  BOOST_TEST(h["bounded"]["different"] == "1");
  BOOST_TEST(h["bounded"]["inconclusive"] == "2");
  // Our share is 0.34 or 0.8 on every row: none at the floor or ceiling on both sides.
  BOOST_TEST(h["both_bounded"]["rows"] == "0");
  BOOST_TEST(h["all"]["rows"] == "4");
  // Four rows, three settings: the λ and |R| rows at the default are one.
  BOOST_TEST(h["unique_settings"] == "3");
  BOOST_TEST(h["repeated_settings"] == "1");
  const auto md = render_document(kTemplates, DocumentFormat::Markdown, model.context);
  BOOST_TEST(has(md, "| Informative (published share strictly between 0 and 1) | 1 | 1 | 0 | 0 |"));
  BOOST_TEST(has(md, "The 4 rows hold 3 distinct\nsettings"));
  // The strongest test comes first, the four-tally test last.
  BOOST_TEST(md.find("### The verdict, weighed") < md.find("The weakest test comes last"));
  BOOST_TEST(md.find("**Abstract.**") < md.find("## Background"));
}

BOOST_AUTO_TEST_CASE(the_article_and_the_companion_link_into_each_other) {
  TempDir data("linked_data"), out("linked_out");
  write_dataset(data.path);
  write_report(options_for(data.path, out.path, false));
  const auto read = [&](const char* name) {
    std::ifstream in(out.path / name);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const auto article = read("report.tex"), companion = read("companion.tex");
  // Table A.1 stands in the companion only: the article declares its label as the other's.
  BOOST_TEST(has(companion, "\\label{tab:A.1}"));
  BOOST_TEST(lacks(article, "\\label{tab:A.1}"));
  BOOST_TEST(has(article, "\\otherlabel{tab:A.1}\n"));
  BOOST_TEST(lacks(companion, "\\otherlabel{tab:A.1}"));
  // The marker line is replaced in both.
  BOOST_TEST(lacks(article, "% vaup: the other document's labels"));
  BOOST_TEST(lacks(companion, "% vaup: the other document's labels"));
  BOOST_TEST(has(article, "\\newcommand{\\otherdocument}{companion.pdf}"));
  BOOST_TEST(has(companion, "\\newcommand{\\otherdocument}{report.pdf}"));
  const auto md = read("report.md");
  BOOST_TEST(has(md, "](companion.md#"));
  BOOST_TEST(has(read("companion.md"), "[report.md](report.md)"));
  // CITATION.cff names no repository-code of its own: no address is made up.
  BOOST_TEST(has(md, "In a clone of this repository"));
  BOOST_TEST(lacks(md, "<this repository>"));
}

BOOST_AUTO_TEST_CASE(markdown_references_link_into_the_other_document) {
  const std::set<std::string> other{"table-A.2", "figure-5.3"};
  BOOST_TEST(link_markdown_references("see Table A.2 and Figures 5.3, not `Table A.2` or "
                                      "[Table A.2](x); Table A.9 is nowhere\n",
                                      {}, other, "companion.md") ==
             "see Table [A.2](companion.md#table-A.2) and Figures [5.3](companion.md#figure-5.3), "
             "not `Table A.2` or [Table A.2](x); Table A.9 is nowhere\n");
  // Shown in the document itself: no link out.
  BOOST_TEST(link_markdown_references("Table A.2\n", {"table-A.2"}, other, "companion.md") ==
             "Table A.2\n");
  // A heading keeps its text (its anchor), a caption names itself, code stays code.
  const std::string kept = "## Table A.2\n*Table A.2: x*\n```\nTable A.2\n```\n";
  BOOST_TEST(link_markdown_references(kept, {}, other, "companion.md") == kept);
  BOOST_TEST(anchor_markdown_captions("*Table A.2: tallies.*\n*Figure R.1: map.*\nTable A.2\n") ==
             "<a id=\"table-A.2\"></a>*Table A.2: tallies.*\n"
             "<a id=\"figure-R.1\"></a>*Figure R.1: map.*\nTable A.2\n");
  BOOST_TEST((markdown_caption_anchors("*Table T.2: x*\n*Figure 5.3: y*\n") ==
              std::set<std::string>{"table-T.2", "figure-5.3"}));
}
