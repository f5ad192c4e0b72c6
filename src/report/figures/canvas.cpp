#include "report/figures/canvas.hpp"

#include <cairo-pdf.h>

#include <cmath>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "base/atomic_file.hpp"

namespace vaup::figures {

int png_pixels(double pt) {
  return static_cast<int>(std::lround(pt * kPngDpi / 72.0));
}

namespace {

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

std::string pdf_date() {
  std::time_t t = 0;
  if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH")) {
    char* end = nullptr;
    const long long v = std::strtoll(epoch, &end, 10);
    if (end != epoch && *end == '\0' && v >= 0) t = static_cast<std::time_t>(v);
  }
  std::tm utc{};
  gmtime_r(&t, &utc);
  return fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}Z", utc.tm_year + 1900, utc.tm_mon + 1,
                     utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec);
}

Canvas::Canvas(const std::filesystem::path& out, FigureSize size, const std::string& title)
    : out_(out), size_(size) {
  const auto ext = out.extension().string();
  if (ext == ".pdf") {
    pdf_ = true;
    surface_ =
        cairo_pdf_surface_create_for_stream(&append_bytes, &bytes_, size.width_pt, size.height_pt);
    // Cairo stamps the current time unless told otherwise; fixed dates make the bytes
    // depend on the figure alone.
    const std::string date = pdf_date();
    cairo_pdf_surface_set_metadata(surface_, CAIRO_PDF_METADATA_CREATE_DATE, date.c_str());
    cairo_pdf_surface_set_metadata(surface_, CAIRO_PDF_METADATA_MOD_DATE, date.c_str());
    cairo_pdf_surface_set_metadata(surface_, CAIRO_PDF_METADATA_CREATOR, "vaup");
    if (!title.empty())
      cairo_pdf_surface_set_metadata(surface_, CAIRO_PDF_METADATA_TITLE, title.c_str());
  } else if (ext == ".png") {
    surface_ = cairo_image_surface_create(CAIRO_FORMAT_RGB24, png_pixels(size.width_pt),
                                          png_pixels(size.height_pt));
  } else {
    throw std::invalid_argument("figure file must end in .png or .pdf: " + out.string());
  }
  if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surface_);
    throw std::runtime_error("cannot create a surface for " + out.string());
  }
  cr_ = cairo_create(surface_);
  if (!pdf_) cairo_scale(cr_, kPngDpi / 72.0, kPngDpi / 72.0);
  cairo_set_source_rgb(cr_, 1, 1, 1);
  cairo_paint(cr_);
}

Canvas::~Canvas() {
  if (cr_) cairo_destroy(cr_);
  if (surface_) cairo_surface_destroy(surface_);
}

FigureSize Canvas::finish() {
  if (cairo_status(cr_) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("drawing failed: ") +
                             cairo_status_to_string(cairo_status(cr_)));
  if (pdf_) {
    cairo_surface_finish(surface_);
  } else {
    cairo_surface_flush(surface_);
    if (cairo_surface_write_to_png_stream(surface_, &append_bytes, &bytes_) != CAIRO_STATUS_SUCCESS)
      throw std::runtime_error("cannot encode " + out_.string());
  }
  if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot write " + out_.string());
  base::write_file_atomically(out_, bytes_);
  return size_;
}

}  // namespace vaup::figures
