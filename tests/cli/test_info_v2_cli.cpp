// `stripview info` and `convert` of version 2 files: fields and bodies in the text form, the
// JSON summary (`info --json`), a v1 file of the last v1 release, and bad v2 input as one
// line naming file, frame, body or field with exit status 2.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cstring>
#include <fstream>

#include <nlohmann/json.hpp>

#include "chain/results_file.hpp"
#include "support/run_process.hpp"
#include "support/v2_chain.hpp"

using stripview::test::readFile;
using stripview::test::runStripview;
using stripview::test::shellQuote;
using stripview::test::TempDir;
using namespace stripview;
using stripview::test::exists;
using stripview::test::expectOneLineError;

namespace {

std::string writeV2(const TempDir& d, const std::string& name) {
    MemorySource src = test::v2Chain();
    writeResults(d / name, src);
    return d / name;
}

}  // namespace

TEST(InfoV2Cli, JsonSummaryOfFieldsAndBodies) {
    TempDir d;
    const std::string svr = writeV2(d, "chain.svr");
    const auto r = runStripview("info " + shellQuote(svr) + " --json");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["version"], 3);
    EXPECT_EQ(j["being_written"], false);
    EXPECT_TRUE(j["frame_capacity"].is_null());
    EXPECT_EQ(j["parameters"], nlohmann::json::object());
    EXPECT_EQ(j["form"], "svr");
    EXPECT_EQ(j["plates"], 3);
    EXPECT_EQ(j["frames"], 3);
    EXPECT_EQ(j["time_range"], nlohmann::json({0.25, 0.252}));
    EXPECT_EQ(j["bytes"], 2006);
    ASSERT_EQ(j["fields"].size(), 3u);
    // test::v2State: f0 = 100 + 10 k + i, f1 = 200 + 10 k + i; test::v2Field(c): f0 = 1000 c +
    // 10 k + i, f1 = f0 + 0.5, for frames k and plates i in 0..2.
    EXPECT_EQ(j["fields"][0], nlohmann::json({{"name", "stress"}, {"unit", "MPa"}, {"min", 100.0}, {"max", 222.0}}));
    EXPECT_EQ(j["fields"][1], nlohmann::json({{"name", "contact"}, {"unit", "N"}, {"min", 1000.0}, {"max", 1022.5}}));
    EXPECT_EQ(j["fields"][2]["min"], 2000.0);
    EXPECT_EQ(j["fields"][2]["max"], 2022.5);
    ASSERT_EQ(j["bodies"].size(), 3u);
    EXPECT_EQ(j["bodies"][0], nlohmann::json({{"type", "rocker pin"}, {"kind", "pin"}, {"index", 0}, {"count", 2}}));
    EXPECT_EQ(j["bodies"][1]["kind"], "sheave");
    EXPECT_EQ(j["bodies"][1]["count"], 1);
    EXPECT_EQ(j["bodies"][2]["type"], "block");
    EXPECT_EQ(j["bodies"][2]["kind"], "mesh");
    EXPECT_EQ(j["body_count"], 4);
    // test::v2Pose: field = 3 j + k / 8.
    EXPECT_EQ(j["body_field"], nlohmann::json({{"name", "force"}, {"unit", "N"}, {"min", 0.0}, {"max", 9.25}}));
}

TEST(InfoV2Cli, TextListsFieldsAndBodies) {
    TempDir d;
    const std::string svr = writeV2(d, "chain.svr");
    const auto r = runStripview("info " + shellQuote(svr));
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* part : {"stripview results, version 3, 2006 bytes", "fields        3: stress [MPa], contact [N], bending [MPa]",
                             "bodies        4 of 3 types, field force [N]", "rocker pin   pin            2  outline of 4 points, length 0.025",
                             "fixed sheave sheave         1  cone half angle 0.19 rad, radii 0.03 .. 0.1, hub 0.02 x 0.03",
                             "block        mesh           1  4 vertices, 4 triangles",
                             "bounding box of the body positions (m)", "  x  0 .. 0.150002", "contact f1",
                             "bending f0", "over all frames and bodies"})
        EXPECT_NE(r.out.find(part), std::string::npos) << part << " in\n" << r.out;
}

