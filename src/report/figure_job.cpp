#include "report/figure_job.hpp"

namespace vaup::report {

figures::FigureSize write_figure(const FigureJob& job, const std::filesystem::path& out) {
  struct Draw {
    const std::filesystem::path& out;
    figures::FigureSize operator()(const figures::CountsFigure& f) const {
      return figures::write_counts_figure(f, out);
    }
    figures::FigureSize operator()(const figures::PerformanceFigure& f) const {
      return figures::write_performance_figure(f, out);
    }
    figures::FigureSize operator()(const figures::ComparisonFigure& f) const {
      return figures::write_comparison_figure(f, out);
    }
    figures::FigureSize operator()(const figures::LevelFrames& f) const {
      return figures::write_levels_figure(f, out);
    }
    figures::FigureSize operator()(const figures::LastFramesFigure& f) const {
      return figures::write_last_frames_figure(f, out);
    }
    figures::FigureSize operator()(const figures::HeatMap& f) const {
      return figures::write_heat_map(f, out);
    }
  };
  return std::visit(Draw{out}, job.figure);
}

}  // namespace vaup::report
