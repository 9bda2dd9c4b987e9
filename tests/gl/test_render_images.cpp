// Rendered images on Mesa llvmpipe: batching variants give the same picture, the CPU and
// GPU deform paths agree, the gallery matches its golden images, the CLI reports errors.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "app/gallery_scenes.hpp"
#include "app/render_scene.hpp"
#include "image/image.hpp"
#include "support/run_process.hpp"
#include "support/pixel_counts.hpp"

using namespace stripview;
using namespace stripview::app;
using stripview::test::runStripview;
using stripview::test::scratch;
using stripview::test::shellQuote;
using stripview::test::nonBackgroundPixels;

namespace {

// A grid of bent, twisted, stretched strips: enough of them to need several batches at the
// GLES2 minimum of 29 strips per draw.
Scene gridScene(int n) {
    Json doc = Json::parse(R"({"mesh": {"kind": "box", "l": 1, "end": 0.2, "width": 0.25, "thickness": 0.04,
                               "segments": 48}, "strips": [], "zoom": 3,
                               "camera": {"direction": [0.3, -1, 1.2]}, "width": 320, "height": 240})");
    const int side = int(std::ceil(std::sqrt(double(n))));
    for (int i = 0; i < n; ++i) {
        const double x = (i % side) * 1.8, y = (i / side) * 0.6, s = 0.02 * ((i * 7) % 11 - 5);
        doc["strips"].push_back({{"A", {x - 0.5 * (1 + s), y, 0}}, {"B", {x + 0.5 * (1 + s), y + 0.05 * s, 0.02 * s}},
                                 {"phi0", -0.1 * s}, {"phi1", 0.1 * s}, {"du0", 0.05 * s}, {"du1", -0.04 * s}});
    }
    return parseScene(doc, "grid");
}

Image render(const Scene& s, RenderSettings settings, RenderReport* report = nullptr) {
    return renderSceneOffscreen(s, settings, report);
}

std::string outputDir() {
    const std::string d = "golden-output";
    mkdir(d.c_str(), 0755);
    return d;
}

// Writes actual + diff next to the test's working directory when a comparison fails.
void expectSimilar(const Image& expected, const Image& actual, int threshold, double maxOutlierFraction,
                   const std::string& name) {
    ASSERT_EQ(expected.width, actual.width) << name;
    ASSERT_EQ(expected.height, actual.height) << name;
    const ImageDiff d = compareImages(expected, actual, threshold);
    const double fraction = double(d.differingPixels) / (actual.width * actual.height);
    std::printf("%s: %d pixels over %d (%.3f%%), max %d, mean %.4f\n", name.c_str(), d.differingPixels, threshold,
                100 * fraction, d.maxChannelDiff, d.meanChannelDiff);
    if (fraction > maxOutlierFraction) {
        writePng(actual, outputDir() + "/" + name + ".actual.png");
        writePng(d.diffImage, outputDir() + "/" + name + ".diff.png");
    }
    EXPECT_LE(fraction, maxOutlierFraction) << name << ": see build/tests/golden-output/" << name << ".diff.png";
}

}  // namespace

TEST(RenderImages, EveryBatchingVariantGivesTheSameImage) {
    const Scene scene = gridScene(100);
    RenderReport full, small, replicated, smallReplicated;
    RenderSettings s;
    const Image a = render(scene, s, &full);
    s.caps.maxVertexUniformVectors = 128;
    const Image b = render(scene, s, &small);
    s.forceReplicated = true;
    const Image c = render(scene, s, &smallReplicated);
    s.caps.maxVertexUniformVectors = 0;
    const Image d = render(scene, s, &replicated);
    EXPECT_GT(nonBackgroundPixels(a), 5000);
    EXPECT_EQ(small.stats.drawCalls, 4) << small.batching;  // ceil(100 / 29)
    EXPECT_LT(full.stats.drawCalls, small.stats.drawCalls) << full.batching;
    EXPECT_GE(smallReplicated.stats.drawCalls, 4) << smallReplicated.batching;
    for (const RenderReport* r : {&full, &small, &replicated, &smallReplicated}) EXPECT_EQ(r->stats.strips, 100u);
    for (const Image* other : {&b, &c, &d}) {
        const ImageDiff diff = compareImages(a, *other, 0);
        EXPECT_EQ(diff.differingPixels, 0) << "max channel diff " << diff.maxChannelDiff;
    }
}

