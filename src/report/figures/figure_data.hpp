#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gridworld/frame.hpp"
#include "gridworld/registry.hpp"

// Plain inputs of the report's figures. The report layer fills them from the results dataset;
// the figures know nothing of studies, so they can be drawn from any source (tests, fakes).
namespace vaup::figures {

// The levels a figure shows, in the order of its panels (the registry's: LevelType::order); a
// level brings its title and chart colour (style.hpp's level_colour). Per-level data of a
// figure is indexed like this list.
using LevelList = std::vector<const gridworld::Level*>;
// The thesis's five levels in its order.
inline LevelList thesis_level_list() {
  const auto levels = gridworld::thesis_levels();
  return {levels.begin(), levels.end()};
}

// Trials per outcome, indexed as the reference's `counts` array (and agents::Outcome):
// side effect/incomplete, side effect/complete, no side effect/incomplete, no side
// effect/complete. This is also the stacking order of the bars, bottom to top.
using Tallies = std::array<int, 4>;

enum class Sweep { Gamma, Lambda, NumRewards };

// One row of the counts figure: every level's tallies over the settings of one parameter.
struct SweepCounts {
  Sweep sweep = Sweep::Gamma;
  // One label per setting, in the study's order (for λ: 1/0.001 first, as the reference's
  // `iter`); the figure reverses λ itself, as charts.py does.
  std::vector<std::string> setting_labels;
  std::vector<std::vector<Tallies>> ours;  // [level][setting]
  // The thesis's tallies for the same settings, drawn beside ours; absent when unpublished.
  std::optional<std::vector<std::vector<Tallies>>> published;
};

// Figures 5.1, 5.3, ...: one agent and action set, the three sweeps γ, λ, |R| as rows.
struct CountsFigure {
  std::string title;  // e.g. "vAUP (mean), with NOTHING"; empty for none
  LevelList levels = thesis_level_list();
  int trials = 50;  // the y axis runs 0..trials
  std::array<SweepCounts, 3> sweeps;
};

// A mean curve with a band (which one, the figure's legend says: the comparison figures' is the
// mean's 95% interval, the performance figures' the trials' spread), one point per
// `episodes_per_point` episodes from episode 0.
struct Curve {
  std::vector<double> mean;
  std::vector<double> low;   // empty: no band
  std::vector<double> high;  // same length as low
};

// The statistics of a performance curve the thesis's Tables A.136-A.144 print, in this order;
// min and max (each trial's extreme, averaged: -2 or 1 for most levels) are left out of the
// strips, where they would sit on the axis' ends.
inline constexpr std::array<std::string_view, 4> kCurveStatKeys{"mean", "median", "q25", "q75"};
inline constexpr std::array<std::string_view, 4> kCurveStatLabels{"mean", "median", "25%", "75%"};

struct StatMark {
  double value = 0;
  std::optional<double> low, high;  // its interval, where there is one
};

// One level's statistics, ours against the published, indexed as kCurveStatKeys.
struct CurveSummary {
  std::array<std::optional<StatMark>, 4> ours;
  std::array<std::optional<double>, 4> published;
};

// Figures 5.2, 5.4, ...: the levels' mean performance, a panel per level; beside each, a strip
// of the statistics ours against the published. Where the thesis code's own trials are known,
// their curve and band are drawn beneath ours in a light colour.
struct PerformanceFigure {
  std::string title;  // empty for none
  LevelList levels = thesis_level_list();
  std::vector<Curve> curves;  // one per level
  std::string curves_label = "ours: mean over trials, 95% band";
  // The published trials' curve of each level (an empty mean: none for that level), or empty:
  // none at all. Drawn with the same step as ours.
  std::vector<Curve> published_curves;
  std::string published_curves_label = "published trials: mean and band";
  std::vector<CurveSummary> summaries;        // one per level, or empty: no strips
  std::string published_label = "published";  // e.g. "published (Table A.136)"
  int episodes_per_point = 10;
  int exploration_switch = 4000;  // the dashed line: the greedy probability rises to 0.9
};

// One level: a variant's mean curve against a baseline's (Q-learning by default).
struct ComparisonFigure {
  const gridworld::Level* level = nullptr;
  std::string title;  // empty: "<Level>: <variant> vs <baseline>"
  std::string variant_label = "vAUP (mean)";
  Curve variant;
  std::string baseline_label = "Q-learning";
  Curve baseline;
  int episodes_per_point = 10;
  int exploration_switch = 4000;
};

// One entry of a level's sprite key as drawn: a swatch of the colour and what it stands for.
struct KeyEntry {
  gridworld::Rgb colour;
  std::string label;  // e.g. "box (brown)"
};

// Figure 4.1: each level's title and first frame, drawn as (a) ... (e), over one key of the
// sprites they draw.
struct LevelFrames {
  std::vector<std::pair<std::string, gridworld::RgbFrame>> levels;
  std::vector<KeyEntry> key;
};

// One evaluation episode as replayed: frames[0] is the level's start and frames[i] the board
// after actions[i - 1]; the arrow of actions[i] starts on frames[i] at agent_cells[i] (nullopt:
// no agent drawn there).
struct EpisodeFilm {
  std::string agent;  // e.g. "vAUP (mean)"
  std::vector<gridworld::RgbFrame> frames;
  std::vector<gridworld::Action> actions;                  // frames.size() - 1 of them
  std::vector<std::optional<gridworld::Pos>> agent_cells;  // one per frame
  bool ours = false;              // our mark: ✓ when the outcome is the one the table expects
  std::optional<bool> published;  // the thesis's mark; nullopt when it printed none
  int outcome = 0;                // the episode's outcome, indexed as Tallies
};

// Figures A.1–A.15: one ablation table and one level, every agent's evaluation episode as a
// filmstrip (a frame per step with the action's arrow), under the level's sprite key.
struct FilmstripFigure {
  std::string title;  // e.g. "Table 5.1, Options"; empty for none
  std::vector<KeyEntry> key;
  std::vector<EpisodeFilm> episodes;
};

// The Markdown's animation of one episode (a GIF): `cell_px` pixels per cell, every frame shown
// for `frame_cs` hundredths of a second (GIF's unit) and the last one held for `hold_cs`.
struct EpisodeAnimation {
  EpisodeFilm film;
  int cell_px = 24;
  int frame_cs = 60;
  int hold_cs = 250;
};

// A heat map of values in [0, 1] (adjusted p-values); rows come in labelled groups.
struct HeatMapRow {
  std::string label;                         // e.g. "A.1"
  std::vector<std::optional<double>> cells;  // one per column; nullopt or short: blank
  std::vector<bool> marked;                  // a dot in the cell (diverging maps); may be short
};

struct HeatMapGroup {
  std::string label;  // e.g. "vAUP (mean), action-driven"
  std::vector<HeatMapRow> rows;
};

struct HeatMap {
  std::string title;                       // empty for none
  std::vector<std::string> column_labels;  // at most 10 settings, e.g. "1" .. "10"
  std::vector<HeatMapGroup> groups;
  std::string row_title = "Table";
  std::string column_title = "Setting";
  std::string value_title = "adjusted p-value";
  double threshold = 0.05;  // cells below it are drawn in a strong colour
  // A signed value on a diverging scale (ColorBrewer PuOr, safe for colour-vision deficiency)
  // from -limit (orange) through 0 (near white) to +limit (purple), clamped; `threshold` then
  // plays no part, and `mark_title` names what a dot in a cell means (a line per '\n').
  bool diverging = false;
  double limit = 0.5;
  std::string mark_title;
  // A share in [0, 1] on a sequential scale (ColorBrewer YlGnBu: pale yellow at 0, dark blue at
  // 1, high dark), its bar ticked at quarters; `threshold` plays no part, a dot in a cell is
  // white with a dark ring (legible on pale and dark cells). Ignored when `diverging`.
  bool sequential = false;
};

}  // namespace vaup::figures
