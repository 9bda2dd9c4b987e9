#include "image/colormap.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace stripview {

namespace {

// matplotlib's viridis at t = 0, 1/8, ..., 1, linearly interpolated between.
constexpr glm::vec3 kViridis[] = {
    {0.267004f, 0.004874f, 0.329415f}, {0.282623f, 0.140926f, 0.457517f},
    {0.229739f, 0.322361f, 0.545706f}, {0.163625f, 0.471133f, 0.558148f},
    {0.127568f, 0.566949f, 0.550556f}, {0.134692f, 0.658636f, 0.517649f},
    {0.369214f, 0.788888f, 0.382914f}, {0.741388f, 0.873449f, 0.149561f},
    {0.993248f, 0.906157f, 0.143936f},
};
// Moreland's cool-to-warm at t = 0, 1/4, 1/2, 3/4, 1.
constexpr glm::vec3 kCoolWarm[] = {
    {0.230f, 0.299f, 0.754f}, {0.552f, 0.690f, 0.996f}, {0.865f, 0.865f, 0.865f},
    {0.958f, 0.604f, 0.482f}, {0.706f, 0.016f, 0.150f},
};

template <size_t N>
glm::vec3 interpolate(const glm::vec3 (&anchors)[N], float t) {
    const float x = std::clamp(t, 0.0f, 1.0f) * float(N - 1);
    const size_t i = std::min(size_t(x), N - 2);
    return glm::mix(anchors[i], anchors[i + 1], x - float(i));
}

}  // namespace

ColorMap parseColorMap(const std::string& name) {
    if (name == "viridis") return ColorMap::Viridis;
    if (name == "coolwarm") return ColorMap::CoolWarm;
    throw std::invalid_argument("unknown colour map '" + name + "' (viridis|coolwarm)");
}

const char* colorMapName(ColorMap m) { return m == ColorMap::Viridis ? "viridis" : "coolwarm"; }

glm::vec3 sampleColorMap(ColorMap m, float t) {
    return m == ColorMap::Viridis ? interpolate(kViridis, t) : interpolate(kCoolWarm, t);
}

std::array<uint8_t, 256 * 4> colorMapTable(ColorMap m) {
    std::array<uint8_t, 256 * 4> table{};
    for (int i = 0; i < 256; ++i) {
        const glm::vec3 c = sampleColorMap(m, float(i) / 255.0f);
        for (int k = 0; k < 3; ++k) table[i * 4 + k] = uint8_t(std::lround(c[k] * 255.0f));
        table[i * 4 + 3] = 255;
    }
    return table;
}

}  // namespace stripview
