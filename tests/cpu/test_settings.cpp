// The settings vocabulary (viewer/settings.hpp): every key parsed and written back exactly,
// every bad value refused with the key named and nothing changed, cross-key checks order
// independent, saved view files.
#include <gtest/gtest.h>

#include <random>

#include "io/json_input.hpp"
#include "viewer/settings.hpp"

using namespace stripview;

namespace {

// Random settings over every key, numbers of all magnitudes.
ViewSettings randomSettings(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(-1, 1);
    auto pick = [&](std::initializer_list<const char*> o) { return *(o.begin() + rng() % o.size()); };
    ViewSettings s;
    applySetting(s, "zoom", rng() % 4 == 0 ? "auto" : exactNumber(std::abs(u(rng)) * 1e6));
    applySetting(s, "fraction", exactNumber(0.01 + 0.99 * std::abs(u(rng))));
    applySetting(s, "time", exactNumber(u(rng) * std::pow(10.0, double(rng() % 7) - 3)));
    applySetting(s, "mode", pick({"exact", "simplified"}));
    applySetting(s, "rigid", pick({"0", "1"}));
    applySetting(s, "overlay", pick({"0", "1"}));
    applySetting(s, "normal", pick({"exact", "rotated"}));
    applySetting(s, "field", pick({"0", "1"}));
    applySetting(s, "map", pick({"viridis", "coolwarm"}));
    applySetting(s, "view", pick({"iso", "top", "front", "side"}));
    applySetting(s, "tess", pick({"coarse", "default", "fine"}));
    applySetting(s, "lod", pick({"auto", "fine", "off"}));
    applySetting(s, "speed", exactNumber(0.001 + 99 * std::abs(u(rng))));
    applySetting(s, "loop", pick({"0", "1"}));
    if (rng() % 2) applySetting(s, "focus", std::to_string(rng() % 100) + ":" + std::to_string(100 + rng() % 100));
    applySetting(s, "pick", std::to_string(int(rng() % 2000) - 1));
    applySetting(s, "track", std::to_string(int(rng() % 2000) - 1));
    applySetting(s, "follow", pick({"frame", "position"}));
    applySetting(s, "layout", pick({"auto", "side", "overlay", "single"}));
    applySetting(s, "legend", pick({"0", "1"}));
    const double lo = u(rng) * 1e3;
    applySetting(s, "min", exactNumber(lo));
    applySetting(s, "max", exactNumber(lo + 1e-3 + std::abs(u(rng))));
    applySetting(s, "range", pick({"global", "frame", "fixed"}));
    if (rng() % 3) {
        std::string cam;
        for (int i = 0; i < 6; ++i) cam += exactNumber(u(rng) * 0.3) + ",";
        cam += "0,0,1";
        if (rng() % 2) cam += "," + exactNumber(10 + 60 * std::abs(u(rng)));
        applySetting(s, "cam", cam);
    }
    return s;
}

void expectSame(const ViewSettings& a, const ViewSettings& b) {
    EXPECT_EQ(a.view.autoZoom, b.view.autoZoom);
    if (!a.view.autoZoom) {
        EXPECT_EQ(a.view.zoom, b.view.zoom);
    }
    EXPECT_EQ(a.view.autoFraction, b.view.autoFraction);
    EXPECT_EQ(a.time, b.time);
    EXPECT_EQ(a.view.kinematics.mode, b.view.kinematics.mode);
    EXPECT_EQ(a.view.kinematics.rigidEnds, b.view.kinematics.rigidEnds);
    EXPECT_EQ(a.view.kinematics.normal, b.view.kinematics.normal);
    EXPECT_EQ(a.view.undeformedOverlay, b.view.undeformedOverlay);
    EXPECT_EQ(a.view.fieldColors, b.view.fieldColors);
    EXPECT_EQ(a.view.map, b.view.map);
    EXPECT_EQ(a.view.range, b.view.range);
    EXPECT_EQ(a.view.lod, b.view.lod);
    if (a.view.range == RangeMode::Fixed) {
        EXPECT_EQ(a.view.fixedMin, b.view.fixedMin);
        EXPECT_EQ(a.view.fixedMax, b.view.fixedMax);
    }
    EXPECT_EQ(a.view.view, b.view.view);
    EXPECT_EQ(a.view.tessellation, b.view.tessellation);
    EXPECT_EQ(a.view.focusFirst, b.view.focusFirst);
    EXPECT_EQ(a.view.focusCount, b.view.focusCount);
    EXPECT_EQ(a.speed, b.speed);
    EXPECT_EQ(a.loop, b.loop);
    EXPECT_EQ(a.picked, b.picked);
    EXPECT_EQ(a.track, b.track);
    EXPECT_EQ(a.trackPosition, b.trackPosition);
    EXPECT_EQ(a.layout, b.layout);
    EXPECT_EQ(a.legend, b.legend);
    ASSERT_EQ(bool(a.camera), bool(b.camera));
    if (a.camera) {
        EXPECT_EQ(a.camera->eye, b.camera->eye);
        EXPECT_EQ(a.camera->target, b.camera->target);
        EXPECT_EQ(a.camera->up, b.camera->up);
        EXPECT_EQ(a.camera->fovY, b.camera->fovY);
    }
}

}  // namespace

TEST(Settings, DefaultsAreTheViewersDefaults) {
    const ViewSettings s;
    EXPECT_EQ(formatSettings(s),
              "zoom=auto&mode=exact&rigid=1&overlay=0&normal=exact&field=1&map=viridis&range=global&view=iso"
              "&speed=1&loop=1");
}

