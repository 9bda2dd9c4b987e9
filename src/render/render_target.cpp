#include "render/render_target.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace stripview {

namespace {

// A blit is clipped by the scissor: a resolve covers the whole target whatever the caller left
// on, and puts the caller's scissor test back.
struct ScissorOff {
    const GLboolean was = glIsEnabled(GL_SCISSOR_TEST);
    ScissorOff() { glDisable(GL_SCISSOR_TEST); }
    ~ScissorOff() {
        if (was) glEnable(GL_SCISSOR_TEST);
    }
    ScissorOff(const ScissorOff&) = delete;
    ScissorOff& operator=(const ScissorOff&) = delete;
};

void checkSize(const GlCaps& caps, int width, int height, const char* what) {
    const int limit = std::min(caps.maxTextureSize, caps.maxRenderbufferSize);
    if (width <= 0 || height <= 0 || width > limit || height > limit) {
        throw GlError(std::string(what) + ": size " + std::to_string(width) + "x" +
                      std::to_string(height) + " outside 1.." + std::to_string(limit));
    }
}

Renderbuffer depthRenderbuffer(const GlCaps& caps, int width, int height, int msaaSamples) {
    Renderbuffer rb = Renderbuffer::create();
    rb.bind();
    if (msaaSamples > 0) {
        caps.renderbufferStorageMultisample(GL_RENDERBUFFER, msaaSamples, GL_DEPTH_COMPONENT24,
                                            width, height);
    } else {
        glRenderbufferStorage(GL_RENDERBUFFER,
                              caps.depth24 ? GL_DEPTH_COMPONENT24 : GL_DEPTH_COMPONENT16, width,
                              height);
    }
    return rb;
}

Texture makeColorTexture(GLint internalFormat, GLenum type, int width, int height) {
    Texture t = Texture::create();
    t.bind();
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexImage2D(GL_TEXTURE_2D, 0, internalFormat, width, height, 0, GL_RGBA, type, nullptr);
    glBindTexture(GL_TEXTURE_2D, 0);
    return t;
}

}  // namespace

RenderTarget::RenderTarget(const GlCaps& caps, int width, int height, int samples)
    : width_(width), height_(height) {
    checkSize(caps, width, height, "RenderTarget");
    if (samples > 1 && caps.msaa) {
        msaaSamples_ = std::min(samples, caps.maxSamples);
        blit_ = caps.blitFramebuffer;
    } else if (samples > 1) {
        const int limit = std::min(caps.maxTextureSize, caps.maxRenderbufferSize);
        supersample_ = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(samples))));
        while (supersample_ > 1 && std::max(width, height) * supersample_ > limit) --supersample_;
    }
    const int dw = drawWidth(), dh = drawHeight();

    drawFbo_ = Framebuffer::create();
    drawFbo_.bind();
    if (msaaSamples_ > 0) {
        colorMsaa_ = Renderbuffer::create();
        colorMsaa_.bind();
        caps.renderbufferStorageMultisample(GL_RENDERBUFFER, msaaSamples_, GL_RGBA8, dw, dh);
        GLint actual = 0;  // the driver may round the count up
        glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &actual);
        if (actual > 0) msaaSamples_ = actual;
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                  colorMsaa_.id());
    } else {
        colorTexture_ = makeColorTexture(GL_RGBA, GL_UNSIGNED_BYTE, dw, dh);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D,
                               colorTexture_.id(), 0);
    }
    depth_ = depthRenderbuffer(caps, dw, dh, msaaSamples_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.id());
    checkGl("RenderTarget: create draw framebuffer");
    checkFramebufferComplete("RenderTarget draw framebuffer");

    if (msaaSamples_ > 0) {
        // Resolving a multisampled buffer needs identical formats (ES 3.0 glBlitFramebuffer),
        // hence an RGBA8 renderbuffer rather than an unsized RGBA texture.
        resolveFbo_ = Framebuffer::create();
        resolveFbo_.bind();
        resolveColor_ = Renderbuffer::create();
        resolveColor_.bind();
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                  resolveColor_.id());
        checkGl("RenderTarget: create resolve framebuffer");
        checkFramebufferComplete("RenderTarget resolve framebuffer");
    }
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    drawFbo_.bind();
}

void RenderTarget::bind() {
    drawFbo_.bind();
    glViewport(0, 0, drawWidth(), drawHeight());
}