// The low-memory mode's flushes (RendererOptions::flushEveryStrips) split the draws and
// change no pixel.
TEST(RenderImages, FlushingEveryFewStripsGivesTheSameImage) {
    const Scene scene = gridScene(100);
    RenderSettings s;
    RenderReport plain, flushed;
    const Image a = render(scene, s, &plain);
    s.flushEveryStrips = 30;
    const Image b = render(scene, s, &flushed);
    EXPECT_EQ(plain.stats.flushes, 0);
    EXPECT_GE(flushed.stats.flushes, 3);  // 100 strips, at most 30 between two flushes
    EXPECT_GE(flushed.stats.drawCalls, 4);
    EXPECT_EQ(flushed.stats.strips, 100u);
    EXPECT_GT(nonBackgroundPixels(a), 5000);
    const ImageDiff diff = compareImages(a, b, 0);
    EXPECT_EQ(diff.differingPixels, 0) << "max channel diff " << diff.maxChannelDiff;
}

TEST(RenderImages, CpuAndGpuDeformAgree) {
    const Scene scene = gridScene(30);
    RenderSettings gpu, cpu;
    cpu.path = DeformPath::Cpu;
    RenderReport rg, rc;
    const Image a = render(scene, gpu, &rg), b = render(scene, cpu, &rc);
    EXPECT_GT(nonBackgroundPixels(a), 3000);
    expectSimilar(a, b, 8, 0.002, "cpu-vs-gpu");
    // What the paper's approach saves: uniforms vs every deformed vertex.
    EXPECT_LT(rg.stats.bytesUploaded * 20, rc.stats.bytesUploaded);
}

TEST(RenderImages, ZoomChangesThePicture) {
    Scene scene = gridScene(9);
    scene.camera.fit = false;
    scene.camera.camera = fitCamera(sceneBounds(scene), scene.camera.direction, scene.camera.up, 30, 4.0 / 3);
    const Image a = render(scene, {});
    for (SceneLayer& l : scene.layers) l.style.zoom = 1;
    const Image b = render(scene, {});
    EXPECT_GT(compareImages(a, b, 16).differingPixels, 500);
}

// Golden images of the paper's figures, one test per figure (GoldenImages/Gallery.Matches/NAME,
// so a subset can be picked, as scripts/test-cross.sh does under emulation). Regenerate (after
// checking the new pictures by eye): scripts/update-goldens.sh
class Gallery : public testing::TestWithParam<std::string> {};

std::vector<std::string> galleryNames() {
    std::vector<std::string> names;
    for (const gallery::EmbeddedScene& e : gallery::scenes()) names.push_back(e.name);
    return names;
}

// The golden test of every scene exists: none was left out of the parameters.
TEST(RenderImages, EveryGalleryFigureHasAGoldenTest) { EXPECT_GE(galleryNames().size(), 8u); }

TEST_P(Gallery, Matches) {
    const std::string name = GetParam();
    const gallery::EmbeddedScene* e = nullptr;
    for (const gallery::EmbeddedScene& s : gallery::scenes())
        if (s.name == name) e = &s;
    ASSERT_NE(e, nullptr) << name;
    const std::string golden = std::string(STRIPVIEW_SOURCE_DIR) + "/tests/golden/" + name + ".png";
    const Scene scene = parseScene(parseJson(e->json, name), name);
    RenderSettings oneSample;  // MSAA (ES 3) and supersampling (ES 2) differ at edges
    oneSample.samples = 1;
    const Image actual = render(scene, oneSample);
    Image expected;
    try {
        expected = readPng(golden);
    } catch (const std::exception& ex) {
        writePng(actual, outputDir() + "/" + name + ".actual.png");
        FAIL() << "no golden image " << golden << " (" << ex.what() << "); run scripts/update-goldens.sh";
    }
    // A threshold per pixel plus a small budget of outliers, for other rasterisers.
    expectSimilar(expected, actual, 24, 0.005, name);
}

INSTANTIATE_TEST_SUITE_P(GoldenImages, Gallery, testing::ValuesIn(galleryNames()),
                         [](const testing::TestParamInfo<std::string>& info) {
                             std::string n = info.param;
                             for (char& c : n)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return n;
                         });

