// `stripview bench` runs end to end and its JSON has the stable keys. No timing is asserted:
// the figures belong in BENCHMARKS.md, not in a test on a shared machine.
#include <gtest/gtest.h>

#include "io/json_input.hpp"
#include "support/run_process.hpp"

using stripview::Json;
using stripview::test::runStripview;

TEST(BenchCli, ShortRunPrintsJsonWithTheStableKeys) {
    const auto r = runStripview("bench --frames 2 --warmup 1 --plates 100 --configs gpu,cpu --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const Json j = Json::parse(r.out);  // throws (fails the test) on anything but JSON
    EXPECT_EQ(j.at("schema"), "stripview-bench/2");
    for (const char* k : {"context", "settings", "results", "ratios", "run_s"}) EXPECT_TRUE(j.contains(k)) << k;
    EXPECT_FALSE(j.contains("goals"));  // measurements only: the verdicts are in BENCHMARKS.md
    EXPECT_EQ(r.err.find("goals"), std::string::npos) << r.err;  // nor in the table on stderr
    EXPECT_EQ(r.err.find("NOT met"), std::string::npos) << r.err;
    ASSERT_EQ(j["results"].size(), 6u);  // 3 tessellations x 2 configurations
    for (const Json& res : j["results"]) {
        for (const char* k : {"plates", "tessellation", "config", "frames", "frame_ms", "process_cpu_ms",
                              "interpolate_us", "pack_us", "cpu_us", "bytes_per_frame", "draw_calls_per_frame",
                              "vertices_per_frame", "vertices_per_s"})
            EXPECT_TRUE(res.contains(k)) << k;
        for (const char* k : {"median", "p10", "p90"}) EXPECT_TRUE(res["frame_ms"].contains(k)) << k;
        EXPECT_EQ(res["plates"], 100);
        EXPECT_EQ(res["frames"], 2);
        EXPECT_GT(res["bytes_per_frame"].get<double>(), 0);
        EXPECT_GT(res["vertices_per_frame"].get<double>(), 0);
    }
    const Json& ratio = j["ratios"].at(0);
    EXPECT_TRUE(ratio["cpu_over_gpu"].is_number());
    EXPECT_TRUE(ratio["gpu_over_static"].is_null());  // static was not run
}

// The viewer configs on llvmpipe (a software rasterizer): viewer's frames are frames while
// moving, drawn at the coarser tolerance (lod=auto); viewer-fine's at the still picture's.
TEST(BenchCli, TheViewerWhileMovingOnSoftwareGlSendsFewerVerticesThanAtTheStillTolerance) {
    const auto r = runStripview("bench --frames 2 --warmup 1 --plates 1000 --tessellation default "
                                "--configs viewer,viewer-fine --cull --width 1280 --height 720 --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const Json j = Json::parse(r.out);
    ASSERT_EQ(j["results"].size(), 2u);
    double vertices[2] = {0, 0};
    for (const Json& res : j["results"]) vertices[res["config"] == "viewer" ? 0 : 1] = res["vertices_per_frame"];
    EXPECT_GT(vertices[1], 0);
    EXPECT_LT(vertices[0], 0.9 * vertices[1]) << vertices[0] << " against " << vertices[1];
}

// The viewer configs draw what `view` shows: the demo's rocker pins and cut pulleys with the
// plates; viewer-plates the plates alone, as the renderer's own configs; viewer-replicated the
// whole chain from meshes replicated per slot, the same vertices.
TEST(BenchCli, TheViewerDrawsTheWholeChainAndViewerPlatesThePlatesAlone) {
    const auto r = runStripview("bench --frames 1 --warmup 0 --plates 1000 --tessellation coarse "
                                "--configs viewer,viewer-plates,viewer-replicated,gpu --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const Json j = Json::parse(r.out);
    ASSERT_EQ(j["results"].size(), 4u);
    for (const Json& res : j["results"]) {
        EXPECT_EQ(res["strips_per_frame"], 1000) << res["config"];
        // 100 links: a pin pair per joint, and two pulleys of two sheaves
        const bool whole = res["config"] == "viewer" || res["config"] == "viewer-replicated";
        EXPECT_EQ(res["bodies_per_frame"], whole ? 204 : 0) << res["config"];
    }
    EXPECT_EQ(j["results"][2]["vertices_per_frame"], j["results"][0]["vertices_per_frame"]);
    EXPECT_NE(j["results"][2]["batching"].get<std::string>().find("(replicated mesh)"), std::string::npos)
        << j["results"][2]["batching"];
}

TEST(BenchCli, BadOptionsExitWithTwo) {
    EXPECT_EQ(runStripview("bench --configs gpu,nope").status, 2);
    EXPECT_EQ(runStripview("bench --plates 10 --configs gpu").status, 2);
}
