// Options that gave wrong numbers without a word (issue 35, classes 5, 7 and 8): two runs'
// fields paired by name, diff:Q only with --compare, CSV headers per RFC 4180, --focus,
// --time, --range, demo's output form, non-finite and negative numbers, deform's normals,
// GIF frame rates, bench's plate counts, and video messages naming the option given.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "chain/memory_source.hpp"
#include "chain/results_file.hpp"
#include "support/run_process.hpp"

using namespace stripview;
namespace t = stripview::test;
using t::expectOneLineError;
using t::readFile;
using t::runStripview;
using t::shellQuote;
using t::TempDir;

namespace {

using Rows = std::vector<std::vector<std::string>>;

// RFC 4180, independent of the code under test: cells split at commas outside quotes, "" a
// quote inside them, a line break outside quotes ends a row.
Rows parseRfc4180(const std::string& text) {
    Rows rows(1, std::vector<std::string>(1));
    bool quoted = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quoted) {
            if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') rows.back().back() += '"', ++i;
            else if (c == '"') quoted = false;
            else rows.back().back() += c;
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            rows.back().emplace_back();
        } else if (c == '\n') {
            rows.emplace_back(1);
        } else if (c != '\r') {
            rows.back().back() += c;
        }
    }
    if (rows.back().size() == 1 && rows.back()[0].empty()) rows.pop_back();
    return rows;
}

// Two plates, frames at 0 and 1 s, each field constant along the plates and over time:
// field i has the value values[i] everywhere.
std::string fieldRun(const TempDir& d, const std::string& name, const std::vector<FieldInfo>& fields,
                     const std::vector<double>& values) {
    ChainInfo info;
    PlateType type;
    type.name = "plate";
    info.types = {type};
    info.plateType = {0, 0};
    info.frameTimes = {0, 1};
    info.fields = fields;
    std::vector<StripState> states;
    std::vector<glm::dvec4> more;
    for (int frame = 0; frame < 2; ++frame)
        for (int plate = 0; plate < 2; ++plate) {
            StripState s;
            s.A = {-0.00435 + 0.0087 * plate, 0, 0};
            s.B = {0.00435 + 0.0087 * plate, 0, 0};
            s.f0 = s.f1 = values[0];
            s.g0 = s.g1 = 0;
            states.push_back(s);
            for (size_t f = 1; f < fields.size(); ++f) more.push_back({values[f], 0, values[f], 0});
        }
    MemorySource source(info, states, more, {});
    const std::string path = d / name;
    writeResults(path, source);
    return path;
}

std::string demoRun(const TempDir& d, const std::string& name = "d.svr") {
    const std::string path = d / name;
    const auto r = runStripview("demo --links 50 --across 2 --frames 3 -o " + shellQuote(path));
    EXPECT_EQ(r.status, 0) << r.err;
    return path;
}

// The column whose header starts with `prefix` and holds `part`, or -1.
int column(const Rows& rows, const std::string& prefix, const std::string& part) {
    for (size_t c = 0; c < rows.at(0).size(); ++c) {
        const std::string& h = rows[0][c];
        if (h.rfind(prefix, 0) == 0 && h.find(part) != std::string::npos) return int(c);
    }
    return -1;
}

const std::vector<FieldInfo> kTensionStress = {{"tension", "N"}, {"stress", "MPa"}};
const std::vector<FieldInfo> kStressTension = {{"stress", "MPa"}, {"tension", "N"}};

// A video command in a build without video (the board builds), which says only that.
bool noVideo(const std::string& args) { return !STRIPVIEW_WITH_VIDEO && args.rfind("video", 0) == 0; }

}  // namespace

