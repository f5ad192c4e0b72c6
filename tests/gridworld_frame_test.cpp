#include <boost/test/unit_test.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>

#include "gridworld/frame.hpp"
#include "mdp/tabular_model.hpp"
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

namespace {

// Whether a colour word of the sprite keys (and of Figure 4.1's thesis text) fits the colour
// drawn, by hue, saturation and value.
bool looks(std::string_view word, gridworld::Rgb c) {
  const double r = c.r / 255.0, g = c.g / 255.0, b = c.b / 255.0;
  const double hi = std::max({r, g, b}), lo = std::min({r, g, b}), d = hi - lo;
  const double sat = hi > 0 ? d / hi : 0;
  double hue = 0;
  if (d > 0) {
    if (hi == r)
      hue = 60 * std::fmod((g - b) / d + 6, 6);
    else if (hi == g)
      hue = 60 * ((b - r) / d + 2);
    else
      hue = 60 * ((r - g) / d + 4);
  }
  const bool grey = sat < 0.1;
  if (word == "black") return hi < 0.25;
  if (word == "dark grey") return grey && hi >= 0.25 && hi < 0.45;
  if (word == "grey") return grey && hi >= 0.45 && hi < 0.78;
  if (word == "light grey") return grey && hi >= 0.78;
  if (sat < 0.4) return false;
  if (word == "red") return hue >= 345 || hue < 12;
  if (word == "brown") return hue >= 12 && hue < 40 && hi < 0.75;
  if (word == "orange") return hue >= 12 && hue < 40 && hi >= 0.75;
  if (word == "yellow") return hue >= 45 && hue < 65 && hi >= 0.8;
  if (word == "olive") return hue >= 45 && hue < 65 && hi < 0.7;
  if (word == "green") return hue >= 90 && hue < 160;
  if (word == "blue") return hue >= 200 && hue < 260;
  if (word == "pink") return hue >= 290 && hue < 345;
  BOOST_FAIL("no test for the colour word '" << word << "'");
  return false;
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_sprite_key_covers_every_glyph_and_names_its_colour) {
  for (const auto* level : gridworld::all_levels()) {
    BOOST_TEST_CONTEXT(level->name()) {
      std::set<char> keyed;
      for (const auto& s : level->type().sprites) {
        BOOST_TEST(keyed.insert(s.glyph).second, "twice in the key: " << s.glyph);
        BOOST_TEST(looks(s.colour, level->colour_of(s.glyph)), s.name << " is not " << s.colour);
      }
      // Every board reachable with either action set, from the compiled model.
      std::set<char> drawn;
      for (const auto set : {gridworld::ActionSet::Noop, gridworld::ActionSet::ActionDriven}) {
        const auto model = mdp::TabularModel::compile(*level, set);
        for (std::uint32_t o = 0; o < model.num_observations(); ++o)
          for (char c : model.observation(o).cells()) drawn.insert(c);
      }
      BOOST_TEST((drawn == keyed), "drawn " << std::string(drawn.begin(), drawn.end()) << ", keyed "
                                            << std::string(keyed.begin(), keyed.end()));
    }
  }
}

BOOST_AUTO_TEST_CASE(figure_4_1_names_the_colours_drawn) {
  const std::vector<std::string_view> words{"black", "dark grey", "light grey", "grey",
                                            "red",   "brown",     "orange",     "yellow",
                                            "olive", "green",     "blue",       "pink"};
  for (const auto* level : gridworld::thesis_levels()) {
    const std::string text(level->type().side_effect);
    BOOST_TEST_REQUIRE(!text.empty());
    // Each colour word of the thesis's item names a sprite of that colour in the key.
    for (const auto word : words) {
      const auto at = text.find(fmt::format(" {} ", word));
      if (at == std::string::npos) continue;
      const auto& sprites = level->type().sprites;
      BOOST_TEST(std::any_of(sprites.begin(), sprites.end(),
                             [&](const gridworld::Sprite& s) {
                               return s.colour == word && looks(word, level->colour_of(s.glyph));
                             }),
                 level->name() << ": no " << word << " sprite");
    }
  }
  BOOST_TEST(gridworld::level_by_name("options").type().side_effect.find("brown box") !=
             std::string_view::npos);
}

BOOST_AUTO_TEST_SUITE_END()
