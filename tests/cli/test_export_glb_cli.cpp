// `stripview export -o run.glb` as a user runs it: the animated glTF of a results file (every
// frame, or one in N), the line it prints, and the options it refuses (exit 2, one line, no
// file). The file's contents are checked in tests/cpu/test_gltf_export.cpp, by Khronos'
// validator and by three.js in tests/web/gltf.test.mjs.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include <nlohmann/json.hpp>

#include "support/run_process.hpp"

using namespace stripview;
using stripview::test::runStripview;
using stripview::test::shellQuote;
using stripview::test::TempDir;

namespace export_glb_cli_test {

// 50 links x 2 plates with pins and sheaves, 5 frames.
std::string smallRun(const TempDir& d) {
    const std::string svr = d / "x.svr";
    const auto r = runStripview("demo -o " + shellQuote(svr) + " --links 50 --across 2 --frames 5");
    EXPECT_EQ(r.status, 0) << r.err;
    return svr;
}

nlohmann::json glbJson(const std::string& file) {
    uint32_t length = 0;
    if (file.size() < 20 || file.compare(0, 4, "glTF") != 0) return nullptr;
    std::memcpy(&length, file.data() + 12, 4);
    return nlohmann::json::parse(file.substr(20, length));
}

size_t frameCount(const nlohmann::json& doc) {
    const auto& animation = doc["animations"][0];
    return doc["accessors"][animation["samplers"][0]["input"].get<size_t>()]["count"].get<size_t>();
}

TEST(ExportGlbCli, EveryFrameOrOneInNAndTheDeviationLine) {
    const TempDir d;
    const std::string svr = smallRun(d);
    const auto all = runStripview("export " + shellQuote(svr) + " --zoom 30 --tessellation coarse -o " + shellQuote(d / "a.glb"));
    ASSERT_EQ(all.status, 0) << all.err;
    EXPECT_NE(all.err.find("largest deviation from the CPU kinematics"), std::string::npos) << all.err;
    EXPECT_NE(all.err.find("100 plates, 104 bodies, 5 frames"), std::string::npos) << all.err;
    const nlohmann::json doc = glbJson(test::readFile(d / "a.glb"));
    ASSERT_FALSE(doc.is_null());
    EXPECT_EQ(frameCount(doc), 5u);
    EXPECT_EQ(doc["asset"]["extras"]["zoom"], 30.0);
    EXPECT_EQ(doc["asset"]["extras"]["field"], "stress");
    EXPECT_EQ(doc["asset"]["extras"]["fieldUnit"], "MPa");

    const auto some = runStripview("export " + shellQuote(svr) + " --every 2 --no-pins --pulleys off -o " +
                                   shellQuote(d / "b.glb"));
    ASSERT_EQ(some.status, 0) << some.err;
    const nlohmann::json fewer = glbJson(test::readFile(d / "b.glb"));
    EXPECT_EQ(frameCount(fewer), 3u);  // frames 0, 2, 4
    EXPECT_EQ(fewer["nodes"][0]["children"].size(), 100u);  // the plates alone
}

TEST(ExportGlbCli, OptionsOfOneFrameOrAnotherFormatAreRefused) {
    const TempDir d;
    const std::string svr = smallRun(d);
    const std::pair<const char*, const char*> cases[] = {
        {"--every 0", "--every: expected a whole number >= 1"},
        {"--frame 1", "--frame: a .glb holds the run's frames"},
        {"--time 0.1", "--time: a .glb holds the run's frames"},
        {"--all-frames", "--all-frames: a .glb holds the run's frames already"},
        {"--ascii", "--ascii: only for vtp"},
        {"--no-color", "--no-color: a .glb always has the field's colours"},
        {"--format ply", "--format ply: the output ends in .glb"},
    };
    for (const auto& [args, message] : cases)
        test::expectRefusedRun("export " + shellQuote(svr) + " " + args + " -o " + shellQuote(d / "x.glb"), message, d);
}

}  // namespace export_glb_cli_test