// A: tension 5, stress 100; B the same fields in the other order, stress 40, tension 7. By
// index A's stress met B's tension (100 - 7 = 93); by name it is 100 - 40 = 60.
TEST(HardeningOptionsCli, HistoryCompareTakesBsFieldByName) {
    TempDir d;
    const std::string a = fieldRun(d, "a.svr", kTensionStress, {5, 100});
    const std::string b = fieldRun(d, "b.svr", kStressTension, {40, 7});
    const std::string out = d / "h.csv";
    const auto r = runStripview("history " + shellQuote(a) + " --compare " + shellQuote(b) +
                                " --plates 0 --quantity field:stress -o " + shellQuote(out));
    ASSERT_EQ(r.status, 0) << r.err;
    const Rows rows = parseRfc4180(readFile(out));
    ASSERT_GE(rows.size(), 3u);
    const int bCol = column(rows, "B ", "stress"), dCol = column(rows, "A - B ", "stress");
    ASSERT_GE(bCol, 0) << rows[0].size();
    ASSERT_GE(dCol, 0);
    for (size_t row = 1; row < rows.size(); ++row) {
        EXPECT_DOUBLE_EQ(std::stod(rows[row][size_t(bCol)]), 40);
        EXPECT_DOUBLE_EQ(std::stod(rows[row][size_t(dCol)]), 60);
    }
}

TEST(HardeningOptionsCli, MapCompareTakesBsFieldByName) {
    TempDir d;
    const std::string a = fieldRun(d, "a.svr", kTensionStress, {5, 100});
    const std::string b = fieldRun(d, "b.svr", kStressTension, {40, 7});
    const std::string out = d / "m.csv";
    const auto r = runStripview("map " + shellQuote(a) + " --compare " + shellQuote(b) +
                                " --quantity field:stress -o " + shellQuote(out));
    ASSERT_EQ(r.status, 0) << r.err;
    const Rows rows = parseRfc4180(readFile(out));
    ASSERT_EQ(rows.size(), 3u);
    ASSERT_EQ(rows[0].size(), 3u);
    EXPECT_EQ(rows[0][1].rfind("A - B stress", 0), 0u) << rows[0][1];
    for (size_t row = 1; row < 3; ++row)
        for (size_t c = 1; c < 3; ++c) EXPECT_DOUBLE_EQ(std::stod(rows[row][c]), 60) << row << " " << c;
}

TEST(HardeningOptionsCli, CompareRefusesABWithoutTheField) {
    TempDir d;
    const std::string a = fieldRun(d, "a.svr", kTensionStress, {5, 100});
    const std::string b = fieldRun(d, "only-tension.svr", {{"tension", "N"}, {"contact", "N"}}, {7, 1});
    const std::string pa = shellQuote(a), pb = shellQuote(b);
    for (const std::string& args :
         {"history " + pa + " --compare " + pb + " --plates 0 --quantity field:stress -o " + shellQuote(d / "h.csv"),
          "map " + pa + " --compare " + pb + " --quantity field:stress -o " + shellQuote(d / "m.csv")}) {
        const auto r = runStripview(args);
        expectOneLineError(r, "only-tension.svr");
        EXPECT_NE(r.err.find("'stress'"), std::string::npos) << r.err;
    }
    // The same name in another unit is not the same field either.
    const std::string pascal = fieldRun(d, "pascal.svr", {{"tension", "N"}, {"stress", "Pa"}}, {5, 1e8});
    const auto r = runStripview("history " + pa + " --compare " + shellQuote(pascal) +
                                " --plates 0 --quantity field:stress -o " + shellQuote(d / "h.csv"));
    expectOneLineError(r, "pascal.svr");
    EXPECT_FALSE(t::exists(d / "h.csv"));
    EXPECT_FALSE(t::exists(d / "m.csv"));
}

// render's side by side colours both runs by A's first field, found in B by its name.
TEST(HardeningOptionsCli, RenderCompareRefusesABWithoutAsField) {
    TempDir d;
    const std::string a = fieldRun(d, "a.svr", kTensionStress, {5, 100});
    const std::string b = fieldRun(d, "b.svr", {{"stress", "MPa"}, {"contact", "N"}}, {40, 1});
    const auto r = runStripview("render " + shellQuote(a) + " --compare " + shellQuote(b) + " -o " +
                                shellQuote(d / "x.png"));
    expectOneLineError(r, "no field 'tension'");
    EXPECT_FALSE(t::exists(d / "x.png"));
    // The viewers alike (viewer/compare.hpp openCompareRun): B would show its own first field.
    const auto v = runStripview("view " + shellQuote(a) + " --compare " + shellQuote(b) +
                                " --backend headless --frames 1 --paused");
    expectOneLineError(v, "no field 'tension'");
}

