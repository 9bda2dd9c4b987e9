// `history A --compare B` and `map A --compare B` against computations of their own: B's
// columns against B's file bytes interpolated here at A's frame times, a run against itself
// (zero), against the same demo at twice the frame rate (A's times are B's frames: zero), and
// a map's difference against the two runs' own maps; bad inputs as one line, exit 2, no file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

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

using Table = std::vector<std::vector<std::string>>;

// The demo chain of test_analysis_cli (60 links x 2 plates, no bodies), `frames` over `duration`.
std::string demo(const TempDir& d, const std::string& name, int frames, double duration, const std::string& extra = "") {
    const std::string path = d / name;
    const auto r = runStripview("demo --links 60 --across 2 --frames " + std::to_string(frames) + " --duration " +
                                std::to_string(duration) + " --no-pins --no-pulleys " + extra + " -o " + shellQuote(path));
    EXPECT_EQ(r.status, 0) << r.err;
    return path;
}

Table run(const std::string& args, const std::string& out) {
    const auto r = runStripview(args + " -o " + shellQuote(out));
    EXPECT_EQ(r.status, 0) << args << "\n" << r.err;
    return readCsv(readFile(out));
}

double strain(const RawFile& f, size_t k, size_t i) { return glm::length(f.chord(k, i)) / f.pitch[f.type[i]] - 1; }

// B's frames around t and the weight of the later one, found here by a linear search.
void bracket(const RawFile& b, double t, size_t& k, double& w) {
    k = 0;
    while (k + 1 < b.times.size() && b.times[k + 1] <= t) ++k;
    w = b.times[k] == t ? 0 : (t - b.times[k]) / (b.times[k + 1] - b.times[k]);
}

}  // namespace

TEST(HistoryCompareCli, AgainstItselfTheDifferenceIsZero) {
    TempDir d;
    const std::string a = demo(d, "a.svr", 40, 2);
    const RawFile raw = parseRaw(a);
    const Table t = run("history " + shellQuote(a) + " --compare " + shellQuote(a) +
                            " --plates 7,93 --quantity strain,field:stress",
                        d / "h.csv");
    ASSERT_EQ(t.size(), raw.times.size() + 1);
    EXPECT_EQ(t[0], (std::vector<std::string>{"time [s]", "A plate 7 strain", "B plate 7 strain", "A - B plate 7 strain",
                                               "A plate 7 stress [MPa]", "B plate 7 stress [MPa]",
                                               "A - B plate 7 stress [MPa]", "A plate 93 strain", "B plate 93 strain",
                                               "A - B plate 93 strain", "A plate 93 stress [MPa]",
                                               "B plate 93 stress [MPa]", "A - B plate 93 stress [MPa]"}));
    for (size_t k = 0; k < raw.times.size(); ++k) {
        const auto& row = t[k + 1];
        ASSERT_EQ(row.size(), 13u);
        EXPECT_NEAR(std::stod(row[1]), strain(raw, k, 7), 1e-12);  // A is the file's
        for (size_t c = 1; c < 13; c += 3) {
            EXPECT_EQ(row[c], row[c + 1]) << "frame " << k;
            EXPECT_EQ(std::stod(row[c + 2]), 0.0) << "frame " << k;
        }
    }
}

TEST(HistoryCompareCli, BIsInterpolatedAtAsFrameTimes) {
    TempDir d;
    const std::string a = demo(d, "a.svr", 40, 2);
    const std::string b = demo(d, "b57.svr", 57, 2);  // other frame times, the same motion
    const std::string b2 = demo(d, "b80.svr", 80, 2);  // every A time is one of its frames
    const RawFile ra = parseRaw(a), rb = parseRaw(b);
    ASSERT_EQ(rb.fields.at(0), "stress");
    const Table t = run("history " + shellQuote(a) + " --compare " + shellQuote(b) +
                            " --plates 7 --quantity strain,field:stress",
                        d / "h.csv");
    ASSERT_EQ(t.size(), ra.times.size() + 1);  // A's last time 1.95 s is inside B's run (1.965 s)
    double largest = 0, largestA = 0;
    for (size_t r = 0; r < ra.times.size(); ++r) {
        const auto& row = t[r + 1];
        ASSERT_EQ(row.size(), 7u);
        EXPECT_EQ(std::stod(row[0]), ra.times[r]);
        size_t k;
        double w;
        bracket(rb, ra.times[r], k, w);
        const size_t k1 = w == 0 ? k : k + 1;
        // The strain of two chords blended as chain/interpolate.hpp documents: the blend of strains.
        const double s = (1 - w) * strain(rb, k, 7) + w * strain(rb, k1, 7);
        EXPECT_NEAR(std::stod(row[2]), s, 1e-12) << "t " << ra.times[r];
        std::array<double, 4> f;
        for (int j = 0; j < 4; ++j) f[j] = (1 - w) * rb.field(k, 7, 0)[j] + w * rb.field(k1, 7, 0)[j];  // field 0: stress
        EXPECT_NEAR(std::stod(row[5]), hermitePeak(f), 1e-6 * std::max(1.0, std::abs(hermitePeak(f))));
        EXPECT_NEAR(std::stod(row[3]), std::stod(row[1]) - std::stod(row[2]), 1e-18);
        largest = std::max(largest, std::abs(std::stod(row[3])));
        largestA = std::max(largestA, std::abs(std::stod(row[1])));
    }
    // The same motion: the difference is what interpolation leaves, well under the values.
    EXPECT_LT(largest, 0.05 * largestA);
    // At twice A's frame rate B has a frame at each of A's times: no interpolation, zero.
    const Table t2 = run("history " + shellQuote(a) + " --compare " + shellQuote(b2) + " --plates 7,93 --quantity strain",
                         d / "h2.csv");
    ASSERT_EQ(t2.size(), ra.times.size() + 1);
    for (size_t r = 1; r < t2.size(); ++r) EXPECT_EQ(std::stod(t2[r][3]), 0.0) << t2[r][0];
}

