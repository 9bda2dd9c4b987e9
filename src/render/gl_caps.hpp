// What the current GL context can do, detected once, plus GL error handling.
//
// How to use:
//   GlCaps caps = detectCaps(context.procAddress());        // context current on this thread
//   if (caps.instancing) caps.vertexAttribDivisor(loc, 1);  // else replicate per batch
//   if (caps.msaa) ...                                      // else supersample
//   ... glDraw...; checkGl("draw strips");                  // throws GlError "draw strips: GL_INVALID_..."
//   debugCheckGl("draw strips");                            // the same, only where glChecks() is on
//
// Tests force the GLES2-minimum paths on any driver with CapsOverrides, e.g.
//   detectCaps(getProc, {/*disableInstancing*/ true, /*disableMsaa*/ true, 128});
// Overrides only take away: a disabled feature reads false with null pointers, and
// maxVertexUniformVectors becomes min(driver value, override).
//
// Rules of detection (ES 2 / WebGL 1 is the baseline, ES 3 is optional):
//   es3               GL_VERSION starts with "OpenGL ES 3"
//   instancing        ES 3 core glVertexAttribDivisor + glDraw*Instanced, else the ...EXT
//                     functions of GL_EXT_instanced_arrays, else ...ANGLE of
//                     GL_ANGLE_instanced_arrays. Decided by version/extension, never by a
//                     non-null pointer: Mesa's eglGetProcAddress returns ES 3 functions in
//                     an ES 2.0 context too.
//   msaa              ES 3 only: glRenderbufferStorageMultisample + glBlitFramebuffer
//   elementIndexUint  ES 3 or GL_OES_element_index_uint
//   floatRenderTarget ES 3 + GL_EXT_color_buffer_float (RGBA32F), or ES 2 + GL_OES_texture_float
//                     (RGBA/FLOAT); in both cases only if a 1x1 float FBO is complete and
//                     reads back with glReadPixels(GL_FLOAT) without a GL error. (Mesa 22.3
//                     llvmpipe, ES 2.0 context: OES_texture_float is there, but the RGBA/FLOAT
//                     FBO is GL_FRAMEBUFFER_UNSUPPORTED, so floatRenderTarget is false.)
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "render/gl.hpp"
#include "render/render_types.hpp"

namespace stripview {

struct GlError : std::runtime_error {
    using runtime_error::runtime_error;
};

// "GL_INVALID_ENUM", ...; "unknown GL error" otherwise.
const char* glErrorName(GLenum error);
// "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT", ...
const char* framebufferStatusName(GLenum status);

// Throws GlError "<what>: GL_INVALID_OPERATION[, ...]" if glGetError reports anything (all
// pending error flags are drained and named).
void checkGl(const char* what);
// Error checks after draws. glGetError makes the driver answer for all the work queued before
// it (in a browser, a round trip to the GPU process: MDN "WebGL best practices"), and it takes
// error flags that belong to whoever else draws in the context. So the renderer's draws, mesh
// uploads and program builds check only through debugCheckGl, which does nothing unless
// glChecks() is on:
//   - on in builds without NDEBUG (Debug), off in Release;
//   - STRIPVIEW_GL_CHECKS=1 (or 0) in the environment, read at the first call, overrides that
//     (the GL tests set it, for themselves and the stripview processes they start);
//   - setGlChecks(on) overrides both, for the rest of the process.
// Compile and link failures throw regardless (GL_COMPILE_STATUS / GL_LINK_STATUS, with the
// info log), and so do resource creation (render targets, caps) and readbacks, which run once
// or wait for the GPU anyway.
bool glChecks();
void setGlChecks(bool on);
void debugCheckGl(const char* what);

// Throws GlError "<what>: framebuffer incomplete: GL_FRAMEBUFFER_..." unless the framebuffer
// bound to `target` is complete.
void checkFramebufferComplete(const char* what, GLenum target = GL_FRAMEBUFFER);

// CapsOverrides: render/render_types.hpp (GL-free: ViewerOptions holds it).
struct GlCaps {
    std::string version;  // GL_VERSION, e.g. "OpenGL ES 3.2 Mesa 22.3.6"
    std::string renderer, vendor, shadingLanguageVersion;
    // GL_RENDERER names a software rasterizer (isSoftwareRenderer). A browser masks it
    // ("WebKit WebGL"): there the page asks WEBGL_debug_renderer_info instead (web/viewer.js).
    bool software = false;
    bool es3 = false;
    std::vector<std::string> extensions;  // GL_EXTENSIONS, split

    int maxVertexUniformVectors = 0;  // after CapsOverrides
    int driverMaxVertexUniformVectors = 0;
    int maxVertexAttribs = 0, maxVaryingVectors = 0, maxTextureSize = 0;
    int maxRenderbufferSize = 0;

    bool instancing = false;
    std::string instancingSource;  // "ES 3 core", "GL_EXT_instanced_arrays", ..., "none",
                                   // "disabled by CapsOverrides"
    GlVertexAttribDivisorFn vertexAttribDivisor = nullptr;
    GlDrawArraysInstancedFn drawArraysInstanced = nullptr;
    GlDrawElementsInstancedFn drawElementsInstanced = nullptr;

    bool msaa = false;
    int maxSamples = 0;  // 0 without msaa
    GlRenderbufferStorageMultisampleFn renderbufferStorageMultisample = nullptr;
    GlBlitFramebufferFn blitFramebuffer = nullptr;

    bool elementIndexUint = false;
    bool depth24 = false;  // ES 3 or GL_OES_depth24: DEPTH_COMPONENT24 renderbuffers

    bool floatRenderTarget = false;
    GLenum floatInternalFormat = 0;  // GL_RGBA32F (ES 3) or GL_RGBA (ES 2 + OES_texture_float)
    std::string floatRenderTargetSource;  // which path, or why there is none

    CapsOverrides overrides;  // as applied

    bool hasExtension(std::string_view name) const;
};

GlCaps detectCaps(void* (*getProc)(const char*), const CapsOverrides& overrides = {});

// Mesa llvmpipe / softpipe / swrast, SwiftShader, Microsoft's "Basic Render Driver", or any
// renderer calling itself "Software" (case-insensitive): a rasterizer on the CPU.
bool isSoftwareRenderer(std::string_view renderer);

// Multi-line summary of every field, for logs and test output.
std::string describeCaps(const GlCaps& caps);

}  // namespace stripview
