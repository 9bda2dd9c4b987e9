// The renderers' plain types that the viewer's public API shows (viewer/viewer_types.hpp):
// what a draw did, and the capabilities a front end takes away. No GL here: a program that
// embeds the viewer reads them without the renderers' headers (not installed).
//
// How to use:
//   ViewerOptions o; o.caps.maxVertexUniformVectors = 128;  // GLES 2's minimum
//   DrawStats s = viewer.status().stats; s.add(more);
#pragma once

#include <cstddef>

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

}  // namespace stripview
