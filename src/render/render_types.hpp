// The renderers' plain types: what a draw did, the capabilities a front end takes away, and
// what the strip and body renderers are given to draw (the scene, viewer/scene.hpp, holds
// them). No GL here: the GL-free scene and settings, and a program that embeds the viewer,
// read them without the renderers' headers (not installed).
//
// How to use:
//   ViewerOptions o; o.caps.maxVertexUniformVectors = 128;  // GLES 2's minimum
//   DrawStats s = viewer.status().stats; s.add(more);
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "chain/chain.hpp"
#include "core/strip.hpp"
#include "image/colormap.hpp"

namespace stripview {

struct DrawStats {
    int drawCalls = 0;
    size_t strips = 0;
    size_t vertices = 0;        // vertices processed by the vertex stage
    size_t bytesUploaded = 0;   // uniform + buffer bytes sent to GL by this draw
    size_t culled = 0;          // strips (or bodies) left out as wholly outside the view (or cut away)
    size_t bodies = 0;          // rigid bodies drawn (render/body_renderer.hpp)
    size_t coarser = 0;         // strips drawn at a coarser level than their mesh's finest
    size_t oneSided = 0;        // strips and bodies drawn without a side turned away (faceCulling)
    int flushes = 0;            // glFlush calls of RendererOptions::flushEveryStrips
    // Wall time (steady_clock) of the renderer's own CPU work inside the draw, GL calls
    // excluded: grouping by mesh, zoom + chord frame + packing on the GPU path; grouping,
    // zoom and every vertex's deformation on the CPU path. For `stripview bench`.
    double cpuSeconds = 0;
    void add(const DrawStats& o) {
        drawCalls += o.drawCalls;
        strips += o.strips;
        vertices += o.vertices;
        bytesUploaded += o.bytesUploaded;
        culled += o.culled;
        bodies += o.bodies;
        coarser += o.coarser;
        oneSided += o.oneSided;
        flushes += o.flushes;
        cpuSeconds += o.cpuSeconds;
    }
};

struct CapsOverrides {
    bool disableInstancing = false, disableMsaa = false;
    int maxVertexUniformVectors = 0;  // 0 = driver value
};

// The strip renderer's input (render/strip_renderer.hpp), as the scene holds it.
// What to draw: states[i] with mesh meshOfStrip[i]; visible (optional, same size) skips
// strips whose state is invalid in this frame.
struct StripDraw {
    std::vector<StripState> states;
    std::vector<uint32_t> meshOfStrip;
    std::vector<uint8_t> visible;
};

// One pass over the strips: how they are deformed and shaded.
struct LayerStyle {
    DeformOptions kinematics;
    double zoom = 1.0;
    glm::vec4 color{0.72f, 0.72f, 0.74f, 1.0f};  // alpha < 1: translucent (blended, no depth write)
    glm::vec4 material{0.22f, 0.78f, 0.45f, 40.0f};  // ambient, diffuse, specular, shininess
    bool fieldColors = false;
    // Opaque layers: cull back faces (the plates are closed; half the triangles). Off by
    // default: cut views see inside. Translucent layers always cull.
    bool cullBackFaces = false;
    // Each strip at the coarsest of its mesh's levels (addLevel) that looks the same to a
    // pixel; off: always the finest. The GPU path only (the CPU path deforms the finest).
    bool levelOfDetail = false;
    // With levelOfDetail: the tolerance is at least this many pixels, whatever lodTolerance
    // gives (0: no floor). The viewers' frames while moving on software GL take
    // kMovingLodPixels (viewer/viewer.hpp); a still picture takes none.
    double lodFloorPixels = 0;
};

struct FieldStyle {
    ColorMap map = ColorMap::Viridis;
    double min = 0, max = 1;
};

enum class DeformPath {
    Gpu,  // strip.vert: the paper's approach
    Cpu,  // the C++ core deforms every vertex, uploaded each draw, drawn by passthrough.vert
};

// The body renderer's input (render/body_renderer.hpp), as the scene holds it.
struct BodyDraw {
    std::vector<BodyPose> poses;
    std::vector<uint32_t> meshOfBody;  // per body: an addMesh id
    std::vector<uint8_t> visible;      // optional, same size: 0 leaves the body out
    uint32_t firstPickId = 0;          // body i has the pick id firstPickId + i + 1
};

struct BodyStyle {
    glm::vec4 color{0.62f, 0.64f, 0.68f, 1.0f};       // alpha < 1: translucent
    glm::vec4 material{0.25f, 0.7f, 0.6f, 60.0f};     // ambient, diffuse, specular, shininess
    bool fieldColors = false;                          // by BodyPose::field
    bool cullBackFaces = true;                         // the meshes are closed (not when cut)
    // A cut-away: only what lies where dot(clipPlane.xyz, p) + clipPlane.w >= 0 (world
    // coordinates) is drawn and picked.
    bool clip = false;
    glm::dvec4 clipPlane{0.0, 0.0, 1.0, 0.0};
};

}  // namespace stripview