TEST(Settings, RandomSettingsReadBackExactly) {
    std::mt19937_64 rng(7);
    for (int i = 0; i < 500; ++i) {
        const ViewSettings s = randomSettings(rng);
        const std::string text = formatSettings(s);
        ViewSettings back;
        ASSERT_EQ(applySettings(back, text), "") << text;
        expectSame(s, back);
        EXPECT_EQ(formatSettings(back), text);
    }
}

TEST(Settings, ShortestExactNumbers) {
    EXPECT_EQ(exactNumber(0.07), "0.07");
    EXPECT_EQ(exactNumber(250), "250");
    EXPECT_EQ(exactNumber(0.1 + 0.2), "0.30000000000000004");
    ViewSettings s;
    applySetting(s, "time", "0.30000000000000004");
    EXPECT_EQ(s.time, 0.1 + 0.2);
}

TEST(Settings, BadValuesNameTheKeyAndChangeNothing) {
    const std::pair<const char*, const char*> bad[] = {
        {"zoom", "big"}, {"zoom", "-1"}, {"zoom", "2e6"}, {"zoom", "nan"}, {"fraction", "0"}, {"fraction", "1.5"},
        {"time", "inf"}, {"time", ""}, {"time", "1s"}, {"mode", "fast"}, {"rigid", "yes"}, {"normal", "flat"},
        {"overlay", "2"}, {"field", ""}, {"map", "jet"}, {"range", "all"}, {"min", "x"}, {"max", "1e999"},
        {"view", "left"}, {"focus", "5:2"}, {"focus", "-1:3"}, {"focus", "1:2:3"}, {"focus", "a:b"},
        {"tess", "huge"}, {"lod", "on"}, {"lod", "1"}, {"speed", "0"}, {"speed", "101"}, {"loop", "maybe"}, {"cam", "1,2,3"},
        {"cam", "0,0,0,0,0,0,0,0,1"}, {"cam", "0,-1,0,0,0,0,0,-1,0"}, {"cam", "0,-1,0,0,0,0,0,0,1,200"},
        {"cam", "0,-1,0,0,0,0,0,0,1,30,1"}, {"pick", "1.5"}, {"pick", "-2"}, {"track", "0.5"}, {"track", "-3"},
        {"follow", "plate"}, {"zooom", "1"}, {"", "1"}};
    ViewSettings s;
    applySetting(s, "zoom", "250");
    const std::string before = formatSettings(s);
    for (const auto& [key, value] : bad) {
        try {
            applySetting(s, key, value);
            ADD_FAILURE() << key << "=" << value << " was taken";
        } catch (const InputError& e) {
            EXPECT_EQ(std::string(e.what()).rfind(std::string(key) + ":", 0), 0u) << e.what();
        }
        EXPECT_EQ(formatSettings(s), before) << key << "=" << value;
    }
}

TEST(Settings, ManyKeysApplyTheGoodOnesAndReportTheBad) {
    ViewSettings s;
    const std::string problems = applySettings(s, "zoom=250&mode=odd&time=0.5&zooom=1&map=coolwarm");
    EXPECT_NE(problems.find("mode:"), std::string::npos) << problems;
    EXPECT_NE(problems.find("zooom: unknown key"), std::string::npos) << problems;
    EXPECT_EQ(s.view.zoom, 250);
    EXPECT_EQ(s.time, 0.5);
    EXPECT_EQ(s.view.map, ColorMap::CoolWarm);
    EXPECT_EQ(s.view.kinematics.mode, KinematicsMode::Exact);
}

TEST(Settings, AFixedRangeIsCheckedOnceAllKeysAreIn) {
    ViewSettings s;
    EXPECT_EQ(applySettings(s, "min=5&max=10&range=fixed"), "");
    EXPECT_EQ(s.view.range, RangeMode::Fixed);
    EXPECT_EQ(s.view.fixedMin, 5);
    EXPECT_EQ(s.view.fixedMax, 10);
    ViewSettings t;
    const std::string problems = applySettings(t, "range=fixed&min=5&max=1&zoom=3");
    EXPECT_NE(problems.find("range: fixed needs min < max"), std::string::npos) << problems;
    EXPECT_EQ(t.view.range, RangeMode::Global);  // the range stays; the other keys apply
    EXPECT_EQ(t.view.zoom, 3);
    ViewSettings u;
    EXPECT_THROW(applySettingsStrict(u, "range=fixed&min=2&max=2", "--state"), InputError);
    EXPECT_EQ(u.view.range, RangeMode::Global);
}

TEST(Settings, APresetViewOrACloseUpReplacesTheCamera) {
    ViewSettings s;
    applySetting(s, "cam", "0,-1,0,0,0,0,0,0,1");
    ASSERT_TRUE(s.camera);
    applySetting(s, "view", "top");
    EXPECT_FALSE(s.camera);
    applySetting(s, "cam", "0,-1,0,0,0,0,0,0,1");
    applySetting(s, "focus", "3:9");
    EXPECT_FALSE(s.camera);
    EXPECT_EQ(s.view.focusFirst, 3u);
    EXPECT_EQ(s.view.focusCount, 7u);
    applySetting(s, "focus", "");
    EXPECT_EQ(s.view.focusCount, 0u);
}

TEST(Settings, ASavedViewFileHasLinesAndComments) {
    ViewSettings s;
    std::vector<std::string> keys;
    EXPECT_EQ(applySettings(s, "# a saved view\r\nzoom=auto\r\n\r\nmode=simplified&loop=0\n#time=9\n", &keys), "");
    EXPECT_TRUE(s.view.autoZoom);
    EXPECT_EQ(s.view.kinematics.mode, KinematicsMode::Simplified);
    EXPECT_FALSE(s.loop);
    EXPECT_TRUE(std::isnan(s.time));
    EXPECT_EQ(keys, (std::vector<std::string>{"zoom", "mode", "loop"}));
}
