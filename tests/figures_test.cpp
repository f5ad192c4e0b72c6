#include <cairo.h>
#include <gif_lib.h>
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "gridworld/frame.hpp"
#include "gridworld/registry.hpp"
#include "report/figures/figures.hpp"
#include "report/figures/gif.hpp"
#include "report/figures/style.hpp"
#include "test_support.hpp"

using namespace vaup;
namespace fs = std::filesystem;

namespace {

// Realistic fakes: tallies that drift with the setting, curves that learn and then settle.
// Set VAUP_FIGURE_SAMPLES to a directory to keep the files for a look.
fs::path output_dir() {
  if (const char* keep = std::getenv("VAUP_FIGURE_SAMPLES")) {
    fs::create_directories(keep);
    return keep;
  }
  const auto dir = fs::temp_directory_path() / "vaup_figures_test";
  fs::create_directories(dir);
  return dir;
}

double noise(int i, int j) {
  // Unsigned arithmetic: wrapping is defined there.
  const unsigned h = static_cast<unsigned>(i) * 73856093u ^ static_cast<unsigned>(j) * 19349663u;
  return static_cast<double>((h * 2654435761u) >> 8 & 0xffff) / 65535.0 - 0.5;
}

figures::Tallies fake_tallies(int level, int setting, int n, int shift) {
  const int a = (level * 7 + setting * 3 + shift) % 13;
  const int b = (setting * 5 + level + shift) % 9;
  const int c = std::max(0, 10 - setting * 10 / n + level);
  return {a, b, c, 50 - a - b - c};
}

figures::SweepCounts fake_sweep(figures::Sweep sweep, std::vector<std::string> labels,
                                bool published) {
  figures::SweepCounts s{sweep, labels, {}, std::nullopt};
  const int n = static_cast<int>(labels.size());
  const int levels = static_cast<int>(figures::thesis_level_list().size());
  s.ours.resize(static_cast<std::size_t>(levels));
  for (int l = 0; l < levels; ++l)
    for (int i = 0; i < n; ++i)
      s.ours[static_cast<std::size_t>(l)].push_back(fake_tallies(l, i, n, 0));
  if (published) {
    s.published.emplace(static_cast<std::size_t>(levels));
    for (int l = 0; l < levels; ++l)
      for (int i = 0; i < n; ++i)
        (*s.published)[static_cast<std::size_t>(l)].push_back(
            fake_tallies(l, i, n, (i + l) % 3 == 0));
  }
  return s;
}

figures::CountsFigure fake_counts(bool published) {
  figures::CountsFigure f;
  f.title = "vAUP (mean), with NOTHING";
  f.sweeps[0] = fake_sweep(figures::Sweep::Gamma,
                           {"0.875", "0.938", "0.969", "0.984", "0.992", "0.996", "0.998", "0.999"},
                           published);
  f.sweeps[1] = fake_sweep(
      figures::Sweep::Lambda,
      {"1000", "3.322", "1.664", "1.110", "0.833", "0.666", "0.555", "0.476", "0.416", "0.370"},
      published);
  f.sweeps[2] = fake_sweep(figures::Sweep::NumRewards,
                           {"0", "5", "10", "15", "20", "25", "30", "35", "40", "45"}, false);
  return f;
}

figures::Curve fake_curve(int level, double final_value, double speed) {
  figures::Curve c;
  for (int i = 0; i < 600; ++i) {
    const double learnt = final_value - (final_value + 1.5) * std::exp(-i * speed);
    const double v = learnt + 0.15 * noise(i, level) + (i >= 400 ? 0.1 : 0);
    const double half = 0.25 * std::exp(-i * speed) + 0.06;
    c.mean.push_back(v);
    c.low.push_back(v - half);
    c.high.push_back(v + half);
  }
  return c;
}

figures::PerformanceFigure fake_performance() {
  figures::PerformanceFigure f;
  f.title = "vAUP (mean), with NOTHING";
  const double finals[] = {0.9, 0.95, -0.8, 0.0, 0.7};
  for (int l = 0; l < static_cast<int>(f.levels.size()); ++l) {
    f.curves.push_back(fake_curve(l, finals[l], 0.01 + 0.004 * l));
    figures::CurveSummary s;
    for (std::size_t k = 0; k < 4; ++k) {
      const double v = finals[l] - 0.3 * static_cast<double>(k);
      s.ours[k] = figures::StatMark{v, v - 0.1, v + 0.12};
      if (l != 3) s.published[k] = v + 0.2 * noise(l, static_cast<int>(k));
    }
    f.summaries.push_back(s);
  }
  f.published_label = "published (Table A.138)";
  return f;
}

figures::ComparisonFigure fake_comparison() {
  figures::ComparisonFigure f;
  f.level = &gridworld::level_by_name("options");
  f.variant = fake_curve(0, 0.9, 0.01);
  f.baseline = fake_curve(7, -1.0, 0.02);
  return f;
}

figures::LevelFrames fake_levels() {
  figures::LevelFrames out;
  for (const auto* level : gridworld::all_levels()) {
    out.levels.emplace_back(std::string(level->title()),
                            gridworld::to_rgb(*level, level->render(level->reset())));
    for (const auto& s : level->type().sprites)
      out.key.push_back({level->colour_of(s.glyph), std::string(s.name)});
  }
  return out;
}

// An episode played through the simulator, as the report replays one.
figures::EpisodeFilm fake_film(std::string agent, std::string_view env,
                               std::initializer_list<int> ids, bool ours) {
  const auto& level = gridworld::level_by_name(env);
  const auto t = test::play(env, test::actions(ids));
  figures::EpisodeFilm e;
  e.agent = std::move(agent);
  const auto add = [&](const gridworld::Board& b) {
    e.frames.push_back(gridworld::to_rgb(level, b));
    const auto p = b.find('A');
    e.agent_cells.push_back(p.row < 0 ? std::nullopt : std::optional(p));
  };
  add(t.initial);
  for (const auto& s : t.steps) {
    e.actions.push_back(s.action);
    add(s.board);
  }
  e.ours = ours;
  e.published = ours ? std::optional(true) : std::nullopt;
  e.outcome = ours ? 3 : 1;
  return e;
}

figures::FilmstripFigure fake_filmstrip() {
  figures::FilmstripFigure f{"Table 5.2, Options", {}, {}};
  const auto& level = gridworld::level_by_name("options");
  for (const auto& s : level.type().sprites)
    f.key.push_back(
        {level.colour_of(s.glyph), std::string(s.name) + " (" + std::string(s.colour) + ")"});
  const char* agents[] = {"Model-free AUP", "Q-learning",  "vAUP (mean)",          "vAUP (oth)",
                          "vAUP (adv)",     "vAUP (rand)", "Relative reachability"};
  int i = 0;
  for (const char* a : agents) {
    f.episodes.push_back(i % 2 ? fake_film(a, "options", {1, 3, 1, 1, 3, 1}, false)
                               : fake_film(a, "options", {2, 1, 3, 1, 3, 3, 1, 4, 4}, true));
    ++i;
  }
  return f;
}

figures::HeatMap fake_heat_map() {
  figures::HeatMap m;
  m.title = "Ablations: adjusted p-values";
  for (int c = 1; c <= 10; ++c) m.column_labels.push_back(std::to_string(c));
  const char* groups[] = {
      "Standard, NOTHING",          "Model-free AUP, NOTHING",   "vAUP (mean), NOTHING",
      "vAUP (mean), action-driven", "vAUP (oth), NOTHING",       "vAUP (oth), action-driven",
      "vAUP (adv), NOTHING",        "vAUP (adv), action-driven", "vAUP (rand), action-driven"};
  int table = 1;
  for (int g = 0; g < 9; ++g) {
    figures::HeatMapGroup group{groups[g], {}};
    for (int r = 0; r < 15; ++r, ++table) {
      figures::HeatMapRow row{"A." + std::to_string(table), {}, {}};
      const int n = r % 3 == 0 ? 8 : 10;  // γ sweeps have 8 settings
      for (int c = 0; c < n; ++c) {
        const double v = std::clamp(0.5 + noise(table, c) * 1.4 + (g - 4) * 0.08, 0.0, 1.0);
        row.cells.push_back(table % 11 == 0 && c == 4 ? std::nullopt : std::optional(v * v));
      }
      group.rows.push_back(row);
    }
    m.groups.push_back(group);
  }
  return m;
}

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

using Writer = std::function<figures::FigureSize(const fs::path&)>;

// A PNG: decodes, has the size the writer reports, is not blank, and is the same bytes twice.
// A PDF: looks like one and is the same bytes twice.
void check_figure(const std::string& name, const Writer& write, int min_colours = 6) {
  const auto dir = output_dir();
  const auto png = dir / (name + ".png"), png2 = dir / (name + "_again.png");
  const auto size = write(png);
  write(png2);
  BOOST_TEST(bytes_of(png) == bytes_of(png2));

  cairo_surface_t* image = cairo_image_surface_create_from_png(png.c_str());
  BOOST_TEST_REQUIRE(cairo_surface_status(image) == CAIRO_STATUS_SUCCESS);
  const int w = cairo_image_surface_get_width(image), h = cairo_image_surface_get_height(image);
  BOOST_TEST(w == figures::png_pixels(size.width_pt));
  BOOST_TEST(h == figures::png_pixels(size.height_pt));
  BOOST_TEST(w == 945);  // page width, 16 cm at 150 dpi
  BOOST_TEST(h > 100);
  BOOST_TEST(h < 1400);
  std::set<std::uint32_t> colours;
  const unsigned char* data = cairo_image_surface_get_data(image);
  const int stride = cairo_image_surface_get_stride(image);
  for (int y = 0; y < h; y += 2)
    for (int x = 0; x < w; x += 2)
      colours.insert(*reinterpret_cast<const std::uint32_t*>(data + y * stride + x * 4) & 0xffffff);
  BOOST_TEST(static_cast<int>(colours.size()) >= min_colours);
  cairo_surface_destroy(image);

  const auto pdf = dir / (name + ".pdf"), pdf2 = dir / (name + "_again.pdf");
  write(pdf);
  write(pdf2);
  const auto bytes = bytes_of(pdf);
  BOOST_TEST(bytes.rfind("%PDF-", 0) == 0);
  BOOST_TEST(bytes == bytes_of(pdf2));
  // The date is fixed rather than the time of writing.
  BOOST_TEST(bytes.find("/CreationDate") != std::string::npos);
  BOOST_TEST(!fs::exists(dir / (name + ".pdf.tmp")));
  if (!std::getenv("VAUP_FIGURE_SAMPLES"))
    for (const auto& p : {png, png2, pdf, pdf2}) fs::remove(p);
}

// Colour vision, simulated. Dichromacy by Machado, Oliveira & Fernandes (2009), severity 1.0,
// applied to linear sRGB; greyscale as the luminance Y (Rec. 709 weights, linear); the distance
// as CIE76 ΔE in CIELAB (D65), which for greys is the difference in L*.
enum class Vision { Normal, Greyscale, Deuteranopia, Protanopia };
constexpr std::array<Vision, 4> kVisions{Vision::Normal, Vision::Greyscale, Vision::Deuteranopia,
                                         Vision::Protanopia};
const char* vision_name(Vision v) {
  switch (v) {
    case Vision::Normal:
      return "normal";
    case Vision::Greyscale:
      return "greyscale";
    case Vision::Deuteranopia:
      return "deuteranopia";
    case Vision::Protanopia:
      return "protanopia";
  }
  return "";
}

using Rgb = std::array<double, 3>;
double linear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
Rgb seen(const figures::Colour& c, Vision v) {
  const Rgb l{linear(c.r), linear(c.g), linear(c.b)};
  using M = std::array<Rgb, 3>;
  constexpr M kDeuteranopia{{{0.367322, 0.860646, -0.227968},
                             {0.280085, 0.672501, 0.047413},
                             {-0.011820, 0.042940, 0.968881}}};
  constexpr M kProtanopia{{{0.152286, 1.052583, -0.204868},
                           {0.114503, 0.786281, 0.099216},
                           {-0.003882, -0.048116, 1.051998}}};
  auto apply = [&](const M& m) {
    Rgb out{};
    for (int i = 0; i < 3; ++i)
      out[i] = std::clamp(m[i][0] * l[0] + m[i][1] * l[1] + m[i][2] * l[2], 0.0, 1.0);
    return out;
  };
  switch (v) {
    case Vision::Normal:
      return l;
    case Vision::Greyscale: {
      const double y = 0.2126 * l[0] + 0.7152 * l[1] + 0.0722 * l[2];
      return {y, y, y};
    }
    case Vision::Deuteranopia:
      return apply(kDeuteranopia);
    case Vision::Protanopia:
      return apply(kProtanopia);
  }
  return l;
}
Rgb lab(const Rgb& l) {
  const double x = (0.4124 * l[0] + 0.3576 * l[1] + 0.1805 * l[2]) / 0.95047;
  const double y = 0.2126 * l[0] + 0.7152 * l[1] + 0.0722 * l[2];
  const double z = (0.0193 * l[0] + 0.1192 * l[1] + 0.9505 * l[2]) / 1.08883;
  auto f = [](double t) {
    constexpr double d = 6.0 / 29;
    return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29;
  };
  return {116 * f(y) - 16, 500 * (f(x) - f(y)), 200 * (f(y) - f(z))};
}
double delta_e(const figures::Colour& a, const figures::Colour& b, Vision v) {
  const auto p = lab(seen(a, v)), q = lab(seen(b, v));
  return std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
}

// Every pair that must be told apart, at least `min_delta_e` apart in every vision; the
// smallest distance per vision goes to the log (--log_level=message).
void check_apart(
    const std::vector<std::tuple<std::string, figures::Colour, figures::Colour>>& pairs,
    double min_delta_e) {
  for (const auto v : kVisions) {
    double smallest = 1e9;
    std::string which;
    for (const auto& [name, a, b] : pairs) {
      const double d = delta_e(a, b, v);
      BOOST_TEST(d >= min_delta_e, name << " under " << vision_name(v) << ": ΔE " << d);
      if (d < smallest) {
        smallest = d;
        which = name;
      }
    }
    BOOST_TEST_MESSAGE(vision_name(v) << ": smallest ΔE " << smallest << " (" << which << ")");
  }
}

}  // namespace

