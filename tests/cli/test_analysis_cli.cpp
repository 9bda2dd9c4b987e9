// `stripview history`, `map` and `info`'s worst plates against independent computations:
// the history's numbers against the file's bytes parsed here by docs/results-format.md (not
// through the reader), the probe against a brute-force nearest midpoint, the map's PNG size
// and its stationary bands, and bad inputs as one line, exit 2, no file.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "image/image.hpp"
#include "support/raw_results.hpp"
#include "support/run_process.hpp"

using stripview::test::hermitePeak;
using stripview::test::parseRaw;
using stripview::test::RawFile;
using stripview::test::readCsv;
using stripview::test::readFile;
using stripview::test::runStripview;
using stripview::test::expectRefusedRun;
using stripview::test::shellQuote;
using stripview::test::TempDir;

namespace {

// A small demo chain without rigid bodies: 60 links x 2 plates, 40 frames.
std::string demoFile(const TempDir& d) {
    const std::string path = d / "demo.svr";
    const auto r = runStripview("demo --links 60 --across 2 --frames 40 --duration 2 --no-pins --no-pulleys -o " +
                                shellQuote(path));
    EXPECT_EQ(r.status, 0) << r.err;
    return path;
}

}  // namespace

TEST(HistoryCli, ValuesEqualTheFileBytes) {
    TempDir d;
    const std::string svr = demoFile(d);
    const RawFile raw = parseRaw(svr);
    ASSERT_EQ(raw.fields.size(), 3u);
    const auto r = runStripview("history " + shellQuote(svr) + " --plates 7,93 --quantity strain,field:stress_minus_z,tension -o " +
                                shellQuote(d / "h.csv"));
    ASSERT_EQ(r.status, 0) << r.err;
    const auto rows = readCsv(readFile(d / "h.csv"));
    ASSERT_EQ(rows.size(), raw.times.size() + 1);
    EXPECT_EQ(rows[0], (std::vector<std::string>{"time [s]", "plate 7 strain", "plate 7 stress_minus_z [MPa]",
                                                  "plate 7 tension [N]", "plate 93 strain",
                                                  "plate 93 stress_minus_z [MPa]", "plate 93 tension [N]"}));
    const size_t plates[2] = {7, 93};
    for (size_t k = 0; k < raw.times.size(); ++k) {
        const auto& row = rows[k + 1];
        ASSERT_EQ(row.size(), 7u);
        EXPECT_EQ(std::stod(row[0]), raw.times[k]);
        for (int j = 0; j < 2; ++j) {
            const size_t i = plates[j];
            const double strain = glm::length(raw.chord(k, i)) / raw.pitch[raw.type[i]] - 1;
            EXPECT_NEAR(std::stod(row[1 + 3 * j]), strain, 1e-12) << "frame " << k << " plate " << i;
            const double s = hermitePeak(raw.field(k, i, 1)), t = hermitePeak(raw.field(k, i, 2));
            EXPECT_NEAR(std::stod(row[2 + 3 * j]), s, 1e-6 * std::max(1.0, std::abs(s)));
            EXPECT_NEAR(std::stod(row[3 + 3 * j]), t, 1e-6 * std::max(1.0, std::abs(t)));
        }
    }
}

TEST(HistoryCli, ProbePicksTheNearestMidpointAtEveryFrame) {
    TempDir d;
    const std::string svr = demoFile(d);
    const RawFile raw = parseRaw(svr);
    // A point a little off the chain where plate 10 is at frame 0: the chain runs through it.
    const glm::dvec3 probe = raw.midpoint(0, 10) + glm::dvec3(0.001, 0.002, 0.0005);
    char point[128];
    std::snprintf(point, sizeof point, "%.17g,%.17g,%.17g", probe.x, probe.y, probe.z);
    const auto r = runStripview("history " + shellQuote(svr) + " --probe " + point + " --quantity strain,field:stress -o " +
                                shellQuote(d / "p.json"));
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(readFile(d / "p.json"));
    ASSERT_EQ(j["columns"][0]["name"], "probe plate");
    ASSERT_EQ(j["columns"][1]["name"], "probe strain");
    ASSERT_EQ(j["columns"][2]["name"], "probe stress [MPa]");
    std::set<long> seen;
    for (size_t k = 0; k < raw.times.size(); ++k) {
        size_t best = 0;
        double bestD = INFINITY;
        for (size_t i = 0; i < raw.plates; ++i) {
            const double dist = glm::length(raw.midpoint(k, i) - probe);
            if (dist < bestD) bestD = dist, best = i;
        }
        EXPECT_EQ(j["values"][0][k].get<double>(), double(best)) << "frame " << k;
        const double strain = glm::length(raw.chord(k, best)) / raw.pitch[raw.type[best]] - 1;
        EXPECT_NEAR(j["values"][1][k].get<double>(), strain, 1e-12);
        EXPECT_NEAR(j["values"][2][k].get<double>(), hermitePeak(raw.field(k, best, 0)), 1e-4);
        seen.insert(long(best));
    }
    EXPECT_GT(seen.size(), 5u) << "the chain should run through the probe";
}

