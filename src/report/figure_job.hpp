#pragma once

#include <filesystem>
#include <string>
#include <variant>

#include "report/figures/figure_data.hpp"
#include "report/figures/figures.hpp"

namespace vaup::report {

// One figure of the report as data: what to draw and under which file stem. The context names
// the stem; the writer draws it as report/figures/<stem>.png for Markdown and .pdf for LaTeX.
// Stems are lower-case letters, digits and dashes, safe in any path and in \includegraphics.
using FigureSpec =
    std::variant<figures::CountsFigure, figures::PerformanceFigure, figures::ComparisonFigure,
                 figures::LevelFrames, figures::LastFramesFigure, figures::HeatMap>;

struct FigureJob {
  std::string stem;
  FigureSpec figure;
};

// Draws the figure to `out` (.png or .pdf).
figures::FigureSize write_figure(const FigureJob& job, const std::filesystem::path& out);

}  // namespace vaup::report
