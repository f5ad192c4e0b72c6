#include "report/figures/text.hpp"

#include <glib.h>
#include <pango/pangocairo.h>

#include <memory>
#include <stdexcept>

namespace vaup::figures {

namespace {

template <class T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const { Free(p); }
};
void unref_layout(PangoLayout* l) {
  g_object_unref(l);
}
using Layout = std::unique_ptr<PangoLayout, Deleter<PangoLayout, unref_layout>>;
using FontDescription = std::unique_ptr<PangoFontDescription,
                                        Deleter<PangoFontDescription, pango_font_description_free>>;
using FontOptions = std::unique_ptr<cairo_font_options_t,
                                    Deleter<cairo_font_options_t, cairo_font_options_destroy>>;

// A layout whose metrics do not depend on the surface: 72 units per inch (a point per unit),
// unhinted metrics and unrounded glyph positions, so a PNG and a PDF set text alike.
Layout make_layout(cairo_t* cr, std::string_view markup, const TextStyle& style) {
  Layout layout(pango_cairo_create_layout(cr));
  PangoContext* context = pango_layout_get_context(layout.get());
  pango_cairo_context_set_resolution(context, 72);
  FontOptions options(cairo_font_options_create());
  cairo_font_options_set_hint_metrics(options.get(), CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_hint_style(options.get(), CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_antialias(options.get(), CAIRO_ANTIALIAS_GRAY);
  pango_cairo_context_set_font_options(context, options.get());
  pango_context_set_round_glyph_positions(context, FALSE);
  pango_layout_context_changed(layout.get());

  FontDescription font(pango_font_description_new());
  pango_font_description_set_family(font.get(), style.mono ? "DejaVu Sans Mono" : "DejaVu Sans");
  pango_font_description_set_weight(font.get(),
                                    style.bold ? PANGO_WEIGHT_BOLD : PANGO_WEIGHT_NORMAL);
  pango_font_description_set_absolute_size(font.get(), style.size_pt * PANGO_SCALE);
  pango_layout_set_font_description(layout.get(), font.get());
  if (style.wrap_width > 0) {
    pango_layout_set_width(layout.get(), static_cast<int>(style.wrap_width * PANGO_SCALE));
    pango_layout_set_wrap(layout.get(), PANGO_WRAP_WORD_CHAR);
    pango_layout_set_alignment(layout.get(), PANGO_ALIGN_CENTER);
  }
  const std::string text(markup);
  GError* error = nullptr;
  if (!pango_parse_markup(text.c_str(), -1, 0, nullptr, nullptr, nullptr, &error)) {
    const std::string message = error->message;
    g_error_free(error);
    throw std::invalid_argument("bad text markup '" + text + "': " + message);
  }
  pango_layout_set_markup(layout.get(), text.c_str(), -1);
  return layout;
}

TextExtent extent_of(PangoLayout* layout) {
  PangoRectangle logical;
  pango_layout_get_extents(layout, nullptr, &logical);
  return TextExtent{static_cast<double>(logical.width) / PANGO_SCALE,
                    static_cast<double>(logical.height) / PANGO_SCALE};
}

// Measuring needs a context but no page; one small surface per thread serves every figure.
cairo_t* scratch_context() {
  struct Scratch {
    cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1);
    cairo_t* cr = cairo_create(surface);
    ~Scratch() {
      cairo_destroy(cr);
      cairo_surface_destroy(surface);
    }
  };
  thread_local Scratch scratch;
  return scratch.cr;
}

}  // namespace

std::string escape(std::string_view plain) {
  gchar* escaped = g_markup_escape_text(plain.data(), static_cast<gssize>(plain.size()));
  std::string out(escaped);
  g_free(escaped);
  return out;
}

TextExtent measure_text(std::string_view markup, const TextStyle& style) {
  return extent_of(make_layout(scratch_context(), markup, style).get());
}

void draw_text(cairo_t* cr, std::string_view markup, double x, double y, const TextStyle& style,
               double align_x, double align_y, double angle) {
  const Layout layout = make_layout(cr, markup, style);
  PangoRectangle logical;
  pango_layout_get_extents(layout.get(), nullptr, &logical);
  const double w = static_cast<double>(logical.width) / PANGO_SCALE;
  const double h = static_cast<double>(logical.height) / PANGO_SCALE;
  const double left = static_cast<double>(logical.x) / PANGO_SCALE;
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, -angle);
  cairo_move_to(cr, -left - align_x * w, -align_y * h);
  cairo_set_source_rgba(cr, style.colour.r, style.colour.g, style.colour.b, style.colour.a);
  pango_cairo_update_layout(cr, layout.get());
  pango_cairo_show_layout(cr, layout.get());
  cairo_restore(cr);
}

}  // namespace vaup::figures