// `render` of the demo chain (the CLI, all defaults but one sample and a smaller picture)
// against the picture x86-64 Mesa llvmpipe drew: the same check on every architecture the tests
// run on (arm64 under qemu: scripts/test-cross.sh). Regenerated by scripts/update-goldens.sh.
TEST(RenderImages, DemoChainMatchesItsGoldenImage) {
    const std::string out = scratch("demo-chain.png");
    std::remove(out.c_str());
    const auto r = runStripview("render --samples 1 --width 640 --height 400 -o " + shellQuote(out));
    ASSERT_EQ(r.status, 0) << r.err;
    const Image expected = readPng(std::string(STRIPVIEW_SOURCE_DIR) + "/tests/golden/demo-chain.png");
    expectSimilar(expected, readPng(out), 24, 0.005, "demo-chain");
}

TEST(RenderCli, VerbosePrintsDrawCallsOfA1000StripScene) {
    Scene s = gridScene(1);
    Json doc = Json::parse(R"({"mesh": {"kind": "box", "segments": 16}, "strips": [], "width": 200, "height": 150})");
    for (int i = 0; i < 1000; ++i)
        doc["strips"].push_back({{"A", {(i % 40) * 1.5 - 0.5, (i / 40) * 0.5, 0}}, {"B", {(i % 40) * 1.5 + 0.5, (i / 40) * 0.5, 0}},
                                 {"phi0", 0}, {"phi1", 0.01 * (i % 7)}, {"du0", 0.001 * (i % 5)}, {"du1", 0}});
    const std::string scene = scratch("scene-1000.json"), out = scratch("scene-1000.png");
    std::ofstream(scene) << doc.dump();
    std::remove(out.c_str());
    auto r = runStripview("render " + scene + " -o " + out + " --verbose --max-uniform-vectors 128");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("draw calls: 35"), std::string::npos) << r.err;  // ceil(1000 / 29)
    EXPECT_NE(r.err.find("strips drawn: 1000"), std::string::npos) << r.err;
    EXPECT_GT(nonBackgroundPixels(readPng(out)), 1000);
    r = runStripview("render " + scene + " -o " + out + " --verbose");
    ASSERT_EQ(r.status, 0) << r.err;
    // 4096 vectors: one batch when instanced; replicated, 16-bit indices cap a batch at
    // 65535 / 430 vertices = 152 plates, so 7 draws.
    const bool instanced = r.err.find("(instanced") != std::string::npos;
    EXPECT_NE(r.err.find(instanced ? "draw calls: 1," : "draw calls: 7,"), std::string::npos) << r.err;
}

// --low-memory is one sample plus the flushes: --samples 1's picture, to the pixel; it
// cannot be asked together with a sample count.
TEST(RenderCli, LowMemoryIsTheOneSamplePicture) {
    const std::string one = scratch("demo-1-sample.png"), low = scratch("demo-low-memory.png");
    auto r = runStripview("render --width 320 --height 200 --samples 1 -o " + one);
    ASSERT_EQ(r.status, 0) << r.err;
    r = runStripview("render --width 320 --height 200 --low-memory --verbose -o " + low);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err.find("flushes: 0"), std::string::npos) << r.err;
    const ImageDiff diff = compareImages(readPng(one), readPng(low), 0);
    EXPECT_EQ(diff.differingPixels, 0) << "max channel diff " << diff.maxChannelDiff;
    r = runStripview("render --low-memory --samples 4 -o " + scratch("never.png"));
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("--samples"), std::string::npos) << r.err;
}

