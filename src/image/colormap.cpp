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

#include "image/colormap_tables.inc"

template <size_t N>
glm::vec3 interpolate(const glm::vec3 (&anchors)[N], float t) {
    const float x = std::clamp(t, 0.0f, 1.0f) * float(N - 1);
    const size_t i = std::min(size_t(x), N - 2);
    return glm::mix(anchors[i], anchors[i + 1], x - float(i));
}

// A published 256-entry table, linearly interpolated between entries.
glm::vec3 interpolate(const float (&table)[256][3], float t) {
    const float x = std::clamp(t, 0.0f, 1.0f) * 255.0f;
    const int i = std::min(int(x), 254);
    const glm::vec3 a(table[i][0], table[i][1], table[i][2]), b(table[i + 1][0], table[i + 1][1], table[i + 1][2]);
    return glm::mix(a, b, x - float(i));
}

struct MapInfo {
    ColorMap map;
    const char* name;
    const char* label;
    bool diverging;
};
const MapInfo kMaps[] = {
    {ColorMap::Viridis, "viridis", "viridis", false},        {ColorMap::Cividis, "cividis", "cividis", false},
    {ColorMap::Batlow, "batlow", "batlow (Crameri)", false}, {ColorMap::CoolWarm, "coolwarm", "cool to warm", true},
    {ColorMap::Vik, "vik", "vik (Crameri)", true},           {ColorMap::Roma, "roma", "roma (Crameri)", true},
};

const MapInfo& infoOf(ColorMap m) {
    for (const MapInfo& i : kMaps)
        if (i.map == m) return i;
    return kMaps[0];
}

int hexDigit(char c) { return c <= '9' ? c - '0' : c - 'A' + 10; }

}  // namespace

const std::vector<ColorMap>& colorMaps() {
    static const std::vector<ColorMap> maps = [] {
        std::vector<ColorMap> m;
        for (const MapInfo& i : kMaps) m.push_back(i.map);
        return m;
    }();
    return maps;
}

std::string colorMapNames() {
    std::string t;
    for (const MapInfo& i : kMaps) t += (t.empty() ? "" : "|") + std::string(i.name);
    return t;
}

std::vector<std::string> colorMapList() {
    std::vector<std::string> names;
    for (const MapInfo& i : kMaps) names.push_back(i.name);
    return names;
}

ColorMap parseColorMap(const std::string& name) {
    for (const MapInfo& i : kMaps)
        if (name == i.name) return i.map;
    throw std::invalid_argument("unknown colour map '" + name + "' (" + colorMapNames() + ")");
}

const char* colorMapName(ColorMap m) { return infoOf(m).name; }
const char* colorMapLabel(ColorMap m) { return infoOf(m).label; }
bool isDiverging(ColorMap m) { return infoOf(m).diverging; }

glm::vec3 sampleColorMap(ColorMap m, float t) {
    switch (m) {
        case ColorMap::Viridis: return interpolate(kViridis, t);
        case ColorMap::CoolWarm: return interpolate(kCoolWarm, t);
        case ColorMap::Cividis: return interpolate(kCividis, t);
        case ColorMap::Batlow: return interpolate(kBatlow, t);
        case ColorMap::Vik: return interpolate(kVik, t);
        case ColorMap::Roma: return interpolate(kRoma, t);
    }
    return interpolate(kViridis, t);
}

glm::vec3 categoricalColor(int i) {
    const char* h = kOkabeItoHex[((i % kCategoricalColors) + kCategoricalColors) % kCategoricalColors];
    glm::vec3 c;
    for (int k = 0; k < 3; ++k) c[k] = float(hexDigit(h[1 + 2 * k]) * 16 + hexDigit(h[2 + 2 * k])) / 255.0f;
    return c;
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
