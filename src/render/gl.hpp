// The one GL include of the renderer: GLES 2 headers plus the few ES 3 enums and the
// function-pointer types of the optional entry points (instancing, MSAA) that GlCaps loads.
//
// How to use: `#include "render/gl.hpp"` and nothing else GL-related. Call ES 2 functions
// directly; call ES 3 / extension functions only through the pointers in GlCaps, and only
// when its flag says so (see gl_caps.hpp). No EGL and no platform #ifdef beyond this file.
#pragma once

#include <GLES2/gl2.h>
#include <GLES2/gl2ext.h>

// ES 3.0 enums used on the ES 3 paths (values from GLES3/gl3.h). Guarded: Emscripten's and
// other SDKs' gl2ext.h may already define some of them.
#ifndef GL_RGBA8
#define GL_RGBA8 0x8058
#endif
#ifndef GL_RGBA32F
#define GL_RGBA32F 0x8814
#endif
#ifndef GL_RGBA16F
#define GL_RGBA16F 0x881A
#endif
#ifndef GL_DEPTH_COMPONENT24
#define GL_DEPTH_COMPONENT24 0x81A6
#endif
#ifndef GL_READ_FRAMEBUFFER
#define GL_READ_FRAMEBUFFER 0x8CA8
#endif
#ifndef GL_DRAW_FRAMEBUFFER
#define GL_DRAW_FRAMEBUFFER 0x8CA9
#endif
#ifndef GL_READ_FRAMEBUFFER_BINDING
#define GL_READ_FRAMEBUFFER_BINDING 0x8CAA
#endif
#ifndef GL_DRAW_FRAMEBUFFER_BINDING
#define GL_DRAW_FRAMEBUFFER_BINDING 0x8CA6
#endif
#ifndef GL_MAX_SAMPLES
#define GL_MAX_SAMPLES 0x8D57
#endif
#ifndef GL_RENDERBUFFER_SAMPLES
#define GL_RENDERBUFFER_SAMPLES 0x8CAB
#endif
#ifndef GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE
#define GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE 0x8D56
#endif
#ifndef GL_FRAMEBUFFER_UNDEFINED
#define GL_FRAMEBUFFER_UNDEFINED 0x8219
#endif
#ifndef GL_VERTEX_ATTRIB_ARRAY_DIVISOR
#define GL_VERTEX_ATTRIB_ARRAY_DIVISOR 0x88FE
#endif
#ifndef GL_HALF_FLOAT
#define GL_HALF_FLOAT 0x140B
#endif

namespace stripview {

// Optional entry points. One type serves the ES 3 core, EXT and ANGLE variants: their
// signatures are the same.
typedef void(GL_APIENTRYP GlVertexAttribDivisorFn)(GLuint index, GLuint divisor);
typedef void(GL_APIENTRYP GlDrawArraysInstancedFn)(GLenum mode, GLint first, GLsizei count,
                                                   GLsizei instanceCount);
typedef void(GL_APIENTRYP GlDrawElementsInstancedFn)(GLenum mode, GLsizei count, GLenum type,
                                                     const void* indices,
                                                     GLsizei instanceCount);
typedef void(GL_APIENTRYP GlRenderbufferStorageMultisampleFn)(GLenum target, GLsizei samples,
                                                              GLenum internalformat,
                                                              GLsizei width, GLsizei height);
typedef void(GL_APIENTRYP GlBlitFramebufferFn)(GLint srcX0, GLint srcY0, GLint srcX1,
                                               GLint srcY1, GLint dstX0, GLint dstY0,
                                               GLint dstX1, GLint dstY1, GLbitfield mask,
                                               GLenum filter);

// One integer of glGetIntegerv: a binding, a limit.
inline GLint glInt(GLenum name) {
    GLint v = 0;
    glGetIntegerv(name, &v);
    return v;
}

}  // namespace stripview