TEST(HistoryCompareCli, RowsAreClippedToBsRun) {
    TempDir d;
    const std::string a = demo(d, "a.svr", 40, 2);
    const std::string b = demo(d, "short.svr", 30, 1.5);  // 0 .. 1.45 s
    const auto r = runStripview("history " + shellQuote(a) + " --compare " + shellQuote(b) + " --plates 7 -o " +
                                shellQuote(d / "h.json"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("10 of"), std::string::npos) << r.err;  // one note: what was left out
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    const std::string json = readFile(d / "h.json");
    EXPECT_NE(json.find("\"b\": \"" + b + "\""), std::string::npos);
    const Table t = run("history " + shellQuote(a) + " --compare " + shellQuote(b) + " --plates 7", d / "h.csv");
    ASSERT_EQ(t.size(), 31u);  // A's frames 0 .. 1.45 s
    EXPECT_EQ(std::stod(t.back()[0]), 1.45);

    const std::string other = d / "other.svr";
    ASSERT_EQ(runStripview("demo --links 62 --across 2 --frames 10 --no-pins --no-pulleys -o " + shellQuote(other)).status, 0);
    expectRefusedRun("history " + shellQuote(a) + " --compare " + shellQuote(b) + " --plates 7 --from 1.6 -o " +
                           shellQuote(d / "x.csv"),
                       "no frame of", d);
    expectRefusedRun("history " + shellQuote(a) + " --compare " + shellQuote(other) + " --plates 7 -o " +
                           shellQuote(d / "x.csv"),
                       "not the same chain: plates: 120 in", d);
    expectRefusedRun("map " + shellQuote(a) + " --compare " + shellQuote(other) + " -o " + shellQuote(d / "x.png"),
                       "not the same chain", d);
    expectRefusedRun("map " + shellQuote(a) + " --compare " + shellQuote(d / "missing.svr") + " -o " +
                           shellQuote(d / "x.png"),
                       "missing.svr", d);
}

TEST(MapCompareCli, TheDifferenceOfTheTwoRunsMaps) {
    TempDir d;
    const std::string a = demo(d, "a.svr", 40, 2);
    const std::string m = demo(d, "m.svr", 40, 2, "--misalignment 0.002");
    const std::string b2 = demo(d, "b80.svr", 80, 2);
    const Table ma = run("map " + shellQuote(a), d / "a.csv"), mm = run("map " + shellQuote(m), d / "m.csv");
    const Table diff = run("map " + shellQuote(a) + " --compare " + shellQuote(m), d / "d.csv");
    ASSERT_EQ(diff.size(), ma.size());
    ASSERT_EQ(diff[0].size(), 121u);
    EXPECT_EQ(diff[0][1], "A - B strain @ plate 0");
    double largest = 0;
    for (size_t r = 1; r < diff.size(); ++r)
        for (size_t c = 1; c < diff[r].size(); ++c) {
            const double want = std::stod(ma[r][c]) - std::stod(mm[r][c]);
            EXPECT_NEAR(std::stod(diff[r][c]), want, 1e-18);
            largest = std::max(largest, std::abs(want));
        }
    EXPECT_GT(largest, 1e-8);  // the misalignment shows
    for (const std::string& args : {" --compare " + shellQuote(a), " --compare " + shellQuote(b2) + " --by position"}) {
        const Table z = run("map " + shellQuote(a) + args, d / "z.csv");
        ASSERT_EQ(z.size(), ma.size());
        for (size_t r = 1; r < z.size(); ++r)
            for (size_t c = 1; c < z[r].size(); ++c) ASSERT_EQ(std::stod(z[r][c]), 0.0) << args << " row " << r;
    }
}

TEST(MapCompareCli, ZeroIsTheMiddleOfADivergingMap) {
    TempDir d;
    const std::string a = demo(d, "a.svr", 40, 2);
    const auto r = runStripview("map " + shellQuote(a) + " --compare " + shellQuote(a) + " --width 400 --height 300 -o " +
                                shellQuote(d / "z.png"));
    ASSERT_EQ(r.status, 0) << r.err;
    const stripview::Image img = stripview::readPng(d / "z.png");
    ASSERT_EQ(img.width, 400);
    ASSERT_EQ(img.height, 300);
    // The middle of the plot area: coolwarm's centre, a light grey (0.865 of white).
    const uint8_t* p = &img.rgba[(size_t(150) * 400 + 180) * 4];
    EXPECT_NEAR(p[0], 221, 3);
    EXPECT_NEAR(p[1], 221, 3);
    EXPECT_NEAR(p[2], 221, 3);
}
