// Colour maps for the field, and the categorical palette of curves and runs.
//
//   viridis   sequential, perceptually uniform (matplotlib), the default
//   cividis   sequential, made for colour-vision deficiency (Nuñez et al. 2018, matplotlib's table)
//   batlow    sequential, colour-blind safe (Crameri's Scientific Colour Maps 7.0.1)
//   coolwarm  diverging (Moreland's cool to warm)
//   vik       diverging, colour-blind safe (Crameri)
//   roma      diverging, colour-blind safe (Crameri)
//
// A diverging map is for a signed quantity: its middle colour is zero when the range is centred
// there (settings `range=auto` does that for a signed quantity, viewer/chain_view.hpp). The
// published tables are copied from Debian packages by scripts/colormap-tables.py into
// colormap_tables.inc; each map's source and licence is in the header of that script.
//
// How to use:
//   ColorMap m = parseColorMap("batlow");                 // throws std::invalid_argument
//   glm::vec3 c = sampleColorMap(m, 0.5f);                // sRGB in [0, 1]
//   auto table = colorMapTable(m);                        // the shader's 256 x 1 texture
//   glm::vec3 curve = categoricalColor(2);                // Okabe-Ito's third colour (sky blue)
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace stripview {

enum class ColorMap { Viridis, CoolWarm, Cividis, Batlow, Vik, Roma };

// Every map, in the order of the menus and the error message.
const std::vector<ColorMap>& colorMaps();
// "viridis" | "coolwarm" | ...; throws std::invalid_argument naming the choices otherwise.
ColorMap parseColorMap(const std::string& name);
const char* colorMapName(ColorMap m);
// The menu's text: "viridis", "cool to warm", "batlow (Crameri)".
const char* colorMapLabel(ColorMap m);
// "viridis|cividis|...": the choices for a message; colorMapList: the names as a list.
std::string colorMapNames();
std::vector<std::string> colorMapList();
// A map whose middle is a neutral centre between two hues (coolwarm, vik, roma).
bool isDiverging(ColorMap m);

// t in [0, 1] (clamped) -> sRGB in [0, 1].
glm::vec3 sampleColorMap(ColorMap m, float t);

// 256 RGBA8 entries, the texture the fragment shader samples.
std::array<uint8_t, 256 * 4> colorMapTable(ColorMap m);

// Okabe & Ito's 8 colours for telling curves and runs apart, colour-blind safe: black, orange,
// sky blue, bluish green, yellow, blue, vermillion, reddish purple. `i` wraps round.
constexpr int kCategoricalColors = 8;
glm::vec3 categoricalColor(int i);

}  // namespace stripview