// Outputs by extension: -o x.jpg is a JPEG (its bytes, and another decoder than ours, ffmpeg,
// reads it back within JPEG's error of the PNG); --quality trades size; any other extension
// is refused with one line before any rendering, and nothing is written.
TEST(RenderCli, AJpegByItsExtensionAndNoOtherFormat) {
    const std::string png = scratch("demo-320.png"), jpg = scratch("demo-320.jpg"), low = scratch("demo-320-q30.JPEG");
    ASSERT_EQ(runStripview("render --width 320 --height 180 -o " + png).status, 0);
    auto r = runStripview("render --width 320 --height 180 -o " + jpg);
    ASSERT_EQ(r.status, 0) << r.err;
    std::ifstream in(jpg, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GT(bytes.size(), 3u);
    EXPECT_EQ(bytes.substr(0, 3), std::string("\xFF\xD8\xFF")) << "a JPEG's start of image";
    const std::string decoded = scratch("demo-320-from-jpeg.png");
    ASSERT_EQ(std::system(("ffmpeg -v error -y -i " + shellQuote(jpg) + " " + shellQuote(decoded)).c_str()), 0);
    const ImageDiff d = compareImages(readPng(png), readPng(decoded), 48);
    EXPECT_LT(d.meanChannelDiff, 3.0);
    EXPECT_LT(d.differingPixels, 320 * 180 / 100) << "pixels off by more than 48";
    r = runStripview("render --width 320 --height 180 --quality 30 -o " + low);
    ASSERT_EQ(r.status, 0) << r.err;
    std::ifstream lowIn(low, std::ios::binary | std::ios::ate);
    EXPECT_LT(size_t(lowIn.tellg()), bytes.size()) << "quality 30 is smaller than the default 92";
    for (const char* name : {"demo.tiff", "demo.bmp", "demo"}) {
        SCOPED_TRACE(name);
        const std::string out = scratch(name);
        r = runStripview("render --width 320 --height 180 -o " + out);
        EXPECT_EQ(r.status, 2);
        EXPECT_NE(r.err.find("end the name in .png, .jpg or .jpeg"), std::string::npos) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_NE(::access(out.c_str(), F_OK), 0) << "nothing written";
    }
    EXPECT_EQ(runStripview("render --quality 0 -o " + jpg).status, 2);
}

TEST(RenderCli, BadScenesNameFileAndKeyAndWriteNothing) {
    const std::string out = scratch("bad-scene.png"), bad = scratch("bad-scene.json");
    struct Case { std::string json, expect; };
    const Case cases[] = {
        {"{", "malformed JSON"},
        {R"({"strips": [{"A":[0,0,0],"B":[1,0,0],"phi0":0,"phi1":0,"du0":0,"du1":0}]})", "mesh: missing"},
        {R"({"mesh": {"kind": "sphere"}, "strips": []})", "mesh.kind: expected one of box|plate"},
        {R"({"mesh": {}, "strips": []})", "strips: expected a non-empty array"},
        {R"({"mesh": {}, "strips": [{"A":[0,0,0],"B":[1,0,0],"phi0":0,"phi1":0,"du0":0}]})", "strips[0].du1: missing"},
        {R"({"mesh": {"l": -1}, "strips": [{"A":[0,0,0],"B":[1,0,0],"phi0":0,"phi1":0,"du0":0,"du1":0}]})", "mesh:"},
        {R"({"mesh": {}, "color": [2,0,0], "strips": [{"A":[0,0,0],"B":[1,0,0],"phi0":0,"phi1":0,"du0":0,"du1":0}]})", "color: components must be in 0..1"},
        {R"({"mesh": {}, "overlay": {"zoom": -1}, "strips": [{"A":[0,0,0],"B":[1,0,0],"phi0":0,"phi1":0,"du0":0,"du1":0}]})", "overlay.zoom: must be >= 0"},
        {R"({"mesh": {}, "field": {"range": [1, 0]}, "strips": [{"A":[0,0,0],"B":[1,0,0],"phi0":0,"phi1":0,"du0":0,"du1":0}]})", "field.range: max must be > min"},
        {R"({"mesh": {}, "camera": {"eye": [0,0,0], "target": [0,0,0]}, "strips": [{"A":[0,0,0],"B":[1,0,0],"phi0":0,"phi1":0,"du0":0,"du1":0}]})", "camera: eye and target must differ"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.json);
        std::ofstream(bad) << c.json;
        std::remove(out.c_str());
        const auto r = runStripview("render " + bad + " -o " + out);
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_NE(r.err.find("bad-scene.json: "), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
        struct stat st;
        EXPECT_NE(stat(out.c_str(), &st), 0) << "an output was written";
    }
    const auto missing = runStripview("render no-such-scene.json -o " + out);  // relative: not found
    EXPECT_EQ(missing.status, 2);
    EXPECT_NE(missing.err.find("no-such-scene.json: cannot open"), std::string::npos) << missing.err;
}

TEST(RenderCli, UnwritableOutputFailsCleanly) {
    const std::string ok = scratch("ok-scene.json");
    std::ofstream(ok) << R"({"mesh": {}, "strips": [{"A":[-0.5,0,0],"B":[0.5,0,0],"phi0":0,"phi1":0,"du0":0,"du1":0}]})";
    const auto r = runStripview("render " + ok + " -o /nonexistent-dir/out.png");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("/nonexistent-dir/out.png"), std::string::npos) << r.err;
}
