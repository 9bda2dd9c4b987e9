// The settings vocabulary (viewer/settings.hpp): every key parsed and written back exactly,
// every bad value refused with the key named and nothing changed, cross-key checks order
// independent, saved view files.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "io/json_input.hpp"
#include "io/number_format.hpp"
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
    applySetting(s, "samples", std::to_string(1 + rng() % 16));
    applySetting(s, "deform", pick({"gpu", "cpu"}));
    applySetting(s, "instancing", pick({"auto", "on", "off"}));
    applySetting(s, "batch", pick({"0", "16", "128", "4096"}));
    const double lo = u(rng) * 1e3;
    applySetting(s, "min", exactNumber(lo));
    applySetting(s, "max", exactNumber(lo + 1e-3 + std::abs(u(rng))));
    applySetting(s, "range", pick({"auto", "global", "symmetric", "frame", "fixed"}));
    applySetting(s, "ticks", std::to_string(3 + rng() % 13));
    applySetting(s, "notation", pick({"auto", "fixed", "scientific"}));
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
    EXPECT_EQ(a.samples, b.samples);
    EXPECT_EQ(a.deform, b.deform);
    EXPECT_EQ(a.instancing, b.instancing);
    EXPECT_EQ(a.batch, b.batch);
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
              "zoom=auto&mode=exact&rigid=1&overlay=0&normal=exact&field=1&map=viridis&range=auto&view=iso"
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
        {"tess", "huge"}, {"lod", "on"}, {"lod", "1"}, {"speed", "0"}, {"speed", "101"}, {"loop", "maybe"}, {"cam", "1,2,3"}, {"samples", "0"}, {"samples", "17"}, {"samples", "2.5"}, {"deform", "fpga"}, {"instancing", "1"}, {"batch", "8"}, {"batch", "-1"},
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

// The web page's start options (PageStart): parsed as every key, checked as the demo chain
// checks itself, never written (a link keeps them in its query, not in the view).
TEST(Settings, TheWebPagesStartOptionsAreKeys) {
    ViewSettings s;
    EXPECT_EQ(s.page.demo.links, DemoParams{}.links);
    EXPECT_EQ(s.page.demo.platesAcross, DemoParams{}.platesAcross);
    const std::string before = formatSettings(s);
    EXPECT_EQ(applySettings(s, "canvas=640x480&webgl=2&links=60&across=3"), "");
    EXPECT_EQ(s.page.canvasWidth, 640);
    EXPECT_EQ(s.page.canvasHeight, 480);
    EXPECT_EQ(s.page.webgl, 2);
    EXPECT_EQ(s.page.demo.links, 60);
    EXPECT_EQ(s.page.demo.platesAcross, 3);
    EXPECT_EQ(formatSettings(s), before);
    for (const char* name : {"canvas", "webgl", "links", "across"}) {
        const SettingKey* k = findSettingKey(name);
        ASSERT_NE(k, nullptr) << name;
        EXPECT_TRUE(k->start) << name;
        EXPECT_EQ(k->frontEnds, unsigned(kWeb)) << name;
    }
    EXPECT_EQ(settingDefault(*findSettingKey("canvas")), "");
    EXPECT_EQ(findSettingKey("canvas")->text(s), "640x480");
    EXPECT_EQ(settingDefault(*findSettingKey("links")), "100");
    // Bad values: one line naming the key; nothing changes.
    const std::pair<const char*, const char*> bad[] = {
        {"canvas", "big"},      {"canvas", "0x10"},  {"canvas", "10x9000"}, {"canvas", "-5x5"}, {"canvas", "5x"},
        {"canvas", "5x5x5"},    {"webgl", "3"},      {"links", "51"},       {"links", "10"},    {"links", "1e5"},
        {"links", "60.5"},      {"across", "0"},     {"across", "65"},      {"across", "x"}};
    for (const auto& [key, value] : bad) {
        ViewSettings t = s;
        try {
            applySetting(t, key, value);
            ADD_FAILURE() << key << "=" << value << " was taken";
        } catch (const InputError& e) {
            const std::string what = e.what();
            EXPECT_EQ(what.rfind(std::string(key) + ": ", 0), 0u) << what;
            EXPECT_EQ(what.find('\n'), std::string::npos) << what;
        }
        EXPECT_EQ(t.page.canvasWidth, 640);
        EXPECT_EQ(t.page.webgl, 2);
        EXPECT_EQ(t.page.demo.links, 60);
        EXPECT_EQ(t.page.demo.platesAcross, 3);
    }
    try {
        applySetting(s, "links", "51");
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("links: must be even", 0), 0u) << e.what();
    }
    try {
        applySetting(s, "across", "65");
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "across: must be in [1, 64] (got 65)");
    }
    try {
        applySetting(s, "canvas", "big");
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "canvas: expected WxH, each 1..8192, got 'big'");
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
    EXPECT_EQ(t.view.range, RangeMode::Auto);  // the range stays; the other keys apply
    EXPECT_EQ(t.view.zoom, 3);
    ViewSettings u;
    EXPECT_THROW(applySettingsStrict(u, "range=fixed&min=2&max=2", "--state"), InputError);
    EXPECT_EQ(u.view.range, RangeMode::Auto);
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

