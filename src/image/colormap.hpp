// Colour maps for the field: viridis (perceptually uniform, for magnitudes such as stress)
// and cool-to-warm (diverging, for signed quantities; centre the range on 0).
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include <glm/glm.hpp>

namespace stripview {

enum class ColorMap { Viridis, CoolWarm };

// "viridis" | "coolwarm"; throws std::invalid_argument naming the choices otherwise.
ColorMap parseColorMap(const std::string& name);
const char* colorMapName(ColorMap m);

// t in [0, 1] (clamped) -> sRGB in [0, 1].
glm::vec3 sampleColorMap(ColorMap m, float t);

// 256 RGBA8 entries, the texture the fragment shader samples.
std::array<uint8_t, 256 * 4> colorMapTable(ColorMap m);

}  // namespace stripview
