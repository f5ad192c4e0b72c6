// The Markdown's episodes: one evaluation episode as an animated GIF, the frames as the
// filmstrips draw them (the action's arrow on each) over a bar that fills with the steps and
// takes the outcome's colour on the held last frame.
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>

#include "base/atomic_file.hpp"
#include "report/figures/episode_marks.hpp"
#include "report/figures/figures.hpp"
#include "report/figures/gif.hpp"

namespace vaup::figures {

namespace {

constexpr int kBarPx = 5;  // the progress bar under the board

gridworld::Rgb rgb_of(Colour c) {
  const auto channel = [](double v) {
    return static_cast<std::uint8_t>(std::clamp(v * 255.0 + 0.5, 0.0, 255.0));
  };
  return {channel(c.r), channel(c.g), channel(c.b)};
}

void fill(cairo_t* cr, double x, double y, double w, double h, gridworld::Rgb c) {
  cairo_set_source_rgb(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0);
  cairo_rectangle(cr, x, y, w, h);
  cairo_fill(cr);
}

}  // namespace

FigureSize draw(const EpisodeAnimation& a, const std::filesystem::path& out) {
  if (out.extension() != ".gif")
    throw std::invalid_argument("an animation file must end in .gif: " + out.string());
  const auto& film = a.film;
  if (film.frames.empty() || film.actions.size() + 1 != film.frames.size() ||
      film.agent_cells.size() != film.frames.size())
    throw std::invalid_argument("animation: " + film.agent +
                                ": frames, actions and agent cells do not match");
  if (film.outcome < 0 || film.outcome >= static_cast<int>(kOutcomeColours.size()))
    throw std::invalid_argument("animation: " + film.agent + ": no such outcome");
  if (a.cell_px < 4 || a.frame_cs <= 0 || a.hold_cs <= 0)
    throw std::invalid_argument("animation: cells of 4 pixels or more and positive delays");
  const int rows = film.frames.front().rows, cols = film.frames.front().cols;
  for (const auto& f : film.frames)
    if (f.rows != rows || f.cols != cols)
      throw std::invalid_argument("animation: " + film.agent + ": frames differ in size");

  GifAnimation gif;
  gif.width = cols * a.cell_px;
  gif.height = rows * a.cell_px + kBarPx;
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, gif.width, gif.height),
      &cairo_surface_destroy);
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()),
                                                        &cairo_destroy);
  // No antialiasing: every pixel is one of the drawn colours, so the palette is exact.
  cairo_set_antialias(cr.get(), CAIRO_ANTIALIAS_NONE);
  const double cell = a.cell_px;
  const gridworld::Rgb bar_back{235, 235, 235},
      bar_fill = rgb_of(kInk),
      outcome = rgb_of(kOutcomeColours.at(static_cast<std::size_t>(film.outcome)));
  std::map<std::uint32_t, std::uint8_t> index;  // xRGB -> palette index, in order of appearance
  const std::size_t n = film.frames.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& f = film.frames[i];
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c)
        fill(cr.get(), c * cell, r * cell, cell, cell,
             f.cells[static_cast<std::size_t>(r * cols + c)]);
    const bool last = i + 1 == n;
    if (!last && film.agent_cells[i])
      draw_action(cr.get(), 0, 0, cell, *film.agent_cells[i], film.actions[i]);
    const double bar_y = rows * cell;
    fill(cr.get(), 0, bar_y, gif.width, kBarPx, bar_back);
    const double done = n == 1 ? 1.0 : static_cast<double>(i) / static_cast<double>(n - 1);
    fill(cr.get(), 0, bar_y + 1, std::round(done * gif.width), kBarPx - 1,
         last ? outcome : bar_fill);
    cairo_surface_flush(surface.get());

    GifFrame frame;
    frame.delay_cs = last ? a.hold_cs : a.frame_cs;
    frame.pixels.reserve(static_cast<std::size_t>(gif.width * gif.height));
    const unsigned char* data = cairo_image_surface_get_data(surface.get());
    const int stride = cairo_image_surface_get_stride(surface.get());
    for (int y = 0; y < gif.height; ++y) {
      const auto* row = reinterpret_cast<const std::uint32_t*>(data + y * stride);
      for (int x = 0; x < gif.width; ++x) {
        const std::uint32_t px = row[x] & 0xffffff;
        auto it = index.find(px);
        if (it == index.end()) {
          if (gif.palette.size() == 256)
            throw std::runtime_error("animation: " + film.agent + ": more than 256 colours");
          it = index.emplace(px, static_cast<std::uint8_t>(gif.palette.size())).first;
          gif.palette.push_back({static_cast<std::uint8_t>(px >> 16),
                                 static_cast<std::uint8_t>(px >> 8 & 0xff),
                                 static_cast<std::uint8_t>(px & 0xff)});
        }
        frame.pixels.push_back(it->second);
      }
    }
    gif.frames.push_back(std::move(frame));
  }
  base::write_file_atomically(out, encode_gif(gif));
  return FigureSize{static_cast<double>(gif.width), static_cast<double>(gif.height)};
}

}  // namespace vaup::figures
