// The colour maps (image/colormap.hpp): each published table as its source has it (the
// entries below read by hand from the Debian files scripts/colormap-tables.py copies), the
// sequential ones monotone in lightness, the diverging ones lightest in the middle, every map
// a choice of the `map` key, and Okabe-Ito's 8 colours.
#include <gtest/gtest.h>

#include <cmath>

#include "image/colormap.hpp"
#include "viewer/settings.hpp"

using namespace stripview;

namespace colormaps_test {

// CIE L* of an sRGB colour in [0, 1].
double lightness(glm::vec3 c) {
    const auto lin = [](double u) { return u <= 0.04045 ? u / 12.92 : std::pow((u + 0.055) / 1.055, 2.4); };
    const double y = 0.2126 * lin(c.r) + 0.7152 * lin(c.g) + 0.0722 * lin(c.b);
    return y > 0.008856 ? 116 * std::cbrt(y) - 16 : 903.3 * y;
}

struct Entry {
    ColorMap map;
    int index;
    float r, g, b;  // as the source writes them (0..1, or 0..255 / 255)
};

TEST(ColorMaps, TablesMatchTheirSources) {
    const Entry entries[] = {
        // matplotlib/_cm_listed.py, _cividis_data
        {ColorMap::Cividis, 0, 0.000000f, 0.135112f, 0.304751f},
        {ColorMap::Cividis, 1, 0.000000f, 0.138068f, 0.311105f},
        {ColorMap::Cividis, 128, 0.488697f, 0.485318f, 0.471008f},
        {ColorMap::Cividis, 255, 0.995737f, 0.909344f, 0.217772f},
        // gmt-common share/gmt/cpt/SCM/batlow.cpt, vik.cpt (its hinge at 127 | 128), roma.cpt
        {ColorMap::Batlow, 0, 1 / 255.f, 25 / 255.f, 89 / 255.f},
        {ColorMap::Batlow, 128, 130 / 255.f, 130 / 255.f, 49 / 255.f},
        {ColorMap::Batlow, 255, 250 / 255.f, 204 / 255.f, 250 / 255.f},
        {ColorMap::Vik, 0, 0 / 255.f, 18 / 255.f, 97 / 255.f},
        {ColorMap::Vik, 127, 235 / 255.f, 230 / 255.f, 226 / 255.f},
        {ColorMap::Vik, 128, 236 / 255.f, 229 / 255.f, 224 / 255.f},
        {ColorMap::Vik, 255, 89 / 255.f, 0 / 255.f, 8 / 255.f},
        {ColorMap::Roma, 0, 126 / 255.f, 23 / 255.f, 0 / 255.f},
        {ColorMap::Roma, 255, 3 / 255.f, 49 / 255.f, 152 / 255.f},
    };
    for (const Entry& e : entries) {
        const glm::vec3 c = sampleColorMap(e.map, float(e.index) / 255.0f);
        EXPECT_NEAR(c.r, e.r, 1e-5) << colorMapName(e.map) << " " << e.index;
        EXPECT_NEAR(c.g, e.g, 1e-5) << colorMapName(e.map) << " " << e.index;
        EXPECT_NEAR(c.b, e.b, 1e-5) << colorMapName(e.map) << " " << e.index;
        const auto table = colorMapTable(e.map);  // the shader's texture: the same in 8 bits
        EXPECT_EQ(table[size_t(e.index) * 4], std::lround(e.r * 255)) << colorMapName(e.map) << " " << e.index;
        EXPECT_EQ(table[size_t(e.index) * 4 + 2], std::lround(e.b * 255)) << colorMapName(e.map) << " " << e.index;
    }
}

TEST(ColorMaps, SequentialMapsGrowInLightness) {
    for (ColorMap m : colorMaps()) {
        if (isDiverging(m)) continue;
        double previous = lightness(sampleColorMap(m, 0));
        for (int i = 1; i < 256; ++i) {
            const double l = lightness(sampleColorMap(m, float(i) / 255.0f));
            EXPECT_GT(l, previous - 0.05) << colorMapName(m) << " at " << i;  // 8-bit rounding of the tables
            previous = l;
        }
        EXPECT_GT(lightness(sampleColorMap(m, 1)) - lightness(sampleColorMap(m, 0)), 50) << colorMapName(m);
    }
}

TEST(ColorMaps, DivergingMapsAreLightestInTheMiddle) {
    int diverging = 0;
    for (ColorMap m : colorMaps()) {
        if (!isDiverging(m)) continue;
        ++diverging;
        int lightest = 0;
        double best = -1;
        for (int i = 0; i < 256; ++i) {
            const double l = lightness(sampleColorMap(m, float(i) / 255.0f));
            if (l > best) best = l, lightest = i;
        }
        EXPECT_NEAR(lightest, 127.5, 13) << colorMapName(m);
        EXPECT_GT(best - lightness(sampleColorMap(m, 0)), 30) << colorMapName(m);
        EXPECT_GT(best - lightness(sampleColorMap(m, 1)), 30) << colorMapName(m);
    }
    EXPECT_EQ(diverging, 3);  // coolwarm, vik, roma
}

TEST(ColorMaps, EveryMapIsAChoiceOfTheMapKey) {
    const SettingKey* key = findSettingKey("map");
    ASSERT_NE(key, nullptr);
    ASSERT_EQ(key->choices.size(), colorMaps().size());
    for (ColorMap m : colorMaps()) {
        ViewSettings s;
        applySetting(s, "map", colorMapName(m));
        EXPECT_EQ(s.view.map, m);
        EXPECT_EQ(parseColorMap(colorMapName(m)), m);
    }
    EXPECT_THROW(parseColorMap("jet"), std::invalid_argument);
}

TEST(ColorMaps, OkabeItosEightColours) {
    // R's grDevices palette.colors("Okabe-Ito"): black, orange, sky blue, bluish green,
    // yellow, blue, vermillion, reddish purple.
    const int rgb[8][3] = {{0, 0, 0},      {230, 159, 0}, {86, 180, 233}, {0, 158, 115},
                           {240, 228, 66}, {0, 114, 178}, {213, 94, 0},   {204, 121, 167}};
    ASSERT_EQ(kCategoricalColors, 8);
    for (int i = 0; i < 8; ++i)
        for (int k = 0; k < 3; ++k) EXPECT_EQ(std::lround(categoricalColor(i)[k] * 255), rgb[i][k]) << i;
    EXPECT_EQ(categoricalColor(9), categoricalColor(1));  // wraps round
}

}  // namespace colormaps_test
