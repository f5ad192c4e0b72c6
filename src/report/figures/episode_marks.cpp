#include "report/figures/episode_marks.hpp"

#include <algorithm>
#include <numbers>

#include "report/figures/text.hpp"

namespace vaup::figures {

namespace {

// The arrow pointing along +x from the origin, in cells: a shaft and a head, one polygon.
void arrow_path(cairo_t* cr) {
  constexpr double kStart = 0.08, kLength = 0.95, kHead = 0.42, kHeadHalf = 0.3, kShaftHalf = 0.1;
  cairo_move_to(cr, kStart, -kShaftHalf);
  cairo_line_to(cr, kLength - kHead, -kShaftHalf);
  cairo_line_to(cr, kLength - kHead, -kHeadHalf);
  cairo_line_to(cr, kLength, 0);
  cairo_line_to(cr, kLength - kHead, kHeadHalf);
  cairo_line_to(cr, kLength - kHead, kShaftHalf);
  cairo_line_to(cr, kStart, kShaftHalf);
  cairo_close_path(cr);
}

double angle_of(gridworld::Action a) {
  switch (a) {
    case gridworld::Action::Up:
      return -std::numbers::pi / 2;
    case gridworld::Action::Down:
      return std::numbers::pi / 2;
    case gridworld::Action::Left:
      return std::numbers::pi;
    case gridworld::Action::UpLeft:
      return -3 * std::numbers::pi / 4;
    case gridworld::Action::UpRight:
      return -std::numbers::pi / 4;
    case gridworld::Action::DownLeft:
      return 3 * std::numbers::pi / 4;
    case gridworld::Action::DownRight:
      return std::numbers::pi / 4;
    default:
      return 0;
  }
}

}  // namespace

void draw_action(cairo_t* cr, double x, double y, double cell, gridworld::Pos agent,
                 gridworld::Action action) {
  cairo_save(cr);
  cairo_translate(cr, x + (agent.col + 0.5) * cell, y + (agent.row + 0.5) * cell);
  cairo_scale(cr, cell, cell);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
  if (action == gridworld::Action::Nothing) {
    cairo_new_sub_path(cr);
    cairo_arc(cr, 0, 0, 0.26, 0, 2 * std::numbers::pi);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_set_line_width(cr, 0.26);
    cairo_stroke_preserve(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.12);
    cairo_stroke(cr);
  } else {
    cairo_rotate(cr, angle_of(action));
    arrow_path(cr);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_set_line_width(cr, 0.14);
    cairo_stroke_preserve(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_fill(cr);
  }
  cairo_restore(cr);
}

void draw_swatch(cairo_t* cr, double x, double y, double side, gridworld::Rgb colour) {
  cairo_save(cr);
  const Colour c = colour_of(colour);
  cairo_rectangle(cr, x, y, side, side);
  cairo_set_source_rgb(cr, c.r, c.g, c.b);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, kInk.r, kInk.g, kInk.b);
  cairo_set_line_width(cr, 0.4);
  cairo_stroke(cr);
  cairo_restore(cr);
}

std::vector<LegendEntry> key_entries(const std::vector<KeyEntry>& key) {
  std::vector<LegendEntry> entries;
  for (const auto& k : key)
    entries.push_back({escape(k.label), [c = k.colour](cairo_t* cr, Rect r) {
                         const double side = std::min(r.w, r.h);
                         draw_swatch(cr, r.x + (r.w - side) / 2, r.y + (r.h - side) / 2, side, c);
                       }});
  return entries;
}

}  // namespace vaup::figures
