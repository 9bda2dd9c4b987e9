#include "render/image_overlay.hpp"

#include "render/gl_pass.hpp"
#include "render/gl_state.hpp"

namespace stripview {

ImageOverlay::ImageOverlay(const GlCaps& caps, bool ownsContext)
    : divisor_(caps.vertexAttribDivisor), stateCache_(ownsContext) {
    program_ = Program::link(requireShader("overlay.vert"), requireShader("overlay.frag"), {{"a_corner", 0}});
    rect_ = program_.requireUniform("u_rect");
    color_ = program_.requireUniform("u_color");
    image_ = program_.requireUniform("u_image");
    const float corners[] = {0, 0, 1, 0, 0, 1, 1, 1};
    GlBufferBackup saved;
    corners_ = Buffer::create();
    corners_.upload(GL_ARRAY_BUFFER, corners, sizeof corners, GL_STATIC_DRAW);
}

void ImageOverlay::setImage(const Image& image) {
    GlStateBackup saved(stateCache_, 1, divisor_);  // texture unit 0's binding
    glActiveTexture(GL_TEXTURE0);
    if (!texture_) texture_ = Texture::create();
    texture_.bind();
    // NEAREST and CLAMP: a picture of any size (WebGL 1 has no mipmaps or repeat for NPOT).
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    width_ = image.width;
    height_ = image.height;
}

void ImageOverlay::quad(const OverlayRect& r, int vw, int vh, const glm::vec4& color) const {
    // Rows top-down: pixel y from the top is clip y from +1.
    const float x0 = 2.0f * float(r.x) / float(vw) - 1, x1 = 2.0f * float(r.x + r.width) / float(vw) - 1;
    const float y1 = 1 - 2.0f * float(r.y) / float(vh), y0 = 1 - 2.0f * float(r.y + r.height) / float(vh);
    glUniform4f(rect_, x0, y0, x1, y1);
    glUniform4f(color_, color.r, color.g, color.b, color.a);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

void ImageOverlay::bindQuad() const {
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glDisable(GL_POLYGON_OFFSET_FILL);
    program_.use();
    glActiveTexture(GL_TEXTURE0);
    glUniform1i(image_, 0);
    corners_.bind(GL_ARRAY_BUFFER);
    setAttribute(0, 2, 2 * sizeof(float), 0);
    if (divisor_) divisor_(0, 0);
}

void ImageOverlay::drawTexture(GLuint texture, GLint filter) {
    GlStateBackup saved(stateCache_, 1, divisor_);  // with the buffer bindings
    bindQuad();
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    // Rows bottom-up: the unit square flipped (y0 above y1) shows texture row 0 at the bottom.
    glUniform4f(rect_, -1, 1, 1, -1);
    glUniform4f(color_, 0, 0, 0, 0);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

void presentTarget(RenderTarget& target, ImageOverlay& overlay, GLuint framebuffer) {
    if (target.msaaSamples() > 0) {
        target.resolveInto(framebuffer);
    } else {
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
        glViewport(0, 0, target.width(), target.height());
        const GLboolean scissor = glIsEnabled(GL_SCISSOR_TEST);
        glDisable(GL_SCISSOR_TEST);
        overlay.drawTexture(target.colorTexture(), target.supersample() > 1 ? GL_LINEAR : GL_NEAREST);
        if (scissor) glEnable(GL_SCISSOR_TEST);
        debugCheckGl("presentTarget: the downsampling quad");
    }
    glViewport(0, 0, target.width(), target.height());
}

void ImageOverlay::draw(const OverlayRect& where, int vw, int vh, const std::vector<OverlayMark>& marks,
                        OverlayBlend blend) {
    if (!hasImage() || vw <= 0 || vh <= 0) return;
    GlStateBackup saved(stateCache_, 1, divisor_);  // with the buffer bindings
    bindQuad();
    if (blend == OverlayBlend::Premultiplied) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    }
    glBindTexture(GL_TEXTURE_2D, texture_.id());
    quad(where, vw, vh, {0, 0, 0, 0});
    for (const OverlayMark& m : marks) quad(m.rect, vw, vh, m.color);
}

}  // namespace stripview
