#include "render/gl_caps.hpp"

#include <algorithm>
#include <cctype>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <sstream>

namespace stripview {

const char* glErrorName(GLenum error) {
    switch (error) {
        case GL_NO_ERROR: return "GL_NO_ERROR";
        case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
        case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
        case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
        default: return "unknown GL error";
    }
}

const char* framebufferStatusName(GLenum status) {
    switch (status) {
        case GL_FRAMEBUFFER_COMPLETE: return "GL_FRAMEBUFFER_COMPLETE";
        case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT";
        case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT:
            return "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT";
        case GL_FRAMEBUFFER_INCOMPLETE_DIMENSIONS: return "GL_FRAMEBUFFER_INCOMPLETE_DIMENSIONS";
        case GL_FRAMEBUFFER_UNSUPPORTED: return "GL_FRAMEBUFFER_UNSUPPORTED";
        case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE: return "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE";
        case GL_FRAMEBUFFER_UNDEFINED: return "GL_FRAMEBUFFER_UNDEFINED";
        case 0: return "0 (glCheckFramebufferStatus failed)";
        default: return "unknown framebuffer status";
    }
}

void checkGl(const char* what) {
    std::string names;
    // glGetError returns one flag per call; bounded in case a lost context keeps reporting.
    for (int i = 0; i < 16; ++i) {
        const GLenum e = glGetError();
        if (e == GL_NO_ERROR) break;
        if (!names.empty()) names += ", ";
        names += glErrorName(e);
    }
    if (!names.empty()) throw GlError(std::string(what) + ": " + names);
}

namespace {

std::atomic<int> glChecksState{-1};  // -1: not decided yet, else 0 / 1

bool defaultGlChecks() {
    const char* env = std::getenv("STRIPVIEW_GL_CHECKS");
    if (env && *env) return std::strcmp(env, "0") != 0;
#ifdef NDEBUG
    return false;
#else
    return true;
#endif
}

}  // namespace

bool glChecks() {
    int state = glChecksState.load(std::memory_order_relaxed);
    if (state < 0) {
        state = defaultGlChecks() ? 1 : 0;
        glChecksState.store(state, std::memory_order_relaxed);
    }
    return state == 1;
}

void setGlChecks(bool on) { glChecksState.store(on ? 1 : 0, std::memory_order_relaxed); }

void debugCheckGl(const char* what) {
    if (glChecks()) checkGl(what);
}

void checkFramebufferComplete(const char* what, GLenum target) {
    const GLenum status = glCheckFramebufferStatus(target);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        throw GlError(std::string(what) + ": framebuffer incomplete: " +
                      framebufferStatusName(status));
    }
}

bool GlCaps::hasExtension(std::string_view name) const {
    return std::find(extensions.begin(), extensions.end(), name) != extensions.end();
}

namespace {

std::string glString(GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? reinterpret_cast<const char*>(s) : "";
}

template <typename Fn>
Fn load(void* (*getProc)(const char*), const char* name) {
    return reinterpret_cast<Fn>(getProc(name));
}

// A 1x1 float colour attachment that is complete and reads back as GL_FLOAT: that is what
// FloatTarget needs, so that is what is probed. Leaves the bindings as they were. Returns ""
// when it works, else why not.
std::string probeFloatTarget(GLenum internalFormat) {
    GLint oldFbo = 0, oldTexture = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &oldFbo);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &oldTexture);
    GLuint tex = 0, fbo = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internalFormat), 1, 1, 0, GL_RGBA, GL_FLOAT,
                 nullptr);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
    std::string failure;
    GLenum error = glGetError();
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (error != GL_NO_ERROR) {
        failure = std::string("float texture: ") + glErrorName(error);
    } else if (status != GL_FRAMEBUFFER_COMPLETE) {
        failure = std::string("float framebuffer: ") + framebufferStatusName(status);
    } else {
        glClearColor(0.5f, 0.25f, 0.125f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        float px[4] = {0, 0, 0, 0};
        glReadPixels(0, 0, 1, 1, GL_RGBA, GL_FLOAT, px);
        error = glGetError();
        if (error != GL_NO_ERROR) {
            failure = std::string("glReadPixels(GL_FLOAT): ") + glErrorName(error);
        } else if (px[0] != 0.5f || px[1] != 0.25f || px[2] != 0.125f) {
            failure = "float clear read back wrong values";
        }
    }
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(oldFbo));
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(oldTexture));
    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(1, &tex);
    while (glGetError() != GL_NO_ERROR) {
    }  // the probe's own failures are its answer, not the caller's errors
    return failure;
}

}  // namespace