void RenderTarget::blitColor(GLuint from, GLuint to) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, from);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to);
    blit_(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void RenderTarget::resolveInto(GLuint framebuffer) {
    if (msaaSamples_ <= 0) throw GlError("RenderTarget::resolveInto: not a multisampled target");
    {
        const ScissorOff whole;
        blitColor(drawFbo_.id(), resolveFbo_.id());
        blitColor(resolveFbo_.id(), framebuffer);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    debugCheckGl("RenderTarget::resolveInto (glBlitFramebuffer)");
}

Image RenderTarget::readPixels() {
    const int rw = msaaSamples_ > 0 ? width_ : drawWidth();
    const int rh = msaaSamples_ > 0 ? height_ : drawHeight();
    if (msaaSamples_ > 0) {
        {
            const ScissorOff whole;
            blitColor(drawFbo_.id(), resolveFbo_.id());
        }
        checkGl("RenderTarget::readPixels: resolve (glBlitFramebuffer)");
        resolveFbo_.bind();
    } else {
        drawFbo_.bind();
    }
    std::vector<uint8_t> raw(static_cast<size_t>(rw) * static_cast<size_t>(rh) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);  // rows of RGBA8 are always 4-aligned
    glReadPixels(0, 0, rw, rh, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
    drawFbo_.bind();
    checkGl("RenderTarget::readPixels: glReadPixels");

    // GL rows are bottom-up; Image rows top-down. Each output pixel averages a k x k block.
    const int k = msaaSamples_ > 0 ? 1 : supersample_;
    const unsigned n = static_cast<unsigned>(k * k);
    Image img = makeImage(width_, height_);
    for (int y = 0; y < height_; ++y) {
        for (int x = 0; x < width_; ++x) {
            unsigned sum[4] = {0, 0, 0, 0};
            for (int sy = 0; sy < k; ++sy) {
                const size_t row = static_cast<size_t>(y * k + sy);
                for (int sx = 0; sx < k; ++sx) {
                    const uint8_t* p = &raw[(row * static_cast<size_t>(rw) +
                                             static_cast<size_t>(x * k + sx)) * 4];
                    for (int c = 0; c < 4; ++c) sum[c] += p[c];
                }
            }
            uint8_t* out = pixelAt(img, x, height_ - 1 - y);
            for (int c = 0; c < 4; ++c) out[c] = static_cast<uint8_t>((sum[c] + n / 2) / n);
        }
    }
    return img;
}

FloatTarget::FloatTarget(const GlCaps& caps, int width, int height)
    : width_(width), height_(height) {
    if (!caps.floatRenderTarget) {
        throw GlError("float render targets unsupported (" + caps.version +
                      "; needs ES 3 + GL_EXT_color_buffer_float or ES 2 + GL_OES_texture_float)");
    }
    checkSize(caps, width, height, "FloatTarget");
    fbo_ = Framebuffer::create();
    fbo_.bind();
    color_ = makeColorTexture(static_cast<GLint>(caps.floatInternalFormat), GL_FLOAT, width, height);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_.id(), 0);
    depth_ = depthRenderbuffer(caps, width, height, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.id());
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    checkGl("FloatTarget: create framebuffer");
    checkFramebufferComplete("FloatTarget framebuffer");
}

void FloatTarget::bind() {
    fbo_.bind();
    glViewport(0, 0, width_, height_);
}

std::vector<float> FloatTarget::readFloats() {
    fbo_.bind();
    const size_t row = static_cast<size_t>(width_) * 4;
    std::vector<float> raw(row * static_cast<size_t>(height_));
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, raw.data());
    checkGl("FloatTarget::readFloats: glReadPixels(GL_FLOAT)");
    std::vector<float> out(raw.size());
    for (int y = 0; y < height_; ++y) {
        std::memcpy(&out[static_cast<size_t>(height_ - 1 - y) * row],
                    &raw[static_cast<size_t>(y) * row], row * sizeof(float));
    }
    return out;
}

}  // namespace stripview

namespace stripview {

Image readFramebuffer(GLuint framebuffer, int width, int height) {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    Image img;
    img.width = width;
    img.height = height;
    std::vector<uint8_t> raw(size_t(width) * height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
    checkGl("readFramebuffer: glReadPixels");
    img.rgba.resize(raw.size());
    const size_t row = size_t(width) * 4;
    for (int y = 0; y < height; ++y)  // GL rows are bottom-up, Image rows top-down
        std::memcpy(&img.rgba[size_t(height - 1 - y) * row], &raw[size_t(y) * row], row);
    return img;
}

}  // namespace stripview