TEST(HardeningOptionsCli, DifferenceQuantityNeedsCompare) {
    TempDir d;
    const std::string a = shellQuote(demoRun(d));
    for (const std::string& args : {"history " + a + " --plates 0 --quantity diff:strain -o " + shellQuote(d / "h.csv"),
                                    "map " + a + " --quantity diff:field:stress -o " + shellQuote(d / "m.csv")}) {
        const auto r = runStripview(args);
        expectOneLineError(r, "--quantity: diff:");
        EXPECT_NE(r.err.find("--compare"), std::string::npos) << r.err;
    }
    EXPECT_FALSE(t::exists(d / "h.csv"));
    EXPECT_FALSE(t::exists(d / "m.csv"));
}

// A field named with a quote, its unit with a comma and quotes (a name with a comma cannot be
// asked for in a comma separated --quantity): every header of history and map keeps its columns.
TEST(HardeningOptionsCli, CsvHeadersAreQuotedPerRfc4180) {
    TempDir d;
    const std::string name = "von \"Mises\" stress", unit = "MPa, \"peak\"";
    const std::string a = fieldRun(d, "a.svr", {{name, unit}}, {100});
    const std::string b = fieldRun(d, "b.svr", {{name, unit}}, {40});
    const std::string q = shellQuote("field:" + name);
    struct Case {
        std::string args, out;
    };
    const std::vector<Case> cases = {
        {"history " + shellQuote(a) + " --plates 0,1 --quantity " + q, "h.csv"},
        {"history " + shellQuote(a) + " --compare " + shellQuote(b) + " --plates 0 --quantity " + q, "hc.csv"},
        {"map " + shellQuote(a) + " --quantity " + q, "m.csv"},
        {"map " + shellQuote(a) + " --compare " + shellQuote(b) + " --quantity " + q, "mc.csv"},
    };
    for (const Case& c : cases) {
        const auto r = runStripview(c.args + " -o " + shellQuote(d / c.out));
        ASSERT_EQ(r.status, 0) << c.args << "\n" << r.err;
        const Rows rows = parseRfc4180(readFile(d / c.out));
        ASSERT_GE(rows.size(), 2u) << c.out;
        for (const auto& row : rows) EXPECT_EQ(row.size(), rows[0].size()) << c.out;
        EXPECT_EQ(rows[0][0], "time [s]");
        for (size_t i = 1; i < rows[0].size(); ++i) {
            EXPECT_NE(rows[0][i].find(name), std::string::npos) << c.out << ": " << rows[0][i];
            EXPECT_NE(rows[0][i].find("[" + unit + "]"), std::string::npos) << c.out << ": " << rows[0][i];
        }
    }
}

TEST(HardeningOptionsCli, FocusIsTwoPlateIndicesInTheChain) {
    TempDir d;
    const std::string a = shellQuote(demoRun(d));  // 100 plates
    const std::string png = " -o " + shellQuote(d / "x.png");
    for (const std::string& focus : {"1:-1", "0:-1", "5:2", "-1:3", "1:2:3", "a:b", "0:100"}) {
        SCOPED_TRACE(focus);
        for (const std::string& args :
             {"render " + a + png, "view " + a + " --backend headless --frames 1", "video " + a + " -o " + shellQuote(d / "v.mp4"),
              std::string("bench --plates 100 --frames 1")}) {
            if (focus == std::string("0:100") && args.rfind("bench", 0) == 0) continue;  // bench checks it in GL
            if (noVideo(args)) continue;
            const auto r = runStripview(args + " --focus " + focus, "", 60);
            expectOneLineError(r, "--focus");
        }
        const auto r = runStripview("render " + a + png + " --state " + shellQuote("focus=" + focus));
        expectOneLineError(r, "focus");
    }
    EXPECT_FALSE(t::exists(d / "x.png"));
    EXPECT_FALSE(t::exists(d / "v.mp4"));
}

