#pragma once

#include <cairo.h>

#include <filesystem>
#include <string>

#include "report/figures/figures.hpp"

namespace vaup::figures {

// A drawing surface in points for one figure file: a 150 dpi image for ".png", a vector PDF
// for ".pdf". finish() writes the file (via a temporary name); dropping a canvas unfinished
// writes nothing.
class Canvas {
 public:
  Canvas(const std::filesystem::path& out, FigureSize size, const std::string& title);
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;
  ~Canvas();

  cairo_t* cr() const { return cr_; }
  FigureSize size() const { return size_; }
  FigureSize finish();

 private:
  std::filesystem::path out_;
  FigureSize size_;
  bool pdf_ = false;
  std::string bytes_;  // the PDF stream as Cairo writes it
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
};

// The PDF creation date: SOURCE_DATE_EPOCH when set (reproducible-builds.org), else the
// epoch, so the same figure is the same file whenever it is drawn. ISO 8601, UTC.
std::string pdf_date();

}  // namespace vaup::figures
