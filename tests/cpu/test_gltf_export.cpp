// The animated glTF writer (chain/gltf_export.hpp) read back by this test's own GLB reader: the
// container, the nodes, targets and animation, and a plate's positions rebuilt from the file's
// bytes as a viewer does (base + weighted targets, turned and moved) against the CPU core; the
// deviation it reports, growing with the zoom as a second-order expansion's must; a hidden
// plate; bad input; the size estimate.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "chain/body_mesh.hpp"
#include "chain/demo_chain.hpp"
#include "chain/gltf_export.hpp"
#include "chain/plate_mesh.hpp"

using namespace stripview;

namespace gltf_export_test {

using nlohmann::json;

// 100 plates (two pitches), pins and sheaves, 4 frames, coarse meshes.
struct Run {
    DemoChain chain{[] {
        DemoParams p;
        p.links = 50;
        p.platesAcross = 2;
        p.frames = 4;
        return p;
    }()};
    std::vector<Mesh> plates, bodies;
    GltfFrames frames;
    Run() {
        const ChainInfo& info = chain.info();
        for (const PlateType& t : info.types) plates.push_back(makePlateMesh(t, tessellation("coarse")));
        for (const BodyType& t : info.bodyTypes) bodies.push_back(makeBodyMesh(t));
        for (size_t k = 0; k < info.frameCount(); ++k) {
            frames.times.push_back(info.frameTimes[k]);
            frames.states.emplace_back();
            chain.readFrame(k, frames.states.back());
            frames.poses.emplace_back();
            chain.readBodyPoses(k, frames.poses.back());
        }
    }
};
const Run& run() {
    static const Run r;
    return r;
}

struct Glb {
    json doc;
    std::string bin;
    // An accessor's floats (zeros when it has no buffer view).
    std::vector<float> floats(int accessor) const {
        const json& a = doc["accessors"][size_t(accessor)];
        const size_t n = a["count"].get<size_t>() * (a["type"] == "SCALAR" ? 1 : a["type"] == "VEC3" ? 3 : 4);
        std::vector<float> out(n, 0.0f);
        if (!a.contains("bufferView")) return out;
        const json& v = doc["bufferViews"][a["bufferView"].get<size_t>()];
        const size_t at = v["byteOffset"].get<size_t>() + a.value("byteOffset", size_t(0));
        EXPECT_LE(at + 4 * n, v["byteOffset"].get<size_t>() + v["byteLength"].get<size_t>());
        std::memcpy(out.data(), bin.data() + at, 4 * n);
        return out;
    }
};

uint32_t u32(const std::string& s, size_t at) {
    uint32_t x = 0;
    std::memcpy(&x, s.data() + at, 4);
    return x;
}

Glb readGlb(const std::string& file) {
    Glb g;
    EXPECT_GE(file.size(), 28u);
    EXPECT_EQ(u32(file, 0), 0x46546C67u);  // "glTF"
    EXPECT_EQ(u32(file, 4), 2u);
    EXPECT_EQ(u32(file, 8), file.size());
    const uint32_t jsonBytes = u32(file, 12);
    EXPECT_EQ(u32(file, 16), 0x4E4F534Au);
    EXPECT_EQ(jsonBytes % 4, 0u);
    g.doc = json::parse(file.substr(20, jsonBytes));
    const size_t binAt = 20 + jsonBytes;
    EXPECT_EQ(u32(file, binAt + 4), 0x004E4942u);
    g.bin = file.substr(binAt + 8, u32(file, binAt));
    EXPECT_EQ(g.bin.size(), g.doc["buffers"][0]["byteLength"].get<size_t>());
    return g;
}

GltfOptions options(double zoom) {
    GltfOptions o;
    o.zoom = zoom;
    o.color = [](double f) { return glm::vec3(float(std::clamp(f / 500, 0.0, 1.0)), 0.5f, 0.25f); };
    return o;
}

std::string write(const GltfFrames& frames, const GltfOptions& o, GltfStats* stats = nullptr) {
    std::string bytes;
    const GltfStats s = writeGlb(run().chain.info(), run().plates, run().bodies, frames, o,
                                 [&](const std::string& piece) { bytes += piece; });
    if (stats) *stats = s;
    EXPECT_EQ(s.bytes, bytes.size());
    return bytes;
}

// The animation's sampler output of `path` for `node`.
std::vector<float> channel(const Glb& g, int node, const std::string& path) {
    const json& a = g.doc["animations"][0];
    for (const json& c : a["channels"])
        if (c["target"]["node"] == node && c["target"]["path"] == path)
            return g.floats(a["samplers"][c["sampler"].get<size_t>()]["output"].get<int>());
    return {};
}

TEST(GltfExport, NodesTargetsAndAnimationOfTheRun) {
    const ChainInfo& info = run().chain.info();
    const Glb g = readGlb(write(run().frames, options(100)));
    const json& root = g.doc["nodes"][0];
    EXPECT_EQ(root["name"], "stripview");
    EXPECT_EQ(root["children"].size(), info.plateCount() + info.bodyCount());
    EXPECT_EQ(g.doc["meshes"].size(), info.types.size() + info.bodyTypes.size());
    for (size_t m = 0; m < info.types.size(); ++m) {
        const json& p = g.doc["meshes"][m]["primitives"][0];
        ASSERT_EQ(p["targets"].size(), size_t(kGltfMorphTargets));
        for (const json& t : p["targets"]) {  // every target moves all three (three.js needs it)
            EXPECT_TRUE(t.contains("POSITION") && t.contains("NORMAL") && t.contains("COLOR_0"));
            EXPECT_TRUE(g.doc["accessors"][t["POSITION"].get<size_t>()].contains("min"));
        }
    }
    const std::vector<float> times = g.floats(g.doc["animations"][0]["samplers"][0]["input"].get<int>());
    ASSERT_EQ(times.size(), info.frameCount());
    EXPECT_FLOAT_EQ(times.back(), float(info.frameTimes.back() - info.frameTimes.front()));
    EXPECT_EQ(channel(g, 1, "weights").size(), info.frameCount() * kGltfMorphTargets);
    EXPECT_TRUE(channel(g, 1, "scale").empty());  // every state finite: no plate hides
    // A pin follows its poses.
    const int pin = int(1 + info.plateCount());
    const std::vector<float> at = channel(g, pin, "translation");
    ASSERT_EQ(at.size(), 3 * info.frameCount());
    const glm::dvec3 moved = run().frames.poses[3][0].position - run().frames.poses[0][0].position;
    EXPECT_NEAR(at[9] - at[0], moved.x, 1e-6);
    EXPECT_NEAR(at[10] - at[1], moved.y, 1e-6);
}

// A plate rebuilt from the file as a viewer draws it, against the CPU core, at a zoom that
// makes the deformation plain to see (this run: 0.9 um at zoom 30, 33 um at zoom 100, the
// third-order terms the expansion leaves out).
TEST(GltfExport, APlateFromTheFileIsTheCoreWithinAMicrometre) {
    const ChainInfo& info = run().chain.info();
    const double zoom = 30;
    GltfStats stats;
    const Glb g = readGlb(write(run().frames, options(zoom), &stats));
    const json& root = g.doc["nodes"][0];
    const glm::dvec3 origin(root["translation"][0].get<double>(), -root["translation"][2].get<double>(),
                            root["translation"][1].get<double>());
    double largest = 0, moved = 0;
    for (uint32_t plate : {0u, 1u, 37u}) {
        const int node = int(1 + plate);
        const json& n = g.doc["nodes"][size_t(node)];
        const json& prim = g.doc["meshes"][n["mesh"].get<size_t>()]["primitives"][0];
        const std::vector<float> base = g.floats(prim["attributes"]["POSITION"].get<int>());
        std::vector<std::vector<float>> targets;
        for (const json& t : prim["targets"]) targets.push_back(g.floats(t["POSITION"].get<int>()));
        const std::vector<float> T = channel(g, node, "translation"), R = channel(g, node, "rotation"),
                                 W = channel(g, node, "weights");
        const uint32_t type = info.plateType[plate];
        const double l = info.types[type].pitch;
        const Mesh& mesh = run().plates[type];
        ASSERT_EQ(base.size(), 3 * mesh.vertexCount());
        for (size_t k = 0; k < info.frameCount(); ++k) {
            const StripFrame<double> f = prepareStrip(run().frames.states[k][plate], l, zoom);
            const glm::dmat3 rot =
                glm::mat3_cast(glm::dquat(R[4 * k + 3], R[4 * k], R[4 * k + 1], R[4 * k + 2]));
            for (size_t v = 0; v < mesh.vertexCount(); ++v) {
                glm::dvec3 local(base[3 * v], base[3 * v + 1], base[3 * v + 2]);
                for (size_t t = 0; t < targets.size(); ++t)
                    local += double(W[k * targets.size() + t]) *
                             glm::dvec3(targets[t][3 * v], targets[t][3 * v + 1], targets[t][3 * v + 2]);
                const glm::dvec3 drawn = rot * local + glm::dvec3(T[3 * k], T[3 * k + 1], T[3 * k + 2]) + origin;
                const glm::dvec3 core = deformPosition(f, l, glm::dvec3(mesh.positions[v]), DeformOptions{});
                largest = std::max(largest, glm::length(drawn - core));
                moved = std::max(moved, glm::length(local - glm::dvec3(mesh.positions[v])));
            }
        }
    }
    EXPECT_LT(largest, 2e-6);               // m
    EXPECT_GT(moved, 10e-6);                // the targets do deform the plate
    EXPECT_LE(largest, stats.maxDeviation * 1.01 + 1e-9);  // the writer's own figure bounds these
    EXPECT_GT(stats.maxColorDeviation, 0.0);
    EXPECT_LT(stats.maxColorDeviation, 0.02);
}

// The shape targets are the second-order expansion: the error grows about as the cube of the
// zoom once it passes float rounding.
TEST(GltfExport, TheDeviationGrowsWithTheZoom) {
    GltfStats low, high;
    write(run().frames, options(1), &low);
    write(run().frames, options(3000), &high);
    EXPECT_LT(low.maxDeviation, 1e-7);
    EXPECT_GT(high.maxDeviation, 10 * low.maxDeviation);
}

TEST(GltfExport, APlateWithoutAFiniteStateHidesThere) {
    GltfFrames frames = run().frames;
    frames.states[2][5].phi1 = NAN;
    const Glb g = readGlb(write(frames, options(10)));
    const std::vector<float> scale = channel(g, 1 + 5, "scale");
    ASSERT_EQ(scale.size(), 3 * frames.times.size());
    EXPECT_EQ(scale[3 * 1], 1.0f);
    EXPECT_EQ(scale[3 * 2], 0.0f);
    EXPECT_EQ(scale[3 * 3], 1.0f);
    for (float w : channel(g, 1 + 5, "weights")) EXPECT_TRUE(std::isfinite(w));
}

TEST(GltfExport, BadInputIsRefusedAndTheEstimateIsClose) {
    const ChainInfo& info = run().chain.info();
    auto put = [](const std::string&) { ADD_FAILURE() << "wrote after bad input"; };
    GltfFrames none;
    EXPECT_THROW(writeGlb(info, run().plates, run().bodies, none, options(1), put), std::invalid_argument);
    GltfFrames backwards = run().frames;
    std::swap(backwards.times[0], backwards.times[1]);
    EXPECT_THROW(writeGlb(info, run().plates, run().bodies, backwards, options(1), put), std::invalid_argument);
    GltfFrames short_ = run().frames;
    short_.states[1].pop_back();
    EXPECT_THROW(writeGlb(info, run().plates, run().bodies, short_, options(1), put), std::invalid_argument);

    const double actual = double(write(run().frames, options(1)).size());
    const double guess = double(estimateGlbBytes(info, run().plates, run().bodies, run().frames.times.size()));
    EXPECT_NEAR(guess / actual, 1.0, 0.15) << guess << " estimated, " << actual << " written";
}

}  // namespace gltf_export_test