TEST(HardeningOptionsCli, TimeOutsideTheRunIsRefused) {
    TempDir d;
    const std::string a = shellQuote(demoRun(d));  // frames at 0, 2/3 and 4/3 s
    for (const std::string& time : {"99", "-0.5", "1.34"}) {
        SCOPED_TRACE(time);
        for (const std::string& args :
             {"render " + a + " -o " + shellQuote(d / "x.png"), "export " + a + " -o " + shellQuote(d / "x.ply"),
              "view " + a + " --backend headless --frames 1",
              "video " + a + " --sweep-zoom 0:10 -o " + shellQuote(d / "v.gif")}) {
            if (noVideo(args)) continue;
            const auto r = runStripview(args + " --time " + time);
            expectOneLineError(r, "--time: " + time + " s is outside the run's times 0 .. 1.33");
        }
        const auto r = runStripview("render " + a + " -o " + shellQuote(d / "x.png") + " --state time=" + time);
        expectOneLineError(r, "--state time");
    }
    EXPECT_FALSE(t::exists(d / "x.png"));
    EXPECT_FALSE(t::exists(d / "x.ply"));
    EXPECT_FALSE(t::exists(d / "v.gif"));
}

TEST(HardeningOptionsCli, FixedRangeNeedsBothBoundsAndBoundsNeedFixed) {
    TempDir d;
    const std::string a = shellQuote(demoRun(d));
    const std::vector<std::string> fronts = {"render " + a + " -o " + shellQuote(d / "x.png"),
                                             "view " + a + " --backend headless --frames 1",
                                             "video " + a + " -o " + shellQuote(d / "v.mp4"),
                                             "map " + a + " -o " + shellQuote(d / "m.png")};
    for (const std::string& front : fronts) {
        SCOPED_TRACE(front);
        if (noVideo(front)) continue;
        expectOneLineError(runStripview(front + " --range fixed --range-max 3"), "--range fixed: needs --range-min < --range-max");
        expectOneLineError(runStripview(front + " --range fixed --range-min -3"), "--range fixed: needs --range-min < --range-max");
        expectOneLineError(runStripview(front + " --range-min -3"), "only with --range fixed");
        expectOneLineError(runStripview(front + " --range frame --range-max 3"), "only with --range fixed");
    }
    expectOneLineError(runStripview(fronts[0] + " --state " + shellQuote("range=fixed&max=3")), "--range fixed");
    expectOneLineError(runStripview(fronts[0] + " --state min=1"), "only with --range fixed");
    EXPECT_FALSE(t::exists(d / "x.png"));
    EXPECT_FALSE(t::exists(d / "m.png"));
}

TEST(HardeningOptionsCli, DemoWritesTheFormItsNameSays) {
    TempDir d;
    const std::string csv = d / "d.csv";
    ASSERT_EQ(runStripview("demo --links 50 --across 2 --frames 2 -o " + shellQuote(csv)).status, 0);
    EXPECT_EQ(readFile(csv).rfind("# stripview results, CSV form", 0), 0u);
    const auto info = runStripview("info " + shellQuote(csv));
    EXPECT_EQ(info.status, 0) << info.err;
    EXPECT_NE(info.out.find("CSV form"), std::string::npos) << info.out;
    EXPECT_NE(info.out.find("plates        100"), std::string::npos) << info.out;
    const std::string upper = d / "D.SVR";
    ASSERT_EQ(runStripview("demo --links 50 --across 2 --frames 2 -o " + shellQuote(upper)).status, 0);
    EXPECT_EQ(readFile(upper).compare(0, 4, readFile(demoRun(d, "e.svr")), 0, 4), 0);
    for (const std::string& name : {"d.txt", "d", "d.csv.tmp"}) {
        expectOneLineError(runStripview("demo -o " + shellQuote(d / name)), "end the name in .svr or .csv");
        EXPECT_FALSE(t::exists(d / name));
    }
}