TEST(HistoryCli, PlotsArePngAndSvgWithACurvePerPlate) {
    TempDir d;
    const std::string svr = demoFile(d);
    auto r = runStripview("history " + shellQuote(svr) + " --plates 3,4 --quantity strain,field:stress --width 700 --height 500 -o " +
                          shellQuote(d / "h.png"));
    ASSERT_EQ(r.status, 0) << r.err;
    const stripview::Image img = stripview::readPng(d / "h.png");
    EXPECT_EQ(img.width, 700);
    EXPECT_EQ(img.height, 500);
    // The first two palette colours (the two plates' curves: Okabe-Ito's orange, sky blue;
    // antialiased, so by hue: plate 4's curve lies over most of plate 3's, the legend's
    // swatches alone are some 50 orange pixels).
    size_t blue = 0, orange = 0;
    for (size_t p = 0; p < img.rgba.size(); p += 4) {
        const int r = img.rgba[p], g = img.rgba[p + 1], b = img.rgba[p + 2];
        blue += b - r > 100;
        orange += r - b > 100 && r > g;
    }
    EXPECT_GT(blue, 200u);
    EXPECT_GT(orange, 100u);
    if (!STRIPVIEW_WITH_CAIRO) return;  // no SVG (test_plot_files_cli.cpp)
    r = runStripview("history " + shellQuote(svr) + " --plates 3,4 --quantity strain,field:stress -o " + shellQuote(d / "h.svg"));
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string svg = readFile(d / "h.svg");
    EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
    // Cairo's paths: a curve is a stroked path in its colour (2 plates x 2 quantities).
    size_t orangePaths = 0, bluePaths = 0;
    for (size_t at = svg.find("stroke:rgb(90.196"); at != std::string::npos; at = svg.find("stroke:rgb(90.196", at + 1)) ++orangePaths;
    for (size_t at = svg.find("stroke:rgb(33.725"); at != std::string::npos; at = svg.find("stroke:rgb(33.725", at + 1)) ++bluePaths;
    EXPECT_EQ(orangePaths, 2u);
    EXPECT_EQ(bluePaths, 2u);
    EXPECT_NE(svg.find(">plate 3<"), std::string::npos);
    EXPECT_NE(svg.find(">stress [MPa]<"), std::string::npos);
}

TEST(MapCli, PngOfTheRequestedSize) {
    TempDir d;
    const std::string svr = demoFile(d);
    for (const char* by : {"plate", "position"}) {
        const auto r = runStripview("map " + shellQuote(svr) + " --quantity field:stress --by " + by +
                                    " --width 640 --height 360 --range frame --colormap coolwarm -o " + shellQuote(d / "m.png"));
        ASSERT_EQ(r.status, 0) << r.err;
        const stripview::Image img = stripview::readPng(d / "m.png");
        EXPECT_EQ(img.width, 640);
        EXPECT_EQ(img.height, 360);
    }
}

// The spans and wraps stay where they are while the plates run through them: a position column
// varies over time much less than a plate's column does.
TEST(MapCli, ByPositionShowsStationaryBands) {
    TempDir d;
    const std::string svr = demoFile(d);
    auto temporalSpread = [&](const char* by) {
        const auto r = runStripview("map " + shellQuote(svr) + " --quantity strain --by " + by + " --bins 60 -o " +
                                    shellQuote(d / "m.csv"));
        EXPECT_EQ(r.status, 0) << r.err;
        const auto rows = readCsv(readFile(d / "m.csv"));
        EXPECT_EQ(rows.size(), 41u);
        double sum = 0;
        const size_t columns = rows[0].size() - 1;
        for (size_t c = 1; c <= columns; ++c) {
            double lo = INFINITY, hi = -INFINITY;
            for (size_t k = 1; k < rows.size(); ++k) {
                const double v = std::stod(rows[k][c]);
                lo = std::min(lo, v), hi = std::max(hi, v);
            }
            sum += hi - lo;
        }
        return sum / double(columns);
    };
    const double byPlate = temporalSpread("plate"), byPosition = temporalSpread("position");
    EXPECT_GT(byPlate, 0);
    EXPECT_LT(byPosition, 0.35 * byPlate) << "by plate " << byPlate << ", by position " << byPosition;
}

