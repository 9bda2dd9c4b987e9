// The bodies' own field (issue 32, item 5) in `history --body-field --bodies` and `map
// --body-field`: the numbers are the file's, as the reader gives them (openResults, what
// `info` and Python's Run read), the map's largest value is `info --json`'s body field max,
// and bad body ids or a run without a body field are one line and exit 2.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "chain/csv_results.hpp"
#include "support/raw_results.hpp"
#include "support/run_process.hpp"

namespace body_field_cli {

using stripview::test::expectRefusedRun;
using stripview::test::readCsv;
using stripview::test::readFile;
using stripview::test::runStripview;
using stripview::test::shellQuote;
using stripview::test::TempDir;

// The demo's pins and sheaves, 50 links x 1 plate, 12 frames, the pins with their contact
// force (demo --pin-forces).
std::string bodyRun(const TempDir& d) {
    const std::string path = d / "bodies.svr";
    const auto r = runStripview("demo --links 50 --across 1 --frames 12 --duration 0.5 --pin-forces -o " + shellQuote(path));
    EXPECT_EQ(r.status, 0) << r.err;
    return path;
}

// Per frame, every body's field as the reader gives it.
std::vector<std::vector<float>> bodyFields(const std::string& path) {
    std::unique_ptr<stripview::FrameSource> s = stripview::openResults(path);
    std::vector<std::vector<float>> out;
    std::vector<stripview::BodyPose> poses;
    for (size_t k = 0; k < s->info().frameCount(); ++k) {
        s->readBodyPoses(k, poses);
        out.emplace_back();
        for (const stripview::BodyPose& p : poses) out.back().push_back(p.field);
    }
    return out;
}

}  // namespace body_field_cli

using namespace body_field_cli;

TEST(BodyFieldCli, HistoryOfBodiesIsTheFilesBodyField) {
    TempDir d;
    const std::string svr = bodyRun(d);
    const auto fields = bodyFields(svr);
    ASSERT_GT(fields.size(), 1u);
    ASSERT_GT(fields[0].size(), 65u);
    const auto r = runStripview("history " + shellQuote(svr) + " --body-field --bodies 5,65 -o " + shellQuote(d / "h.csv"));
    ASSERT_EQ(r.status, 0) << r.err;
    const auto rows = readCsv(readFile(d / "h.csv"));
    ASSERT_EQ(rows.size(), fields.size() + 1);
    ASSERT_EQ(rows[0].size(), 3u);
    EXPECT_EQ(rows[0][1], "body 5 contact force [N]");
    EXPECT_NE(rows[0][1].find("[N]"), std::string::npos) << "the unit from the file: " << rows[0][1];
    EXPECT_EQ(rows[0][2], "body 65 contact force [N]");
    bool varies = false;
    for (size_t k = 0; k < fields.size(); ++k) {
        EXPECT_EQ(std::stod(rows[k + 1][1]), double(fields[k][5])) << "frame " << k;
        EXPECT_EQ(std::stod(rows[k + 1][2]), double(fields[k][65])) << "frame " << k;
        varies = varies || fields[k][65] != fields[0][65];  // in the tight span, with its ripple
    }
    EXPECT_TRUE(varies) << "the pin's force changes over the run: the test can tell frames apart";

    // JSON: the columns name their body and unit; a plot of them is written.
    ASSERT_EQ(runStripview("history " + shellQuote(svr) + " --bodies 5 --plates 0 -o " + shellQuote(d / "h.json")).status, 0);
    const auto j = nlohmann::json::parse(readFile(d / "h.json"));
    ASSERT_EQ(j["columns"].size(), 2u);
    EXPECT_EQ(j["columns"][1]["body"], 5);
    EXPECT_EQ(j["columns"][1]["quantity"], "body_field");
    EXPECT_EQ(j["columns"][1]["unit"], "N");
    EXPECT_TRUE(j["columns"][1]["plate"].is_null());
    EXPECT_EQ(j["values"][1][2].get<double>(), double(fields[2][5]));
    const auto png = runStripview("history " + shellQuote(svr) + " --body-field --bodies 5,65 -o " + shellQuote(d / "h.png"));
    EXPECT_EQ(png.status, 0) << png.err;
}

TEST(BodyFieldCli, MapOfTheBodyFieldIsTheFilesAndItsPeakInfos) {
    TempDir d;
    const std::string svr = bodyRun(d);
    const auto fields = bodyFields(svr);
    const auto r = runStripview("map " + shellQuote(svr) + " --body-field -o " + shellQuote(d / "m.csv"));
    ASSERT_EQ(r.status, 0) << r.err;
    const auto rows = readCsv(readFile(d / "m.csv"));
    ASSERT_EQ(rows.size(), fields.size() + 1);
    ASSERT_EQ(rows[0].size(), fields[0].size() + 1);
    EXPECT_NE(rows[0][5].find(" @ body 4"), std::string::npos) << rows[0][5];
    double largest = -INFINITY;
    for (size_t k = 0; k < fields.size(); ++k)
        for (size_t b = 0; b < fields[k].size(); ++b) {
            EXPECT_EQ(std::stod(rows[k + 1][b + 1]), double(fields[k][b])) << "frame " << k << " body " << b;
            largest = std::max(largest, double(fields[k][b]));
        }
    const auto info = runStripview("info " + shellQuote(svr) + " --json");
    ASSERT_EQ(info.status, 0) << info.err;
    EXPECT_EQ(nlohmann::json::parse(info.out)["body_field"]["max"].get<double>(), largest);
    const auto png = runStripview("map " + shellQuote(svr) + " --body-field -o " + shellQuote(d / "m.png"));
    EXPECT_EQ(png.status, 0) << png.err;
}

TEST(BodyFieldCli, BadBodiesAndRunsWithoutABodyFieldAreOneLineExit2) {
    TempDir d;
    const std::string svr = bodyRun(d), out = " -o " + shellQuote(d / "x.csv");
    const std::string bare = d / "bare.svr";
    ASSERT_EQ(runStripview("demo --links 50 --across 1 --frames 3 --no-pins --no-pulleys -o " + shellQuote(bare)).status, 0);
    const size_t bodies = bodyFields(svr).front().size();
    const std::string run = shellQuote(svr);
    expectRefusedRun("history " + run + " --body-field --bodies " + std::to_string(bodies) + out,
                     "--bodies: body " + std::to_string(bodies) + " out of range", d);
    expectRefusedRun("history " + run + " --bodies 3,x" + out, "--bodies: 'x' is not a body index", d);
    expectRefusedRun("history " + run + " --body-field" + out, "--body-field: give --bodies", d);
    expectRefusedRun("map " + run + " --body-field --by position" + out, "--body-field", d);
    expectRefusedRun("history " + shellQuote(bare) + " --bodies 0" + out, "--bodies: the run has no bodies", d);
    expectRefusedRun("map " + shellQuote(bare) + " --body-field" + out, "the run has no bodies", d);
    const std::string plain = d / "plain.svr";  // pins, no field
    ASSERT_EQ(runStripview("demo --links 50 --across 1 --frames 3 -o " + shellQuote(plain)).status, 0);
    expectRefusedRun("history " + shellQuote(plain) + " --bodies 0" + out, "carry no field", d);
    expectRefusedRun("map " + shellQuote(plain) + " --body-field" + out, "carry no field", d);
}