TEST(HardeningOptionsCli, NonFiniteNumbersAreRefusedByEveryCommand) {
    TempDir d;
    const std::string a = shellQuote(demoRun(d));
    struct Case {
        std::string args, option;
    };
    const std::string mp4 = " -o " + shellQuote(d / "v.mp4");
    const std::vector<Case> cases = {
        {"video " + a + mp4 + " --from nan", "--from"},
        {"video " + a + mp4 + " --to inf", "--to"},
        {"video " + a + mp4 + " --sweep-zoom 0:3 --duration nan", "--duration"},
        {"video " + a + mp4 + " --from 1e999", "--from"},
        {"history " + a + " --plates 0 --from nan -o " + shellQuote(d / "h.csv"), "--from"},
        {"history " + a + " --plates 0 --to=-inf -o " + shellQuote(d / "h.csv"), "--to"},
        {"map " + a + " --to nan -o " + shellQuote(d / "m.csv"), "--to"},
        {"map " + a + " --range fixed --range-min nan --range-max 1 -o " + shellQuote(d / "m.csv"), "--range-min"},
        {"bench --plates 100 --budget nan", "--budget"},
        {"bench --plates 100 --zoom inf", "--zoom"},
        {"demo --ratio nan -o " + shellQuote(d / "x.svr"), "--ratio"},
        {"demo --duration inf -o " + shellQuote(d / "x.svr"), "--duration"},
        {"render " + a + " --time nan -o " + shellQuote(d / "x.png"), "--time"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.args);
        expectOneLineError(runStripview(c.args), c.option);
    }
    for (const char* out : {"v.mp4", "h.csv", "m.csv", "x.svr", "x.png"}) EXPECT_FALSE(t::exists(d / out)) << out;
}

TEST(HardeningOptionsCli, NegativeAndNonDecimalIntegersAreRefused) {
    TempDir d;
    const std::string a = shellQuote(demoRun(d));
    struct Case {
        std::string args, option;
    };
    const std::vector<Case> cases = {
        {"demo --seed -1 -o " + shellQuote(d / "x.svr"), "--seed"},
        {"demo --seed 010 -o " + shellQuote(d / "x.svr"), "--seed"},
        {"demo --seed 0x10 -o " + shellQuote(d / "x.svr"), "--seed"},
        {"demo --links 060 -o " + shellQuote(d / "x.svr"), "--links"},
        {"map " + a + " --by position --bins 010 -o " + shellQuote(d / "m.csv"), "--bins"},
        {"map " + a + " --by position --bins -1 -o " + shellQuote(d / "m.csv"), "--bins"},
        {"render " + a + " --frame -1 -o " + shellQuote(d / "x.png"), "--frame"},
        {"history " + a + " --plates 0 --width 0x200 -o " + shellQuote(d / "h.png"), "--width"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.args);
        expectOneLineError(runStripview(c.args), c.option);
    }
    for (const char* out : {"x.svr", "m.csv", "x.png", "h.png"}) EXPECT_FALSE(t::exists(d / out)) << out;
    // The largest seed is still a seed.
    EXPECT_EQ(runStripview("demo --links 50 --frames 1 --seed 18446744073709551615 -o " + shellQuote(d / "x.svr")).status, 0);
}

TEST(HardeningOptionsCli, DeformKeepsHugeAndTinyNormalsUnit) {
    for (const std::string& n : {"[1e200, 0, 0]", "[1e300, 1e300, 0]", "[0, 1e-200, 0]", "[3e-320, 0, 4e-320]"}) {
        SCOPED_TRACE(n);
        const std::string doc = R"({"l": 0.01, "state": {"A": [0, 0, 0], "B": [0.01, 0, 0], "phi0": 0, "phi1": 0,)"
                                R"( "du0": 0, "du1": 0}, "points": [[0, 0, 0]], "normals": [)" + n + "]}";
        const auto r = runStripview("deform", doc);
        ASSERT_EQ(r.status, 0) << r.err;
        const auto j = nlohmann::json::parse(r.out);
        const auto& v = j.at("normals").at(0);
        const double len = std::sqrt(double(v[0]) * double(v[0]) + double(v[1]) * double(v[1]) + double(v[2]) * double(v[2]));
        EXPECT_NEAR(len, 1.0, 1e-12) << r.out;
    }
}

