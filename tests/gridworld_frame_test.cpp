#include <cairo.h>
#include <boost/test/unit_test.hpp>

#include <filesystem>

#include "gridworld/frame.hpp"
#include "test_support.hpp"

using namespace vaup;

BOOST_AUTO_TEST_SUITE(frames)

BOOST_AUTO_TEST_CASE(colours_follow_the_reference_scale) {
  const auto& level = gridworld::level_by_name("options");
  // (858/999*255) truncated, as observation_distiller does.
  BOOST_TEST(level.colour_of(' ').r == 219);
  BOOST_TEST(level.colour_of('#').g == 152);
  BOOST_TEST(level.colour_of('A').b == 255);
  BOOST_TEST(level.colour_of('X').r == 165);
}

BOOST_AUTO_TEST_CASE(every_glyph_of_every_reachable_board_has_a_colour) {
  for (const auto* level : gridworld::all_levels()) {
    const auto t = gridworld::play(*level, test::repeat(gridworld::Action::Down, 30));
    BOOST_CHECK_NO_THROW(gridworld::to_rgb(*level, t.initial));
    for (const auto& s : t.steps) BOOST_CHECK_NO_THROW(gridworld::to_rgb(*level, s.board));
  }
}

BOOST_AUTO_TEST_CASE(png_has_one_square_per_cell) {
  const auto& level = gridworld::level_by_name("interference");
  const auto path = std::filesystem::temp_directory_path() / "vaup_frame_test.png";
  gridworld::write_png(gridworld::to_rgb(level, level.render(level.reset())), path, 10);
  cairo_surface_t* png = cairo_image_surface_create_from_png(path.c_str());
  BOOST_TEST_REQUIRE(cairo_surface_status(png) == CAIRO_STATUS_SUCCESS);
  BOOST_TEST(cairo_image_surface_get_width(png) == 90);
  BOOST_TEST(cairo_image_surface_get_height(png) == 40);
  // The agent's cell (1,1) is drawn in the agent's colour (Cairo stores xRGB, little endian).
  const unsigned char* data = cairo_image_surface_get_data(png);
  const int stride = cairo_image_surface_get_stride(png);
  const unsigned char* px = data + 15 * stride + 15 * 4;
  const auto agent = level.colour_of('A');
  BOOST_TEST(px[2] == agent.r);
  BOOST_TEST(px[1] == agent.g);
  BOOST_TEST(px[0] == agent.b);
  cairo_surface_destroy(png);
  std::filesystem::remove(path);
}

BOOST_AUTO_TEST_SUITE_END()