namespace {

// GL_MAX_* limits, maxVertexUniformVectors capped by the override.
void detectLimits(GlCaps& c, const CapsOverrides& overrides) {
    c.driverMaxVertexUniformVectors = glInt(GL_MAX_VERTEX_UNIFORM_VECTORS);
    c.maxVertexUniformVectors = c.driverMaxVertexUniformVectors;
    if (overrides.maxVertexUniformVectors > 0) {
        c.maxVertexUniformVectors =
            std::min(c.maxVertexUniformVectors, overrides.maxVertexUniformVectors);
    }
    c.maxVertexAttribs = glInt(GL_MAX_VERTEX_ATTRIBS);
    c.maxVaryingVectors = glInt(GL_MAX_VARYING_VECTORS);
    c.maxTextureSize = glInt(GL_MAX_TEXTURE_SIZE);
    c.maxRenderbufferSize = glInt(GL_MAX_RENDERBUFFER_SIZE);
}

// ES 3 core, else EXT, else ANGLE: the first whose version or extension says so and whose three
// entry points all load (gl_caps.hpp, "Rules of detection").
void detectInstancing(GlCaps& c, void* (*getProc)(const char*), const CapsOverrides& overrides) {
    if (overrides.disableInstancing) {
        c.instancingSource = "disabled by CapsOverrides";
        return;
    }
    struct Variant {
        bool available;
        const char* source;
        const char* suffix;
    };
    const Variant variants[] = {
        {c.es3, "ES 3 core", ""},
        {c.hasExtension("GL_EXT_instanced_arrays"), "GL_EXT_instanced_arrays", "EXT"},
        {c.hasExtension("GL_ANGLE_instanced_arrays"), "GL_ANGLE_instanced_arrays", "ANGLE"},
    };
    c.instancingSource = "none";
    for (const Variant& v : variants) {
        if (!v.available) continue;
        const std::string s = v.suffix;
        auto divisor = load<GlVertexAttribDivisorFn>(getProc, ("glVertexAttribDivisor" + s).c_str());
        auto arrays = load<GlDrawArraysInstancedFn>(getProc, ("glDrawArraysInstanced" + s).c_str());
        auto elements = load<GlDrawElementsInstancedFn>(getProc, ("glDrawElementsInstanced" + s).c_str());
        if (divisor && arrays && elements) {
            c.instancing = true;
            c.instancingSource = v.source;
            c.vertexAttribDivisor = divisor;
            c.drawArraysInstanced = arrays;
            c.drawElementsInstanced = elements;
            return;
        }
    }
}

void detectMsaa(GlCaps& c, void* (*getProc)(const char*), const CapsOverrides& overrides) {
    if (!c.es3 || overrides.disableMsaa) return;
    c.renderbufferStorageMultisample =
        load<GlRenderbufferStorageMultisampleFn>(getProc, "glRenderbufferStorageMultisample");
    c.blitFramebuffer = load<GlBlitFramebufferFn>(getProc, "glBlitFramebuffer");
    c.maxSamples = glInt(GL_MAX_SAMPLES);
    c.msaa = c.renderbufferStorageMultisample && c.blitFramebuffer && c.maxSamples > 1;
    if (!c.msaa) {
        c.renderbufferStorageMultisample = nullptr;
        c.blitFramebuffer = nullptr;
        c.maxSamples = 0;
    }
}

// The format the version and extensions offer, then probed (probeFloatTarget).
void detectFloatTarget(GlCaps& c) {
    if (c.es3 && c.hasExtension("GL_EXT_color_buffer_float")) {
        c.floatInternalFormat = GL_RGBA32F;
        c.floatRenderTargetSource = "ES 3 + GL_EXT_color_buffer_float (RGBA32F)";
    } else if (!c.es3 && c.hasExtension("GL_OES_texture_float")) {
        c.floatInternalFormat = GL_RGBA;
        c.floatRenderTargetSource = "GL_OES_texture_float (RGBA/FLOAT)";
    } else {
        c.floatRenderTargetSource = c.es3 ? "no GL_EXT_color_buffer_float" : "no GL_OES_texture_float";
    }
    if (c.floatInternalFormat != 0) {
        const std::string failure = probeFloatTarget(c.floatInternalFormat);
        c.floatRenderTarget = failure.empty();
        if (!failure.empty()) c.floatRenderTargetSource += ": " + failure;
    }
    if (!c.floatRenderTarget) c.floatInternalFormat = 0;
}

}  // namespace