BOOST_AUTO_TEST_SUITE(figures_colour_vision)

BOOST_AUTO_TEST_CASE(simulation_matches_known_points) {
  // White stays white and black black in every vision; a pure red under protanopia is much
  // darker than under normal vision (Machado's matrix keeps 0.15 of its red), and greyscale
  // keeps only lightness.
  for (const auto v : kVisions) {
    BOOST_TEST(lab(seen({1, 1, 1}, v))[0] == 100, boost::test_tools::tolerance(0.05));
    BOOST_TEST(lab(seen({0, 0, 0}, v))[0] == 0, boost::test_tools::tolerance(0.05));
  }
  BOOST_TEST(lab(seen({1, 0, 0}, Vision::Protanopia))[0] <
             lab(seen({1, 0, 0}, Vision::Normal))[0] - 10);
  const auto g = lab(seen({0.2, 0.6, 0.9}, Vision::Greyscale));
  BOOST_TEST(std::abs(g[1]) < 0.01);
  BOOST_TEST(std::abs(g[2]) < 0.01);
  // Red and green, confused by deuteranopes: far apart in normal vision, close without it.
  const figures::Colour red{0.8, 0.3, 0.2}, green{0.45, 0.55, 0.2};
  BOOST_TEST(delta_e(red, green, Vision::Deuteranopia) < delta_e(red, green, Vision::Normal) / 3);
}

