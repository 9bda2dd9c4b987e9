// A picture drawn flat over what is in the framebuffer (the native viewer's chain map
// overlay, viewer/map_overlay.hpp), pixel for pixel, with thin marker lines on it.
//
// How to use (a context current; the framebuffer and viewport the caller's):
//   ImageOverlay overlay(caps);
//   overlay.setImage(picture);                         // uploads when given a new picture
//   overlay.draw({8, 8, picture.width, picture.height}, viewportWidth, viewportHeight,
//                {{x, y, 2, h, {1, 0, 1, 1}}});        // the picture, then the marks over it
//
// presentTarget(target, overlay, framebuffer) puts an antialiased RenderTarget on screen: the
// viewer's own antialiasing of a surface without samples (viewer/viewer.hpp).
//
// A good guest: depth test, blend, culling, program, texture unit 0's binding, the active
// texture and attribute 0 are as they were afterwards (GlStateBackup). Its texture upload
// assumes the GL default unpack alignment (4; RGBA rows are 4-aligned anyway).
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "render/gl_caps.hpp"
#include "render/gl_objects.hpp"
#include "render/gl_state.hpp"
#include "image/image.hpp"
#include "render/render_target.hpp"

namespace stripview {

// Pixels from the viewport's top left, x right, y down.
struct OverlayRect {
    int x = 0, y = 0, width = 0, height = 0;
};

// How a picture lands on the framebuffer: in place of what is there, or blended over it as a
// premultiplied-alpha picture (out = picture + framebuffer * (1 - alpha): a legend's pieces).
enum class OverlayBlend { Replace, Premultiplied };

struct OverlayMark {
    OverlayRect rect;
    glm::vec4 color{1, 0, 1, 1};
};

class ImageOverlay {
public:
    // ownsContext: as RendererOptions::ownsContext.
    explicit ImageOverlay(const GlCaps& caps, bool ownsContext = false);
    void setImage(const Image& image);
    bool hasImage() const { return width_ > 0; }
    void draw(const OverlayRect& where, int viewportWidth, int viewportHeight, const std::vector<OverlayMark>& marks = {},
              OverlayBlend blend = OverlayBlend::Replace);
    // `texture` (GL rows bottom-up, as an FBO draws them) over the whole viewport of the bound
    // framebuffer, sampled with `filter` (GL_NEAREST, GL_LINEAR); its filter is left so.
    void drawTexture(GLuint texture, GLint filter);

private:
    void bindQuad() const;
    void quad(const OverlayRect& r, int vw, int vh, const glm::vec4& color) const;

    GlVertexAttribDivisorFn divisor_;
    GlStateCache stateCache_;
    Program program_;
    Buffer corners_;
    Texture texture_;
    GLint rect_ = -1, color_ = -1, image_ = -1;
    int width_ = 0, height_ = 0;
};

// The colour of `target` into `framebuffer` (target.width() x target.height(), from its
// origin; the viewport is set to that), resolved (MSAA: RenderTarget::resolveInto) or
// downsampled: a 2x2 supersampled target by one bilinear tap at each 2x2 block's centre,
// which is the block's mean, as readPixels' box filter makes it (up to the rounding of the
// filter's weights). Other supersampling factors are bilinear approximations; the viewer uses
// 4 samples (k = 2). Leaves `framebuffer` bound; the rest as ImageOverlay::draw.
void presentTarget(RenderTarget& target, ImageOverlay& overlay, GLuint framebuffer);

}  // namespace stripview