TEST(InfoCli, NamesTheWorstPlates) {
    TempDir d;
    const std::string svr = demoFile(d);
    const RawFile raw = parseRaw(svr);
    const auto r = runStripview("info " + shellQuote(svr) + " --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["worst"].size(), 4u);  // strain and three fields
    // Brute force over the bytes: the largest |strain| and |stress peak|.
    double worstStrain = -1, worstStress = -1;
    for (size_t k = 0; k < raw.times.size(); ++k)
        for (size_t i = 0; i < raw.plates; ++i) {
            worstStrain = std::max(worstStrain, std::abs(glm::length(raw.chord(k, i)) / raw.pitch[raw.type[i]] - 1));
            worstStress = std::max(worstStress, std::abs(hermitePeak(raw.field(k, i, 0))));
        }
    EXPECT_EQ(j["worst"][0]["quantity"], "strain");
    EXPECT_NEAR(std::abs(j["worst"][0]["value"].get<double>()), worstStrain, 1e-12);
    EXPECT_EQ(j["worst"][1]["quantity"], "field:stress");
    EXPECT_NEAR(std::abs(j["worst"][1]["value"].get<double>()), worstStress, 1e-4);
    const size_t k = j["worst"][1]["frame"], i = j["worst"][1]["plate"];
    EXPECT_NEAR(std::abs(hermitePeak(raw.field(k, i, 0))), worstStress, 1e-4);
    EXPECT_EQ(j["worst"][1]["time"].get<double>(), raw.times[k]);
    const auto text = runStripview("info " + shellQuote(svr));
    EXPECT_NE(text.out.find("worst stress: plate " + std::to_string(i) + ", "), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("(frame " + std::to_string(k) + ")"), std::string::npos);
}

TEST(AnalysisCli, BadInputIsOneLineAndNoFile) {
    TempDir d;
    const std::string svr = demoFile(d);
    const std::string f = shellQuote(svr), out = shellQuote(d / "out.csv");
    expectRefusedRun("history " + f + " --plates 120 -o " + out, "plate 120 out of range (120 plates", d);
    expectRefusedRun("history " + f + " --plates 1,x -o " + out, "--plates: 'x'", d);
    expectRefusedRun("history " + f + " --plates 1 --quantity strian -o " + out, "no field or quantity 'strian'", d);
    expectRefusedRun("history " + f + " --plates 1 --quantity max:strain -o " + out, "an envelope has no time history", d);
    expectRefusedRun("history " + f + " --probe 1,2 -o " + out, "--probe: expected X,Y,Z", d);
    expectRefusedRun("history " + f + " --probe 1,2,nan -o " + out, "--probe: expected X,Y,Z", d);
    expectRefusedRun("history " + f + " --plates 1 -o " + shellQuote(d / "h.txt"), STRIPVIEW_WITH_CAIRO ? "end the name in .csv, .json, .png, .jpg, .jpeg, .svg or .pdf" : "end the name in .csv, .json, .png, .jpg or .jpeg", d);
    expectRefusedRun("history " + f + " -o " + out, "give --plates, --probe or both", d);
    expectRefusedRun("history " + shellQuote(d / "missing.svr") + " --plates 1 -o " + out, "missing.svr", d);
    expectRefusedRun("map " + f + " --quantity stres -o " + shellQuote(d / "m.png"), "no field or quantity 'stres'", d);
    expectRefusedRun("map " + f + " -o " + shellQuote(d / "m.tiff"), STRIPVIEW_WITH_CAIRO ? "end the name in .png, .jpg, .jpeg, .svg, .pdf or .csv" : "end the name in .png, .jpg, .jpeg or .csv", d);
    expectRefusedRun("map " + f + " --range fixed -o " + shellQuote(d / "m.png"), "--range-min < --range-max", d);
    expectRefusedRun("map " + f + " --by time -o " + shellQuote(d / "m.png"), "--by", d);
}
