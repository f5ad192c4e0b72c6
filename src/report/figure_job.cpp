#include "report/figure_job.hpp"

namespace vaup::report {

figures::FigureSize write_figure(const FigureJob& job, const std::filesystem::path& out) {
  return std::visit([&](const auto& figure) { return figures::draw(figure, out); }, job.figure);
}

}  // namespace vaup::report
