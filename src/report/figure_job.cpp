#include "report/figure_job.hpp"

namespace vaup::report {

std::vector<std::string> figure_extensions(const FigureJob& job, bool markdown, bool latex) {
  if (std::holds_alternative<figures::EpisodeAnimation>(job.figure))
    return markdown ? std::vector<std::string>{".gif"} : std::vector<std::string>{};
  std::vector<std::string> out;
  if (markdown) out.emplace_back(".png");
  if (latex) out.emplace_back(".pdf");
  return out;
}

figures::FigureSize write_figure(const FigureJob& job, const std::filesystem::path& out) {
  return std::visit([&](const auto& figure) { return figures::draw(figure, out); }, job.figure);
}

}  // namespace vaup::report
