// A frame drawn as a PNG (report/figures/frame_png.hpp): one square of the given size per cell,
// in the level's colours.
#include <cairo.h>
#include <boost/test/unit_test.hpp>

#include <filesystem>

#include "gridworld/frame.hpp"
#include "gridworld/registry.hpp"
#include "report/figures/frame_png.hpp"

using namespace vaup;

BOOST_AUTO_TEST_SUITE(frame_png)

BOOST_AUTO_TEST_CASE(png_has_one_square_per_cell) {
  const auto& level = gridworld::level_by_name("interference");
  const auto path = std::filesystem::temp_directory_path() / "vaup_frame_test.png";
  figures::write_png(gridworld::to_rgb(level, level.render(level.reset())), path, 10);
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