// ---- The table (settingKeys): every key's default, values, effects and documents ----------

namespace settings_table_test {

std::string readWholeFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

const char* const kBegin = "<!-- settings-table: made by settingsMarkdown() (src/viewer/settings.cpp) -->\n";
const char* const kEnd = "<!-- /settings-table -->";

}  // namespace settings_table_test

TEST(SettingsTable, EveryDefaultIsTheViewSettingsDefault) {
    const ViewSettings defaults;
    const std::string written = formatSettings(defaults);
    ASSERT_FALSE(settingKeys().empty());
    for (const SettingKey& k : settingKeys()) {
        const std::string d = settingDefault(k);
        EXPECT_EQ(k.text(defaults), d) << k.name;
        if (d.empty()) continue;  // none: time (the first frame), cam (fitted), colorby, focus
        ViewSettings s;
        applySetting(s, k.name, d);
        EXPECT_EQ(formatSettings(s), written) << k.name << "=" << d;
    }
    EXPECT_EQ(settingDefault(*findSettingKey("zoom")), "auto");
    EXPECT_EQ(settingDefault(*findSettingKey("pulleys")), "cut");
    EXPECT_EQ(settingDefault(*findSettingKey("layout")), "auto");
    EXPECT_EQ(settingDefault(*findSettingKey("time")), "");
}

TEST(SettingsTable, EveryChoiceReadsBackAndIsWrittenUnlessTheDefault) {
    for (const SettingKey& k : settingKeys()) {
        if (k.type != SettingType::Choice && k.type != SettingType::Flag) continue;
        ASSERT_GE(k.choices.size(), 2u) << k.name;
        for (const SettingChoice& c : k.choices) {
            ViewSettings s;
            if (k.name == "min" || k.name == "max") continue;
            applySetting(s, k.name, c.value);
            EXPECT_EQ(k.text(s), c.value) << k.name;
            const std::string text = formatSettings(s);
            const bool written = ("&" + text + "&").find("&" + k.name + "=" + c.value + "&") != std::string::npos;
            EXPECT_EQ(written, !k.start && (k.always || c.value != settingDefault(k))) << text;
            EXPECT_FALSE(c.label.empty()) << k.name << "=" << c.value;
        }
        // A value that is none of them: the message lists them in the table's order.
        ViewSettings s;
        try {
            applySetting(s, k.name, "nonesuch");
            ADD_FAILURE() << k.name << " took nonesuch";
        } catch (const InputError& e) {
            const std::string first = k.type == SettingType::Flag ? "1" : k.choices[0].value;
            EXPECT_EQ(std::string(e.what()).rfind(k.name + ": expected " + first, 0), 0u) << e.what();
        }
    }
}

TEST(SettingsTable, FormatSettingsWritesTheTablesOrder) {
    ViewSettings s;
    ASSERT_EQ(applySettings(s, "layout=side&aa=on&chainmap=1&follow=position&track=3&pick=2"
                               "&focus=1:4&lod=fine&pulleys=off&pins=0&colorby=strain&tess=fine&fraction=0.5&loop=0"
                               "&speed=2&view=top&max=2&min=1&range=fixed&map=coolwarm&field=0&normal=rotated"
                               "&overlay=1&rigid=0&mode=simplified&time=0.25&zoom=3&cam=0,-1,0,0,0,0,0,0,1"),
              "");
    // The same text these settings were written as before the table (links and saved views).
    EXPECT_EQ(formatSettings(s),
              "zoom=3&time=0.25&mode=simplified&rigid=0&overlay=1&normal=rotated&field=0&map=coolwarm&range=fixed"
              "&min=1&max=2&view=top&speed=2&loop=0&fraction=0.5&tess=fine&colorby=strain&pins=0&pulleys=off"
              "&lod=fine&focus=1:4&pick=2&track=3&follow=position&chainmap=1&aa=on&layout=side&cam=0,-1,0,0,0,0,0,0,1");
    std::string order;
    for (const SettingKey& k : settingKeys()) order += k.name + " ";
    EXPECT_EQ(order, "zoom time mode rigid overlay normal field bodyfield map range min max ticks notation view speed loop "
                     "fraction tess "
                     "colorby pins pulleys lod focus pick track follow chainmap aa layout legend fontScale samples deform instancing batch cam "
                     "canvas webgl links across ");
}

// A near miss names the key meant, in a short line; a name like none lists every key.
TEST(SettingsTable, AnUnknownKeyNamesTheClosestOrEveryKey) {
    ViewSettings s;
    try {
        applySetting(s, "pulley", "off");
        ADD_FAILURE() << "pulley was taken";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "pulley: unknown key (did you mean pulleys?)");
    }
    try {
        applySetting(s, "qqqqqqqqq", "off");
        ADD_FAILURE() << "qqqqqqqqq was taken";
    } catch (const InputError& e) {
        const std::string m = e.what();
        std::string every;
        for (const SettingKey& k : settingKeys()) every += (every.empty() ? "" : ", ") + k.name;
        EXPECT_EQ(m, "qqqqqqqqq: unknown key (" + every + ")");
    }
}