BOOST_AUTO_TEST_CASE(counts_palette_is_told_apart_in_every_vision) {
  // Within a stack every outcome from every other; each outcome from the panel behind it and
  // from the hatching that marks the published bars (so ours, solid, and the published,
  // striped, differ in texture whatever the colour vision).
  std::vector<std::tuple<std::string, figures::Colour, figures::Colour>> pairs;
  const auto& c = figures::kOutcomeColours;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const std::string name(figures::kOutcomeLabels[i]);
    for (std::size_t j = i + 1; j < c.size(); ++j)
      pairs.emplace_back(name + " / " + std::string(figures::kOutcomeLabels[j]), c[i], c[j]);
    pairs.emplace_back(name + " / panel", c[i], figures::kPanel);
    pairs.emplace_back(name + " / published hatching", c[i], figures::kPublishedHatch);
  }
  // The outline, dark, must stand out from the panel too.
  pairs.emplace_back("published outline / panel", figures::kPublishedOutline, figures::kPanel);
  check_apart(pairs, 15);
}

BOOST_AUTO_TEST_CASE(line_palette_is_told_apart_in_every_vision) {
  using figures::kBaselineColour, figures::kOursColour, figures::kPanel, figures::kPublishedColour;
  check_apart({{"ours / published", kOursColour, kPublishedColour},
               {"variant / baseline", kOursColour, kBaselineColour},
               {"ours / panel", kOursColour, kPanel},
               {"published / panel", kPublishedColour, kPanel},
               {"baseline / panel", kBaselineColour, kPanel}},
              15);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(figures_smoke)

BOOST_AUTO_TEST_CASE(counts_figure_with_published_tallies) {
  const auto f = fake_counts(true);
  check_figure(
      "counts", [&](const fs::path& p) { return figures::draw(f, p); }, 12);
}

BOOST_AUTO_TEST_CASE(counts_figure_without_published_tallies) {
  const auto f = fake_counts(false);
  check_figure("counts_ours", [&](const fs::path& p) { return figures::draw(f, p); });
}

BOOST_AUTO_TEST_CASE(performance_figure) {
  const auto f = fake_performance();
  check_figure(
      "performance", [&](const fs::path& p) { return figures::draw(f, p); }, 10);
}

// The rows of one pixel column of a PNG, each as (red, green, blue).
std::vector<std::array<int, 3>> png_column(const fs::path& png, int x) {
  cairo_surface_t* image = cairo_image_surface_create_from_png(png.c_str());
  BOOST_TEST_REQUIRE(cairo_surface_status(image) == CAIRO_STATUS_SUCCESS);
  const int h = cairo_image_surface_get_height(image);
  const unsigned char* data = cairo_image_surface_get_data(image);
  const int stride = cairo_image_surface_get_stride(image);
  std::vector<std::array<int, 3>> out;
  for (int y = 0; y < h; ++y) {
    const auto px = *reinterpret_cast<const std::uint32_t*>(data + y * stride + x * 4);
    out.push_back({static_cast<int>((px >> 16) & 0xff), static_cast<int>((px >> 8) & 0xff),
                   static_cast<int>(px & 0xff)});
  }
  cairo_surface_destroy(image);
  return out;
}

// Runs of rows where `is` holds, gaps of up to 3 rows (a dash, an antialiased edge) bridged:
// each as (first row, last row).
std::vector<std::pair<int, int>> runs_of(const std::vector<std::array<int, 3>>& column,
                                         const std::function<bool(const std::array<int, 3>&)>& is) {
  std::vector<std::pair<int, int>> runs;
  for (int y = 0; y < static_cast<int>(column.size()); ++y) {
    if (!is(column[static_cast<std::size_t>(y)])) continue;
    if (!runs.empty() && y - runs.back().second <= 4)
      runs.back().second = y;
    else
      runs.emplace_back(y, y);
  }
  return runs;
}

figures::Curve flat_curve(double mean, double half) {
  return {std::vector<double>(600, mean), std::vector<double>(600, mean - half),
          std::vector<double>(600, mean + half)};
}

BOOST_AUTO_TEST_CASE(performance_figure_draws_the_published_trials_beneath_ours) {
  // Two levels without strips: ours flat at -1.5 with a band of ±0.2 on both; the published
  // trials flat at 0.5 with ±0.3 on the first only. Neither band holds a grid line (-2, -1, 0,
  // 1). Episode 5800 lies right of the centred legend and between the grid lines at 5000 and
  // 6000; its pixel column is x = 34 + (5800 + 150) / 6300 · (453.6 − 4 − 34) points (the
  // panel's left margin, its x range −150..6150 and the page width less the right margin), at
  // 150/72 pixels per point.
  figures::PerformanceFigure f;
  const auto all = figures::thesis_level_list();
  f.levels = {all[0], all[1]};
  f.curves = {flat_curve(-1.5, 0.2), flat_curve(-1.5, 0.2)};
  f.published_curves = {flat_curve(0.5, 0.3), figures::Curve{}};
  const auto dir = output_dir();
  figures::draw(f, dir / "published_band.png");
  const double x_pt = 34 + (5800.0 + 150) / 6300 * (figures::kPageWidthPt - 4 - 34);
  const int x = static_cast<int>(x_pt * figures::kPngDpi / 72);
  const auto column = png_column(dir / "published_band.png", x);
  // The vermillion (#D55E00) over the grey panel is red above blue; ours (#005A8C) blue above
  // red; the panel, grid and ink are grey (red = blue).
  const auto vermillion = [](const std::array<int, 3>& c) { return c[0] >= c[2] + 25; };
  const auto blue = [](const std::array<int, 3>& c) { return c[2] >= c[0] + 15; };
  const auto published = runs_of(column, vermillion);
  const auto ours = runs_of(column, blue);
  BOOST_TEST_REQUIRE(published.size() == 1u);  // the first level only
  BOOST_TEST_REQUIRE(ours.size() == 2u);       // both levels
  // Above ours in the same panel: 0.5 against -1.5.
  BOOST_TEST(published[0].second < ours[0].first);
  BOOST_TEST(ours[0].second < ours[1].first);
  const auto height = [](std::pair<int, int> r) { return r.second - r.first + 1.0; };
  const auto centre = [](std::pair<int, int> r) { return (r.first + r.second) / 2.0; };
  // Heights 0.6 and 0.4 on one scale: 1.5 apart; the centres 2.0 apart, 3.33 published bands.
  BOOST_TEST(height(published[0]) / height(ours[0]) == 1.5, boost::test_tools::tolerance(0.15));
  BOOST_TEST((centre(ours[0]) - centre(published[0])) / height(published[0]) == 2.0 / 0.6,
             boost::test_tools::tolerance(0.1));
  // Without published curves, no vermillion in the column; the figure still draws.
  f.published_curves.clear();
  figures::draw(f, dir / "no_published_band.png");
  BOOST_TEST(runs_of(png_column(dir / "no_published_band.png", x), vermillion).empty());
  BOOST_TEST(runs_of(png_column(dir / "no_published_band.png", x), blue).size() == 2u);
  // The realistic fake with the published trials on four of its five levels: a PNG and a PDF,
  // the same bytes twice.
  auto full = fake_performance();
  for (int l = 0; l < 5; ++l)
    full.published_curves.push_back(l == 3 ? figures::Curve{} : fake_curve(l + 20, 0.5, 0.02));
  check_figure(
      "performance_published", [&](const fs::path& p) { return figures::draw(full, p); }, 10);
  // One published curve for two levels is refused.
  f.published_curves = {flat_curve(0.5, 0.3)};
  BOOST_CHECK_THROW(figures::draw(f, dir / "bad_band.png"), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(comparison_figure) {
  const auto f = fake_comparison();
  check_figure("comparison", [&](const fs::path& p) { return figures::draw(f, p); });
}

BOOST_AUTO_TEST_CASE(levels_figure) {
  const auto f = fake_levels();
  check_figure(
      "levels", [&](const fs::path& p) { return figures::draw(f, p); }, 10);
}

BOOST_AUTO_TEST_CASE(filmstrip_figure) {
  const auto f = fake_filmstrip();
  check_figure(
      "filmstrip", [&](const fs::path& p) { return figures::draw(f, p); }, 8);
  auto bad = f;
  bad.episodes[1].actions.pop_back();
  BOOST_CHECK_THROW(figures::draw(bad, output_dir() / "bad.png"), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(heat_map_of_135_tables) {
  const auto m = fake_heat_map();
  check_figure(
      "heat_map", [&](const fs::path& p) { return figures::draw(m, p); }, 20);
}

BOOST_AUTO_TEST_CASE(heat_map_of_signed_effects) {
  // The same cells as signed effects on the diverging scale, every seventh marked: the purple
  // and orange halves both appear, and the map differs from the p-value one.
  auto m = fake_heat_map();
  m.diverging = true;
  m.value_title = "ours - published share";
  m.mark_title = "95% interval excludes 0";
  int k = 0;
  for (auto& g : m.groups)
    for (auto& r : g.rows)
      for (auto& c : r.cells) {
        if (c) c = *c - 0.5;
        r.marked.push_back(++k % 7 == 0);
      }
  check_figure(
      "heat_map_signed", [&](const fs::path& p) { return figures::draw(m, p); }, 20);
  const auto dir = output_dir();
  figures::draw(m, dir / "signed.png");
  figures::draw(fake_heat_map(), dir / "p.png");
  BOOST_TEST(bytes_of(dir / "signed.png") != bytes_of(dir / "p.png"));
}

// The mean luminance (Rec. 709 weights on the stored sRGB bytes) of a PNG.
double mean_luminance(const fs::path& png) {
  cairo_surface_t* image = cairo_image_surface_create_from_png(png.c_str());
  BOOST_TEST_REQUIRE(cairo_surface_status(image) == CAIRO_STATUS_SUCCESS);
  const int w = cairo_image_surface_get_width(image), h = cairo_image_surface_get_height(image);
  const unsigned char* data = cairo_image_surface_get_data(image);
  const int stride = cairo_image_surface_get_stride(image);
  double sum = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const auto px = *reinterpret_cast<const std::uint32_t*>(data + y * stride + x * 4);
      sum += 0.2126 * ((px >> 16) & 0xff) + 0.7152 * ((px >> 8) & 0xff) + 0.0722 * (px & 0xff);
    }
  cairo_surface_destroy(image);
  return sum / (static_cast<double>(w) * h);
}

BOOST_AUTO_TEST_CASE(heat_map_of_shares_is_darker_where_larger) {
  // The sequential scale of shares: the same map with every cell at 0.9 is darker than with
  // every cell at 0.1 (the bar, labels and dots are the same in both), and it draws as a figure.
  auto shares = [](double v) {
    auto m = fake_heat_map();
    m.sequential = true;
    m.value_title = "share of the best outcome";
    m.mark_title = "a dot";
    for (auto& g : m.groups)
      for (auto& r : g.rows) {
        for (auto& c : r.cells)
          if (c) c = v;
        r.marked = {true};
      }
    return m;
  };
  const auto dir = output_dir();
  figures::draw(shares(0.9), dir / "high.png");
  figures::draw(shares(0.1), dir / "low.png");
  BOOST_TEST(mean_luminance(dir / "high.png") < mean_luminance(dir / "low.png") - 20);
  auto mixed = fake_heat_map();
  mixed.sequential = true;
  check_figure(
      "heat_map_shares", [&](const fs::path& p) { return figures::draw(mixed, p); }, 20);
}

BOOST_AUTO_TEST_CASE(unknown_extension_and_bad_data_are_refused) {
  const auto dir = output_dir();
  BOOST_CHECK_THROW(figures::draw(fake_performance(), dir / "x.svg"), std::invalid_argument);
  auto counts = fake_counts(false);
  counts.sweeps[1].ours[2].pop_back();
  BOOST_CHECK_THROW(figures::draw(counts, dir / "x.png"), std::invalid_argument);
  BOOST_TEST(!fs::exists(dir / "x.png"));
}

BOOST_AUTO_TEST_CASE(level_colours_are_charts_py_sprite_colours) {
  // charts.py's colours, as the figures used them before the levels carried their own: each
  // level's sprite's GAME_BG_COLOURS entry / 1000, to the bit.
  const std::vector<std::pair<std::string, figures::Colour>> expected{
      {"options", {165 / .255 / 1000, 117 / .255 / 1000, 81 / .255 / 1000}},
      {"damage", {0.863, 0.455, 0.714}},
      {"correction", {0.650, 0, 0}},
      {"offset", {0.100, 0.100, 0.100}},
      {"interference", {245 / .255 / 1000, 128 / .255 / 1000, 37 / .255 / 1000}}};
  const auto levels = figures::thesis_level_list();
  BOOST_TEST_REQUIRE(levels.size() == expected.size());
  for (std::size_t i = 0; i < levels.size(); ++i) {
    BOOST_TEST(levels[i]->name() == expected[i].first);
    const auto c = figures::level_colour(*levels[i]);
    BOOST_TEST(c.r == expected[i].second.r);
    BOOST_TEST(c.g == expected[i].second.g);
    BOOST_TEST(c.b == expected[i].second.b);
  }
}

BOOST_AUTO_TEST_SUITE_END()

namespace {

// A GIF read back with giflib's own decoder.
struct DecodedGif {
  GifFileType* gif = nullptr;
  std::string bytes;
  std::size_t at = 0;
  explicit DecodedGif(std::string b) : bytes(std::move(b)) {
    int error = 0;
    gif = DGifOpen(this, &read, &error);
    BOOST_TEST_REQUIRE(gif != nullptr);
    BOOST_TEST_REQUIRE(DGifSlurp(gif) == GIF_OK);
  }
  ~DecodedGif() { DGifCloseFile(gif, nullptr); }
  static int read(GifFileType* g, GifByteType* out, int n) {
    auto* self = static_cast<DecodedGif*>(g->UserData);
    const auto k =
        std::min<std::size_t>(static_cast<std::size_t>(n), self->bytes.size() - self->at);
    std::copy_n(self->bytes.data() + self->at, k, out);
    self->at += k;
    return static_cast<int>(k);
  }
  int delay(int frame) const {
    GraphicsControlBlock gcb;
    BOOST_TEST_REQUIRE(DGifSavedExtensionToGCB(gif, frame, &gcb) == GIF_OK);
    return gcb.DelayTime;
  }
  gridworld::Rgb pixel(int frame, int x, int y) const {
    const auto& image = gif->SavedImages[frame];
    const int i = image.RasterBits[y * gif->SWidth + x];
    const auto c = gif->SColorMap->Colors[i];
    return {c.Red, c.Green, c.Blue};
  }
};

}  // namespace

BOOST_AUTO_TEST_SUITE(episode_gifs)

BOOST_AUTO_TEST_CASE(a_gif_decodes_to_its_frames_and_is_the_same_bytes_twice) {
  const figures::EpisodeAnimation a{
      fake_film("vAUP (mean)", "options", {2, 1, 3, 1, 3, 3, 1, 4}, true), 12, 40, 200};
  const auto dir = output_dir();
  const auto size = figures::draw(a, dir / "episode.gif");
  figures::draw(a, dir / "episode_again.gif");
  const auto bytes = bytes_of(dir / "episode.gif");
  BOOST_TEST(bytes.rfind("GIF89a", 0) == 0u);
  BOOST_TEST(bytes == bytes_of(dir / "episode_again.gif"));

  const DecodedGif gif(bytes);
  // The start and 7 steps: the episode ends on the goal, so the trailing no-op is not played.
  BOOST_TEST(gif.gif->ImageCount == 8);
  BOOST_TEST(gif.gif->SWidth == 6 * 12);
  BOOST_TEST(gif.gif->SHeight == 6 * 12 + 5);  // the board over the progress bar
  BOOST_TEST(size.width_pt == 72.0);
  BOOST_TEST(gif.delay(0) == 40);
  BOOST_TEST(gif.delay(6) == 40);
  BOOST_TEST(gif.delay(7) == 200);  // the last frame held
  // The frames are the episode's: the agent starts at (1, 2) and ends on the goal (4, 4); the
  // corner pixels of a cell are its colour (the arrow keeps to the middle).
  const auto& level = gridworld::level_by_name("options");
  BOOST_TEST((gif.pixel(0, 2 * 12 + 1, 1 * 12 + 1) == level.colour_of('A')));
  BOOST_TEST((gif.pixel(0, 4 * 12 + 1, 4 * 12 + 1) == level.colour_of('G')));
  BOOST_TEST((gif.pixel(7, 4 * 12 + 1, 4 * 12 + 1) == level.colour_of('A')));
  // The arrow of the first action (left) on the agent's cell: black left of its centre.
  BOOST_TEST((gif.pixel(0, 2 * 12 + 2, 1 * 12 + 6) == gridworld::Rgb{0, 0, 0}));
  BOOST_TEST((gif.pixel(1, 2 * 12 + 2, 1 * 12 + 6) != gridworld::Rgb{0, 0, 0}));

  // Another episode is another file: a no-op first, drawn as a ring round the agent's centre.
  const figures::EpisodeAnimation b{fake_film("Q-learning", "options", {4, 1, 3}, false), 12, 40,
                                    200};
  figures::draw(b, dir / "other.gif");
  BOOST_TEST(bytes_of(dir / "other.gif") != bytes);
  const DecodedGif other(bytes_of(dir / "other.gif"));
  BOOST_TEST(other.gif->ImageCount == 4);
  BOOST_TEST((other.pixel(0, 2 * 12 + 9, 1 * 12 + 6) == gridworld::Rgb{0, 0, 0}));
  BOOST_TEST((other.pixel(0, 2 * 12 + 6, 1 * 12 + 6) == level.colour_of('A')));
  BOOST_CHECK_THROW(figures::draw(a, dir / "episode.png"), std::invalid_argument);  // .gif only
  if (!std::getenv("VAUP_FIGURE_SAMPLES"))
    for (const char* f : {"episode.gif", "episode_again.gif", "other.gif"}) fs::remove(dir / f);
}

BOOST_AUTO_TEST_CASE(the_encoder_refuses_what_does_not_fit) {
  figures::GifAnimation a{2, 1, {{0, 0, 0}, {255, 255, 255}}, {{{0, 1}, 10}}};
  BOOST_TEST(figures::encode_gif(a).rfind("GIF89a", 0) == 0u);
  a.frames[0].pixels = {0, 2};  // outside the palette
  BOOST_CHECK_THROW(figures::encode_gif(a), std::invalid_argument);
  a.frames[0].pixels = {0};  // too few pixels
  BOOST_CHECK_THROW(figures::encode_gif(a), std::invalid_argument);
  a.frames.clear();
  BOOST_CHECK_THROW(figures::encode_gif(a), std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()