TEST(HardeningOptionsCli, GifAbove100FpsIsRefusedBeforeRendering) {
    if (!STRIPVIEW_WITH_VIDEO) GTEST_SKIP() << "this build has no video";
    TempDir d;
    const std::string a = shellQuote(demoRun(d));
    for (const char* fps : {"101", "120", "240"}) {
        const auto r = runStripview("video " + a + " --fps " + fps + " -o " + shellQuote(d / "v.gif"));
        expectOneLineError(r, "--fps: a .gif is 1..100 frames per second");
    }
    EXPECT_FALSE(t::exists(d / "v.gif"));
    // 100 fps, the documented maximum, is written.
    STRIPVIEW_NATIVE_RELEASE_ONLY();
    const auto r = runStripview("video " + a + " --fps 100 --width 32 --height 32 --from 0 --to 0.05 -o " +
                                shellQuote(d / "v.gif"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(readFile(d / "v.gif").substr(0, 6), "GIF89a");
}

TEST(HardeningOptionsCli, BenchPlatesHelpSaysTheBoundItChecks) {
    const auto help = runStripview("bench --help");
    EXPECT_NE(help.out.find("50..200000"), std::string::npos) << help.out;
    EXPECT_EQ(help.out.find("1280000"), std::string::npos) << help.out;
    expectOneLineError(runStripview("bench --plates 1280000"), "--plates");
    expectOneLineError(runStripview("bench --plates 200001"), "--plates");
    expectOneLineError(runStripview("bench --plates 49"), "--plates");
}

TEST(HardeningOptionsCli, VideoMessagesNameTheOptionGiven) {
    if (!STRIPVIEW_WITH_VIDEO) GTEST_SKIP() << "this build has no video";
    TempDir d;
    const std::string a = shellQuote(demoRun(d));
    const std::string gif = " -o " + shellQuote(d / "v.gif");
    auto r = runStripview("video " + a + " --sweep-zoom 0:10 --time 5" + gif);
    expectOneLineError(r, "--time: 5 s");
    EXPECT_EQ(r.err.find("--from"), std::string::npos) << r.err;
    r = runStripview("video " + a + " --sweep-zoom 0:10 --duration 3000 --fps 60" + gif);
    expectOneLineError(r, "--duration: 3000 s of video");
    EXPECT_EQ(r.err.find("--speed"), std::string::npos) << r.err;
    r = runStripview("video " + a + " --speed 0.00001" + gif);
    expectOneLineError(r, "--speed");
    EXPECT_FALSE(t::exists(d / "v.gif"));
}

// An option past its range is one short line: CLI::NonNegativeNumber's message printed the
// largest double in 309 digits (`render --frame -1`: 380 characters).
TEST(HardeningOptionsCli, OutOfRangeOptionsAreOneShortLine) {
    TempDir d;
    const std::string png = " -o " + shellQuote(d / "a.png");
    const std::vector<std::string> mistakes = {
        "render --frame -1" + png, "view --backend headless --frames -1", "render --width 99999" + png,
        "video --fps 0 -o " + shellQuote(d / "v.mp4"), "export --frame -2 -o " + shellQuote(d / "a.ply")};
    for (const std::string& args : mistakes) {
        SCOPED_TRACE(args);
        const auto r = runStripview(args);
        expectOneLineError(r, "not in range");
        EXPECT_LT(r.err.size(), 200u) << r.err;
    }
    EXPECT_EQ(d.names(), std::set<std::string>{});
}

// demo --append-every: the demo appended frame by frame (ResultsAppender), finished at the
// end: the same frames as the demo written whole; a CSV or standard output is refused.
TEST(HardeningOptionsCli, DemoAppendEveryAppendsTheDemoAndFinishes) {
    const TempDir d;
    const std::string demo = "demo --links 50 --across 2 --frames 6 --no-pins --no-pulleys -o ";
    const auto appended = runStripview(demo + shellQuote(d / "a.svr") + " --append-every 5");
    ASSERT_EQ(appended.status, 0) << appended.err;
    ASSERT_EQ(runStripview(demo + shellQuote(d / "w.svr")).status, 0);
    const auto a = ResultsFile::open(d / "a.svr"), w = ResultsFile::open(d / "w.svr");
    EXPECT_FALSE(a->growing()) << "finished";
    ASSERT_EQ(a->info().frameCount(), 6u);
    EXPECT_EQ(a->info().frameTimes, w->info().frameTimes);
    std::vector<StripState> sa, sw;
    a->readFrame(5, sa);
    w->readFrame(5, sw);
    EXPECT_EQ(sa.size(), sw.size());
    EXPECT_EQ(sa.back().A, sw.back().A);
    expectOneLineError(runStripview(demo + shellQuote(d / "a.csv") + " --append-every 5"), "appends to a .svr file only");
    expectOneLineError(runStripview(demo + "- --append-every 5"), "not standard output");
}
