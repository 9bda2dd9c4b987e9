// Backups of the GL state the renderer changes, put back when they go out of scope, so that it
// can draw inside a frame of someone else's (an embedding program that owns the context).
// After imgui_impl_opengl3's backup/restore around its draws.
//
// How to use:
//   {
//       GlStateBackup saved(5, caps.vertexAttribDivisor);  // attribute locations 0..4
//       glUseProgram(...); glEnable(GL_BLEND); ... draw ...
//   }                                                      // all of it as it was
//   { GlBufferBackup saved; glBindBuffer(GL_ARRAY_BUFFER, b); glBufferData(...); }
//
// GlBufferBackup: the GL_ARRAY_BUFFER and GL_ELEMENT_ARRAY_BUFFER bindings (the latter is state
// of the bound vertex array object, so a guest that binds its index buffer must put it back).
// GlStateBackup, in addition:
//   - the program (GL_CURRENT_PROGRAM);
//   - GL_BLEND and the four factors of glBlendFuncSeparate;
//   - GL_DEPTH_TEST, glDepthFunc, glDepthMask;
//   - GL_CULL_FACE, glCullFace, glFrontFace; GL_POLYGON_OFFSET_FILL and glPolygonOffset;
//   - glActiveTexture and the GL_TEXTURE_2D binding of unit 0;
//   - vertex attributes 0 .. attributes-1: enabled, buffer, size, type, normalized, stride,
//     pointer, and the instancing divisor when `divisor` is non-null (instancing available).
// Not saved, so not to be changed under a backup: framebuffer, viewport, scissor, colour and
// stencil masks, stencil test, blend equation and colour, clear values, pixel store, other
// texture units, generic vertex attribute values, vertex array object binding.
//
// Restoring writes back every saved value, changed or not.
//
// Reading the state (glGet*) costs nothing in a native driver (client state), but in a browser
// most of those reads are round trips to the GPU process that wait for all the work queued
// before them: in Chromium with SwiftShader the web viewer spent most of each frame in them
// (about 200 ms: the previous frame's rasterization; docs/benchmark-history.md, "The page waited
// for the GPU").
// So a context that one front end owns reads it once: GlStateCache.
//
//   GlStateCache cache(options.ownsContext);                    // one per renderer
//   { GlStateBackup saved(cache, 5, caps.vertexAttribDivisor); ... draw ... }
#pragma once

#include <array>
#include <optional>

#include "render/gl.hpp"

namespace stripview {

class GlBufferBackup {
public:
    GlBufferBackup();
    ~GlBufferBackup();
    GlBufferBackup(const GlBufferBackup&) = delete;
    GlBufferBackup& operator=(const GlBufferBackup&) = delete;

private:
    GLint arrayBuffer_ = 0, elementBuffer_ = 0;
};

// The state a GlStateBackup saves and puts back (the list above).
struct GlState {
    static constexpr int kMaxAttributes = 8;  // the ES 2 minimum of GL_MAX_VERTEX_ATTRIBS
    struct Attribute {
        GLint enabled = 0, buffer = 0, size = 4, type = GL_FLOAT, normalized = 0, stride = 0, divisor = 0;
        void* pointer = nullptr;
    };
    int attributes = 0;  // locations 0 .. attributes-1 are in `attribute`
    std::array<Attribute, kMaxAttributes> attribute{};
    GLint arrayBuffer = 0, elementBuffer = 0;  // put back last: the attributes rebind GL_ARRAY_BUFFER
    GLint program = 0, activeTexture = GL_TEXTURE0, texture0 = 0;
    GLboolean blend = GL_FALSE, depthTest = GL_FALSE, depthMask = GL_TRUE, cull = GL_FALSE, polygonOffset = GL_FALSE;
    GLint blendSrcRgb = GL_ONE, blendDstRgb = GL_ZERO, blendSrcAlpha = GL_ONE, blendDstAlpha = GL_ZERO;
    GLint depthFunc = GL_LESS, cullFace = GL_BACK, frontFace = GL_CCW;
    GLfloat offsetFactor = 0, offsetUnits = 0;

    // attributes: how many locations from 0 (<= kMaxAttributes); the divisors where `divisor`
    // is non-null (instancing available).
    static GlState read(int attributes, GlVertexAttribDivisorFn divisor);
    void write(GlVertexAttribDivisorFn divisor) const;
};

// Where backups take the state they put back from. Not owned (a guest in someone else's
// frame): read at every backup, as the host may change it between two. Owned (the front end's
// own context, RendererOptions::ownsContext): nobody else changes it, so the state before a
// backup is the one the last backup put back; it is read at the first and kept.
class GlStateCache {
public:
    explicit GlStateCache(bool owned) : owned_(owned) {}
    GlState state(int attributes, GlVertexAttribDivisorFn divisor);

private:
    bool owned_;
    std::optional<GlState> rest_;
};

class GlStateBackup {
public:
    static constexpr int kMaxAttributes = GlState::kMaxAttributes;

    // attributes: how many locations from 0 to save (<= kMaxAttributes). The first reads the
    // state now; the second takes it from `cache`.
    GlStateBackup(int attributes, GlVertexAttribDivisorFn divisor);
    GlStateBackup(GlStateCache& cache, int attributes, GlVertexAttribDivisorFn divisor);
    ~GlStateBackup();
    GlStateBackup(const GlStateBackup&) = delete;
    GlStateBackup& operator=(const GlStateBackup&) = delete;

private:
    GlVertexAttribDivisorFn divisor_;
    GlState saved_;
};

}  // namespace stripview