GlCaps detectCaps(void* (*getProc)(const char*), const CapsOverrides& overrides) {
    if (!getProc) throw GlError("detectCaps: no getProc function");
    GlCaps c;
    c.version = glString(GL_VERSION);
    if (c.version.empty()) throw GlError("detectCaps: glGetString(GL_VERSION) failed: no current context?");
    checkGl("detectCaps: errors pending before detection");
    c.renderer = glString(GL_RENDERER);
    c.vendor = glString(GL_VENDOR);
    c.software = isSoftwareRenderer(c.renderer);
    c.shadingLanguageVersion = glString(GL_SHADING_LANGUAGE_VERSION);
    c.es3 = c.version.rfind("OpenGL ES 3", 0) == 0;
    c.overrides = overrides;
    std::istringstream ext(glString(GL_EXTENSIONS));
    for (std::string e; ext >> e;) c.extensions.push_back(e);

    detectLimits(c, overrides);
    detectInstancing(c, getProc, overrides);
    detectMsaa(c, getProc, overrides);
    c.elementIndexUint = c.es3 || c.hasExtension("GL_OES_element_index_uint");
    c.depth24 = c.es3 || c.hasExtension("GL_OES_depth24");
    detectFloatTarget(c);
    checkGl("detectCaps");
    return c;
}

bool isSoftwareRenderer(std::string_view renderer) {
    std::string r(renderer);
    for (char& ch : r) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    for (const char* name : {"llvmpipe", "softpipe", "swrast", "swiftshader", "software", "basic render"})
        if (r.find(name) != std::string::npos) return true;
    return false;
}

std::string describeCaps(const GlCaps& c) {
    std::ostringstream s;
    s << "GL_VERSION " << c.version << "\n"
      << "GL_RENDERER " << c.renderer << (c.software ? " (software)" : "") << "\n"
      << "GL_SHADING_LANGUAGE_VERSION " << c.shadingLanguageVersion << "\n"
      << "es3 " << c.es3 << ", " << c.extensions.size() << " extensions\n"
      << "maxVertexUniformVectors " << c.maxVertexUniformVectors << " (driver "
      << c.driverMaxVertexUniformVectors << ")\n"
      << "maxVertexAttribs " << c.maxVertexAttribs << ", maxVaryingVectors "
      << c.maxVaryingVectors << ", maxTextureSize " << c.maxTextureSize
      << ", maxRenderbufferSize " << c.maxRenderbufferSize << "\n"
      << "instancing " << c.instancing << " (" << c.instancingSource << ")\n"
      << "msaa " << c.msaa << ", maxSamples " << c.maxSamples
      << (c.overrides.disableMsaa ? " (disabled by CapsOverrides)" : "") << "\n"
      << "elementIndexUint " << c.elementIndexUint << ", depth24 " << c.depth24 << "\n"
      << "floatRenderTarget " << c.floatRenderTarget << " (" << c.floatRenderTargetSource
      << ")\n";
    return s.str();
}

}  // namespace stripview
