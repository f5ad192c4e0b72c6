#include "report/figures/frame_png.hpp"

#include <cairo.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "base/atomic_file.hpp"

namespace vaup::figures {

void write_png(const gridworld::RgbFrame& frame, const std::filesystem::path& path, int cell_px) {
  if (cell_px <= 0) throw std::invalid_argument("cell size must be positive");
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, frame.cols * cell_px, frame.rows * cell_px),
      &cairo_surface_destroy);
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()),
                                                        &cairo_destroy);
  for (int r = 0; r < frame.rows; ++r) {
    for (int c = 0; c < frame.cols; ++c) {
      const gridworld::Rgb rgb = frame.cells[static_cast<std::size_t>(r * frame.cols + c)];
      cairo_set_source_rgb(cr.get(), rgb.r / 255.0, rgb.g / 255.0, rgb.b / 255.0);
      cairo_rectangle(cr.get(), c * cell_px, r * cell_px, cell_px, cell_px);
      cairo_fill(cr.get());
    }
  }
  cairo_surface_flush(surface.get());
  std::string png;
  const auto append = [](void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
  };
  if (cairo_surface_write_to_png_stream(surface.get(), append, &png) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot encode " + path.string() + " as PNG");
  base::write_file_atomically(path, png);
}

}  // namespace vaup::figures
