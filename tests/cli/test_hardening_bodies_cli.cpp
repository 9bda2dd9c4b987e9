// A mesh body as large as the results format allows renders (issue 35, class 8): 32 761
// vertices and 64 800 triangles used to pass `info` and then stop `render` with exit 2,
// "addMesh: more than 65535 vertices in one body mesh" (each flat-shaded triangle has its own
// three vertices: 194 400, beyond one draw of 16-bit indices).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "chain/memory_source.hpp"
#include "chain/results_file.hpp"
#include "core/limits.hpp"
#include "image/image.hpp"
#include "support/body_types.hpp"
#include "support/run_process.hpp"
#include "support/v2_chain.hpp"

using namespace stripview;
namespace t = stripview::test;

namespace {

// The small v2 chain's 3 plates, one frame, and one body of `type` beside them (y = 3 cm).
void writeChainWithBody(const std::string& path, const BodyType& type) {
    ChainInfo info = t::v2ChainInfo();
    info.frameTimes = {0.25};
    info.bodyTypes = {type};
    info.bodyType = {0};
    info.bodiesHaveField = false;
    std::vector<StripState> states;
    std::vector<glm::dvec4> fields;
    for (size_t i = 0; i < info.plateCount(); ++i) {
        states.push_back(t::v2State(0, i, info.types[info.plateType[i]].pitch));
        for (size_t c = 1; c < info.fieldCount(); ++c) fields.push_back(t::v2Field(c, 0, i));
    }
    BodyPose pose;
    pose.position = {0.012, 0.03, 0};
    MemorySource src(std::move(info), std::move(states), std::move(fields), {pose});
    writeResults(path, src);
}

// Pixels that are not the white background in rows first .. last - 1 (from the top).
int inkedRows(const Image& img, int first, int last) {
    int n = 0;
    for (int y = first; y < last; ++y)
        for (int x = 0; x < img.width; ++x) {
            const unsigned char* p = &img.rgba[(size_t(y) * size_t(img.width) + size_t(x)) * 4];
            n += p[0] < 250 || p[1] < 250 || p[2] < 250;
        }
    return n;
}

}  // namespace

TEST(HardeningBodies, AMeshBodyAsLargeAsTheFormatAllowsRenders) {
    STRIPVIEW_NATIVE_RELEASE_ONLY();
    t::TempDir d;
    const BodyType big = t::dome(181);
    ASSERT_EQ(big.vertices.size(), 32761u);
    ASSERT_EQ(big.triangles.size() / 3, 64800u);
    ASSERT_LE(big.vertices.size(), limits::kMaxMeshVertices);
    const std::string path = d / "big.svr";
    writeChainWithBody(path, big);
    const auto info = t::runStripview("info " + t::shellQuote(path));
    ASSERT_EQ(info.status, 0) << info.err;
    // From above, one camera for both: the dome above the plates. Its coarser self (one draw
    // of 16-bit indices) gives the same picture, but for the facets' shading: no part of the
    // big one is lost.
    const std::string common = " --state 'cam=0.013,0.015,0.15,0.013,0.015,0,0,1,0' --no-legend --width 320 --height 240 -o ";
    const auto r = t::runStripview("render " + t::shellQuote(path) + common + t::shellQuote(d / "big.png"));
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string coarse = d / "coarse.svr";
    writeChainWithBody(coarse, t::dome(91));
    const auto c = t::runStripview("render " + t::shellQuote(coarse) + common + t::shellQuote(d / "coarse.png"));
    ASSERT_EQ(c.status, 0) << c.err;
    const Image bigPicture = readPng(d / "big.png"), coarsePicture = readPng(d / "coarse.png");
    const int dome = inkedRows(bigPicture, 0, 130);
    EXPECT_GT(dome, 320 * 240 / 10) << "the dome's pixels above the plates";
    EXPECT_NEAR(dome, inkedRows(coarsePicture, 0, 130), dome / 100);
    EXPECT_LT(compareImages(bigPicture, coarsePicture, 40).differingPixels, dome / 100);
}

// A mesh body whose every triangle is degenerate (the format allows it) draws nothing, and the
// rest of the picture as without it; it used to stop `render` with exit 1 (an index past the
// scene's meshes: the empty mesh was taken for an unused type's).
TEST(HardeningBodies, AMeshBodyOfDegenerateTrianglesRendersAsNothing) {
    STRIPVIEW_NATIVE_RELEASE_ONLY();
    t::TempDir d;
    BodyType flat;
    flat.name = "flat";
    flat.kind = BodyKind::Mesh;
    flat.vertices = {{0, 0, 0}, {0.01f, 0, 0}, {0.02f, 0, 0}};
    flat.triangles = {0, 1, 2, 2, 2, 2};
    const std::string path = d / "flat.svr";
    writeChainWithBody(path, flat);
    const std::string common = " --state 'cam=0.013,0.015,0.15,0.013,0.015,0,0,1,0' --no-legend --width 320 --height 240 -o ";
    const auto r = t::runStripview("render " + t::shellQuote(path) + common + t::shellQuote(d / "flat.png"));
    ASSERT_EQ(r.status, 0) << r.err;
    const auto none = t::runStripview("render " + t::shellQuote(path) + " --no-pins" + common + t::shellQuote(d / "none.png"));
    ASSERT_EQ(none.status, 0) << none.err;
    EXPECT_EQ(compareImages(readPng(d / "flat.png"), readPng(d / "none.png"), 0).differingPixels, 0);
    const auto e = t::runStripview("export " + t::shellQuote(path) + " -o " + t::shellQuote(d / "flat.ply"));
    EXPECT_EQ(e.status, 0) << e.err;
}
