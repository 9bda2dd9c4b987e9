// Offscreen framebuffers to render into and read back: RGBA8 + depth, antialiased either way.
//
// How to use:
//   RenderTarget target(caps, 256, 256, /*samples*/ 4);
//   target.bind();                       // FBO + viewport (drawWidth x drawHeight)
//   glClear(...); draw...;
//   Image img = target.readPixels();     // 256 x 256, top-down rows
//   // or, on screen: presentTarget(target, overlay, windowFbo) (render/image_overlay.hpp)
//
// Antialiasing, chosen from the caps:
//   - caps.msaa (ES 3): a multisampled colour (GL_RGBA8) + depth (GL_DEPTH_COMPONENT24)
//     renderbuffer FBO with min(samples, caps.maxSamples) samples, resolved by
//     glBlitFramebuffer into a single-sample RGBA8 FBO at readPixels.
//   - otherwise (ES 2, WebGL 1, or CapsOverrides::disableMsaa): supersampling. The FBO is
//     k times larger in each direction, k = ceil(sqrt(samples)) (4 -> 2x2, 8 and 9 -> 3x3,
//     16 -> 4x4), lowered until k * size fits caps.maxTextureSize and maxRenderbufferSize;
//     readPixels averages each k x k block on the CPU (box filter, rounded to nearest).
//     Everything that is in pixels (viewport, scissor, line width, gl_FragCoord) is then in
//     draw pixels: use drawWidth()/drawHeight(), never width()/height(), for those.
//   - samples <= 1: one plain RGBA8 + depth FBO, no antialiasing.
// Colour is a GL_RGBA/UNSIGNED_BYTE texture on the non-MSAA paths (renderable on every ES 2
// and WebGL 1); depth is 24-bit where caps.depth24, else GL_DEPTH_COMPONENT16.
//
// FloatTarget is for tests that read exact shader outputs: one RGBA float colour attachment
// (caps.floatInternalFormat) + depth 16, no antialiasing, read with glReadPixels(GL_FLOAT).
// It throws GlError "float render targets unsupported" when caps.floatRenderTarget is false.
//
// Both are move-only (they own GL objects) and need the context current. Every failure
// (incomplete framebuffer: GlError naming the status; any GL error) throws GlError.
#pragma once

#include <vector>

#include "render/gl_caps.hpp"
#include "render/gl_objects.hpp"
#include "image/image.hpp"

namespace stripview {

class RenderTarget {
public:
    RenderTarget(const GlCaps& caps, int width, int height, int samples);

    // Binds the FBO to draw into (GL_FRAMEBUFFER) and sets the viewport to the draw size.
    void bind();
    // Resolves / downsamples, returns width() x height() RGBA8, top-down. Leaves this target's
    // draw FBO bound.
    Image readPixels();

    int width() const { return width_; }    // size of readPixels()
    int height() const { return height_; }
    int drawWidth() const { return width_ * supersample_; }  // size drawn into
    int drawHeight() const { return height_ * supersample_; }
    int msaaSamples() const { return msaaSamples_; }  // samples allocated, 0 without MSAA
    int supersample() const { return supersample_; }  // k, 1 without supersampling
    GLuint framebuffer() const { return drawFbo_.id(); }
    // Without MSAA: the colour texture (drawWidth() x drawHeight(), GL rows bottom-up), to draw
    // on screen (presentTarget); 0 with MSAA.
    GLuint colorTexture() const { return colorTexture_.id(); }
    // With MSAA: resolves into the colour buffer of `framebuffer`, width() x height() at its
    // origin (any single-sample RGBA framebuffer: two blits, the resolve needing identical
    // formats). Leaves `framebuffer` bound to GL_FRAMEBUFFER, the scissor test as it was.
    void resolveInto(GLuint framebuffer);

private:
    // The colour of `from` into `to`, width() x height() at the origin (the scissor clips it);
    // leaves READ/DRAW bound to them.
    void blitColor(GLuint from, GLuint to);
    int width_, height_;
    int msaaSamples_ = 0;
    int supersample_ = 1;
    GlBlitFramebufferFn blit_ = nullptr;
    Framebuffer drawFbo_;
    Texture colorTexture_;        // non-MSAA colour
    Renderbuffer colorMsaa_;      // MSAA colour
    Renderbuffer depth_;
    Framebuffer resolveFbo_;      // MSAA resolve target
    Renderbuffer resolveColor_;
};

class FloatTarget {
public:
    FloatTarget(const GlCaps& caps, int width, int height);

    void bind();  // FBO + viewport
    // width * height * 4 floats (RGBA), top-down rows like Image. Leaves the FBO bound.
    std::vector<float> readFloats();

    int width() const { return width_; }
    int height() const { return height_; }
    GLuint framebuffer() const { return fbo_.id(); }

private:
    int width_, height_;
    Framebuffer fbo_;
    Texture color_;
    Renderbuffer depth_;
};

// Reads the colour of `framebuffer` (0: a window's back buffer, before present), top-down.
Image readFramebuffer(GLuint framebuffer, int width, int height);

}  // namespace stripview