TEST(InfoV2Cli, AVersion1FileOfTheLastV1ReleaseStillOpens) {
    const std::string v1 = std::string(STRIPVIEW_TEST_DATA) + "/v1-demo.svr";
    auto r = runStripview("info " + shellQuote(v1));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("stripview results, version 1, 27809 bytes"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("bodies        none"), std::string::npos) << r.out;
    // What the v1 binary printed for it (8fba96d): the field's range.
    EXPECT_NE(r.out.find("field f0                        -95.2783 (0, 1)                  150.485 (2, 57)"),
              std::string::npos) << r.out;
    r = runStripview("info " + shellQuote(v1) + " --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["version"], 1);
    EXPECT_EQ(j["plates"], 100);
    EXPECT_EQ(j["fields"].size(), 1u);
    EXPECT_EQ(j["fields"][0]["name"], "stress");
    EXPECT_TRUE(j["bodies"].empty());
    EXPECT_TRUE(j["body_field"].is_null());
}

TEST(InfoV2Cli, BadV2InputIsOneLineAndExit2) {
    TempDir d;
    const std::string good = readFile(writeV2(d, "good.svr"));
    // Offsets of test::v2Chain()'s file (tests/cpu/test_results_v2.cpp works them out for
    // version 2; version 3 puts 20 bytes after the version and 4 at the end of the header).
    const size_t header = 554 + 24, frameBytes = 476, bodies = 300, fieldCount = 182 + 20, bodyIndices = 520 + 20;
    std::string b = good;
    std::memset(&b[header + frameBytes * 1 + bodies + 44 * 2 + 24], 0, 16);  // frame 1, body 2: (0, 0, 0, 0)
    const std::string zero = d.file("zero.svr", b);
    expectOneLineError(runStripview("info " + shellQuote(zero)),
                       "stripview info: " + zero + ": frame 1, body 2: orientation (0, 0, 0, 0) has zero length");
    const auto c = runStripview("convert " + shellQuote(zero) + " -o " + shellQuote(d / "out.csv"));
    expectOneLineError(c, zero + ": frame 1, body 2: orientation (0, 0, 0, 0) has zero length");
    EXPECT_FALSE(exists(d / "out.csv"));

    b = good;
    const uint32_t seven = 7;
    std::memcpy(&b[bodyIndices + 4 * 3], &seven, 4);
    const std::string type = d.file("type.svr", b);
    expectOneLineError(runStripview("info " + shellQuote(type)), type + ": body 3: type index 7 out of range (3 body types)");

    b = good;
    const uint32_t many = 250;
    std::memcpy(&b[fieldCount], &many, 4);
    const std::string fields = d.file("fields.svr", b);
    expectOneLineError(runStripview("info " + shellQuote(fields) + " --json"),
                       fields + ": field count 250 does not fit the file (2006 bytes");
}

TEST(ConvertV2Cli, SvrToCsvToSvrKeepsEveryByte) {
    TempDir d;
    const std::string svr = writeV2(d, "chain.svr");
    auto r = runStripview("convert " + shellQuote(svr) + " -o " + shellQuote(d / "chain.csv"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const std::string csv = readFile(d / "chain.csv");
    EXPECT_NE(csv.find("\n# body_type,block,mesh,4,"), std::string::npos);
    EXPECT_NE(csv.find("\nframe_time,body,type,x,y,z,qw,qx,qy,qz,field\n"), std::string::npos);
    r = runStripview("convert " + shellQuote(d / "chain.csv") + " -o " + shellQuote(d / "back.svr"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(readFile(svr) == readFile(d / "back.svr"));
    // A v1 file converts to v2 with the same states (info prints the same ranges).
    const std::string v1 = std::string(STRIPVIEW_TEST_DATA) + "/v1-demo.svr";
    r = runStripview("convert " + shellQuote(v1) + " -o " + shellQuote(d / "v2.svr"));
    ASSERT_EQ(r.status, 0) << r.err;
    const auto a = runStripview("info " + shellQuote(v1)), b = runStripview("info " + shellQuote(d / "v2.svr"));
    ASSERT_EQ(b.status, 0) << b.err;
    EXPECT_EQ(a.out.substr(a.out.find("\nplates")), b.out.substr(b.out.find("\nplates")));
}

namespace info_plausibility_test {

// One frame of two plates, positions scaled by `scale` (1000: in mm), and a second field
// declared whose columns are missing.
std::string csvRun(double scale) {
    auto p = [&](double v) { return std::to_string(v * scale); };
    return "# field,stress,MPa\n# field,temperature,°C\n"
           "# plate_type,outer,0.0087,0.0137,0.006,0.0014,0.0104,0.003\n"
           "frame_time,plate,type,Ax,Ay,Az,Bx,By,Bz,phi0,phi1,du0,du1,stress.f0,stress.g0,stress.f1,stress.g1\n"
           "0,0,0," + p(-0.00435) + ",0,0," + p(0.00435) + ",0,0,0,0,0,0,10,1,12,2\n"
           "0,1,0," + p(0.00435) + ",0,0," + p(0.01305) + ",0,0,0,0,0,0,20,1,22,2\n";
}

}  // namespace info_plausibility_test

// Valid but implausible (chain/plausibility.hpp): a warning line each and exit 0; --strict:
// the same lines as errors, exit 2, no report; --json lists them; render warns on opening.
TEST(InfoV2Cli, ImplausibleRunsWarnAndStrictRefuses) {
    TempDir d;
    const std::string mm = d.file("mm.csv", info_plausibility_test::csvRun(1000));
    const auto r = runStripview("info " + shellQuote(mm));
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("plates"), std::string::npos);
    EXPECT_EQ(r.err,
              "stripview info: warning: " + mm + ": strain beyond ±5 % in 2 of 2 plate frames (the first: frame 0, plate 0, "
              "strain 999): the positions look like mm while the plate types are in m\n"
              "stripview info: warning: " + mm + ": a chord longer than its plate type's outline in 2 plate frames (the "
              "first: frame 0, plate 0: 8.7 m, type outer is 0.0137 m long)\n"
              "stripview info: warning: " + mm + ": field temperature is 0 in every plate and frame read (are its columns "
              "missing?)\n");
    const auto strict = runStripview("info --strict " + shellQuote(mm));
    EXPECT_EQ(strict.status, 2);
    EXPECT_EQ(strict.out, "");
    EXPECT_EQ(std::count(strict.err.begin(), strict.err.end(), '\n'), 3) << strict.err;
    EXPECT_EQ(strict.err.find("warning"), std::string::npos) << strict.err;
    const auto j = runStripview("info --json " + shellQuote(mm));
    ASSERT_EQ(j.status, 0);
    EXPECT_EQ(nlohmann::json::parse(j.out)["warnings"].size(), 3u);
    const auto render = runStripview("render " + shellQuote(mm) + " -o " + shellQuote(d / "mm.png") + " --width 64 --height 48");
    EXPECT_NE(render.err.find("stripview: warning: " + mm + ": strain beyond"), std::string::npos) << render.err;

    const std::string m = d.file("m.csv", info_plausibility_test::csvRun(1));
    const auto ok = runStripview("info --strict " + shellQuote(m));
    EXPECT_EQ(ok.status, 2) << "the missing field still";
    EXPECT_NE(ok.err.find("field temperature is 0"), std::string::npos) << ok.err;
    EXPECT_EQ(std::count(ok.err.begin(), ok.err.end(), '\n'), 1) << ok.err;
}