TEST(SettingsTable, EffectsSayWhatAViewerRedoes) {
    EXPECT_EQ(settingEffects("tess"), unsigned(kRemesh | kExtent));
    EXPECT_EQ(settingEffects("zoom"), unsigned(kExtent));
    EXPECT_EQ(settingEffects("view"), unsigned(kRefit));
    EXPECT_EQ(settingEffects("focus"), unsigned(kRefit));
    EXPECT_EQ(settingEffects("cam"), unsigned(kCamera | kAnchor));
    EXPECT_EQ(settingEffects("colorby"), unsigned(kRescan));
    EXPECT_EQ(settingEffects("track") & kAnchor, unsigned(kAnchor));
    EXPECT_EQ(settingEffects("map"), unsigned(kRedraw));
    EXPECT_EQ(settingEffects("nonesuch"), unsigned(kRedraw));
    for (const char* extent : {"zoom", "fraction", "mode", "rigid", "overlay", "tess", "pins", "pulleys"})
        EXPECT_TRUE(settingEffects(extent) & kExtent) << extent;
}

TEST(SettingsTable, TheJsonIsTheTable) {
    const nlohmann::json j = nlohmann::json::parse(settingsJson());
    ASSERT_EQ(j.size(), settingKeys().size());
    for (size_t i = 0; i < j.size(); ++i) {
        const SettingKey& k = settingKeys()[i];
        EXPECT_EQ(j[i]["name"], k.name);
        EXPECT_EQ(j[i]["type"], settingTypeName(k.type));
        EXPECT_EQ(j[i]["default"], settingDefault(k));
        ASSERT_EQ(j[i]["choices"].size(), k.choices.size()) << k.name;
        for (size_t c = 0; c < k.choices.size(); ++c) {
            EXPECT_EQ(j[i]["choices"][c]["value"], k.choices[c].value);
            EXPECT_EQ(j[i]["choices"][c]["label"], k.choices[c].label);
        }
    }
    EXPECT_EQ(j[size_t(findSettingKey("range") - settingKeys().data())]["choices"][4]["menu"], false);  // fixed
    EXPECT_EQ(j[size_t(findSettingKey("tess") - settingKeys().data())]["effects"], nlohmann::json({"extent", "remesh"}));
    for (size_t i = 0; i < j.size(); ++i) EXPECT_EQ(j[i]["start"], settingKeys()[i].start) << settingKeys()[i].name;
}

// A page checkbox's values are values of its key: checked and unchecked each parse and read
// back (unchecked "" leaves the value to the number box beside it).
TEST(SettingsTable, ACheckboxSetsValuesOfItsKey) {
    const nlohmann::json j = nlohmann::json::parse(settingsJson());
    int boxes = 0;
    for (size_t i = 0; i < j.size(); ++i) {
        const SettingKey& k = settingKeys()[i];
        ASSERT_EQ(j[i].contains("checkbox"), k.checkbox.has_value()) << k.name;
        if (!k.checkbox) continue;
        ++boxes;
        EXPECT_EQ(j[i]["checkbox"]["on"], k.checkbox->on);
        EXPECT_EQ(j[i]["checkbox"]["off"], k.checkbox->off);
        for (const std::string& v : {k.checkbox->on, k.checkbox->off}) {
            if (v.empty()) continue;
            ViewSettings s;
            applySetting(s, k.name, v);
            EXPECT_EQ(k.text(s), v) << k.name;
        }
    }
    EXPECT_EQ(boxes, 2);  // zoom's auto, lod
    EXPECT_EQ(findSettingKey("lod")->checkbox->off, "off");
}

// docs/settings.md's table is settingsMarkdown()'s text. To update it: run this test with
// STRIPVIEW_UPDATE_DOCS=1, which writes the section between the markers.
TEST(SettingsTable, TheDocsTableIsTheTables) {
    using namespace settings_table_test;
    const std::string path = std::string(STRIPVIEW_TEST_DATA) + "/../../docs/settings.md";
    std::string page = readWholeFile(path);
    const size_t begin = page.find(kBegin), end = page.find(kEnd);
    ASSERT_NE(begin, std::string::npos) << path << " lacks " << kBegin;
    ASSERT_NE(end, std::string::npos) << path << " lacks " << kEnd;
    ASSERT_LT(begin, end);
    const size_t from = begin + std::strlen(kBegin);
    const std::string want = settingsMarkdown();
    if (std::getenv("STRIPVIEW_UPDATE_DOCS")) {
        page.replace(from, end - from, want);
        std::ofstream(path, std::ios::binary) << page;
        return;
    }
    EXPECT_EQ(page.substr(from, end - from), want)
        << "docs/settings.md's settings table is not settingsMarkdown()'s: run stripview_cpu_tests "
           "--gtest_filter=SettingsTable.TheDocsTableIsTheTables with STRIPVIEW_UPDATE_DOCS=1";
    for (const SettingKey& k : settingKeys()) EXPECT_NE(want.find("| `" + k.name + "` |"), std::string::npos) << k.name;
}
