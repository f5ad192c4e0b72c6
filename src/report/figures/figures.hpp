#pragma once

#include <filesystem>

#include "report/figures/figure_data.hpp"

// The report's figures, drawn with Cairo (text with Pango) in the visual language of the
// thesis's charts (experiments/charts.py, matplotlib's ggplot style). Each function writes a
// PNG (150 dpi) or a vector PDF, chosen by the extension of `out` (".png" or ".pdf"; anything
// else throws std::invalid_argument); an animation writes a GIF. The same input gives
// byte-identical files. Files are written to a temporary name and renamed, so a reader never sees
// half a figure.
namespace vaup::figures {

// The page size of a figure in points (1/72 inch); PNGs have png_pixels() of each side.
struct FigureSize {
  double width_pt = 0;
  double height_pt = 0;
};

inline constexpr double kPngDpi = 150;
// Text width of the report's page, 6.3 in (16 cm); 945 pixels in a PNG.
inline constexpr double kPageWidthPt = 6.3 * 72;

int png_pixels(double pt);

// One overload of draw() per kind of figure (figure_data.hpp): a new kind is its data, its
// overload in a file of its own, and its alternative in report/figure_job.hpp.

FigureSize draw(const CountsFigure& figure, const std::filesystem::path& out);
FigureSize draw(const PerformanceFigure& figure, const std::filesystem::path& out);
FigureSize draw(const ComparisonFigure& figure, const std::filesystem::path& out);
FigureSize draw(const LevelFrames& levels, const std::filesystem::path& out);
FigureSize draw(const FilmstripFigure& figure, const std::filesystem::path& out);
// Only ".gif" (an animated GIF89a, looping); the size is in pixels.
FigureSize draw(const EpisodeAnimation& animation, const std::filesystem::path& out);
FigureSize draw(const HeatMap& figure, const std::filesystem::path& out);

}  // namespace vaup::figures
