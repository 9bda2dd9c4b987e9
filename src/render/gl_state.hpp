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
// Everything is read with glGet*: answered from client state, no wait for the GPU (unlike
// glGetError or glReadPixels). Restoring writes back every saved value, changed or not.
#pragma once

#include <array>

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

class GlStateBackup {
public:
    static constexpr int kMaxAttributes = 8;  // the ES 2 minimum of GL_MAX_VERTEX_ATTRIBS

    // attributes: how many locations from 0 to save (<= kMaxAttributes).
    GlStateBackup(int attributes, GlVertexAttribDivisorFn divisor);
    ~GlStateBackup();
    GlStateBackup(const GlStateBackup&) = delete;
    GlStateBackup& operator=(const GlStateBackup&) = delete;

private:
    struct Attribute {
        GLint enabled = 0, buffer = 0, size = 4, type = GL_FLOAT, normalized = 0, stride = 0, divisor = 0;
        void* pointer = nullptr;
    };
    void saveAttributes();
    void restoreAttributes() const;

    GlBufferBackup buffers_;  // restored last: the attributes rebind GL_ARRAY_BUFFER
    int attributes_;
    GlVertexAttribDivisorFn divisor_;
    std::array<Attribute, kMaxAttributes> saved_{};
    GLint program_ = 0, activeTexture_ = GL_TEXTURE0, texture0_ = 0;
    GLboolean blend_ = GL_FALSE, depthTest_ = GL_FALSE, depthMask_ = GL_TRUE, cull_ = GL_FALSE,
              polygonOffset_ = GL_FALSE;
    GLint blendSrcRgb_ = GL_ONE, blendDstRgb_ = GL_ZERO, blendSrcAlpha_ = GL_ONE, blendDstAlpha_ = GL_ZERO;
    GLint depthFunc_ = GL_LESS, cullFace_ = GL_BACK, frontFace_ = GL_CCW;
    GLfloat offsetFactor_ = 0, offsetUnits_ = 0;
};

}  // namespace stripview
