#pragma once

#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "report/figures/figure_data.hpp"
#include "report/figures/figures.hpp"

namespace vaup::report {

// One figure of the report as data: what to draw and under which file stem. The context names
// the stem; the writer draws it as report/figures/<stem>.png for Markdown and .pdf for LaTeX,
// an animation as <stem>.gif for Markdown only.
// Stems are lower-case letters, digits and dashes, safe in any path and in \includegraphics.
using FigureSpec =
    std::variant<figures::CountsFigure, figures::PerformanceFigure, figures::ComparisonFigure,
                 figures::LevelFrames, figures::FilmstripFigure, figures::HeatMap,
                 figures::EpisodeAnimation>;

struct FigureJob {
  std::string stem;
  FigureSpec figure;
};

// The extensions the job is drawn with: ".png" for Markdown and ".pdf" for LaTeX; an
// animation ".gif" for Markdown alone.
std::vector<std::string> figure_extensions(const FigureJob& job, bool markdown, bool latex);

// Draws the figure to `out` (.png, .pdf or, for an animation, .gif).
figures::FigureSize write_figure(const FigureJob& job, const std::filesystem::path& out);

}  // namespace vaup::report
