#include "render/gl_state.hpp"

#include <algorithm>

namespace stripview {

namespace {

void setEnabled(GLenum capability, GLboolean on) {
    if (on) glEnable(capability);
    else glDisable(capability);
}

GlState::Attribute readAttribute(GLuint index, GlVertexAttribDivisorFn divisor) {
    GlState::Attribute a;
    glGetVertexAttribiv(index, GL_VERTEX_ATTRIB_ARRAY_ENABLED, &a.enabled);
    glGetVertexAttribiv(index, GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING, &a.buffer);
    glGetVertexAttribiv(index, GL_VERTEX_ATTRIB_ARRAY_SIZE, &a.size);
    glGetVertexAttribiv(index, GL_VERTEX_ATTRIB_ARRAY_TYPE, &a.type);
    glGetVertexAttribiv(index, GL_VERTEX_ATTRIB_ARRAY_NORMALIZED, &a.normalized);
    glGetVertexAttribiv(index, GL_VERTEX_ATTRIB_ARRAY_STRIDE, &a.stride);
    glGetVertexAttribPointerv(index, GL_VERTEX_ATTRIB_ARRAY_POINTER, &a.pointer);
    // ES 3 core, EXT_ and ANGLE_instanced_arrays all answer this query (same enum value).
    if (divisor) glGetVertexAttribiv(index, GL_VERTEX_ATTRIB_ARRAY_DIVISOR, &a.divisor);
    return a;
}

void writeAttribute(GLuint index, const GlState::Attribute& a, GlVertexAttribDivisorFn divisor) {
    // Buffer 0 with a pointer: a client-side array (ES 2); WebGL accepts buffer 0 only with
    // offset 0, which is what an untouched attribute has.
    glBindBuffer(GL_ARRAY_BUFFER, GLuint(a.buffer));
    glVertexAttribPointer(index, a.size, GLenum(a.type), GLboolean(a.normalized), a.stride, a.pointer);
    if (a.enabled) glEnableVertexAttribArray(index);
    else glDisableVertexAttribArray(index);
    if (divisor) divisor(index, GLuint(a.divisor));
}

}  // namespace

GlBufferBackup::GlBufferBackup()
    : arrayBuffer_(glInt(GL_ARRAY_BUFFER_BINDING)), elementBuffer_(glInt(GL_ELEMENT_ARRAY_BUFFER_BINDING)) {}

GlBufferBackup::~GlBufferBackup() {
    glBindBuffer(GL_ARRAY_BUFFER, GLuint(arrayBuffer_));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, GLuint(elementBuffer_));
}

GlState GlState::read(int attributes, GlVertexAttribDivisorFn divisor) {
    GlState s;
    s.attributes = std::clamp(attributes, 0, kMaxAttributes);
    s.arrayBuffer = glInt(GL_ARRAY_BUFFER_BINDING);
    s.elementBuffer = glInt(GL_ELEMENT_ARRAY_BUFFER_BINDING);
    s.program = glInt(GL_CURRENT_PROGRAM);
    s.blend = glIsEnabled(GL_BLEND);
    s.blendSrcRgb = glInt(GL_BLEND_SRC_RGB);
    s.blendDstRgb = glInt(GL_BLEND_DST_RGB);
    s.blendSrcAlpha = glInt(GL_BLEND_SRC_ALPHA);
    s.blendDstAlpha = glInt(GL_BLEND_DST_ALPHA);
    s.depthTest = glIsEnabled(GL_DEPTH_TEST);
    s.depthFunc = glInt(GL_DEPTH_FUNC);
    glGetBooleanv(GL_DEPTH_WRITEMASK, &s.depthMask);
    s.cull = glIsEnabled(GL_CULL_FACE);
    s.cullFace = glInt(GL_CULL_FACE_MODE);
    s.frontFace = glInt(GL_FRONT_FACE);
    s.polygonOffset = glIsEnabled(GL_POLYGON_OFFSET_FILL);
    glGetFloatv(GL_POLYGON_OFFSET_FACTOR, &s.offsetFactor);
    glGetFloatv(GL_POLYGON_OFFSET_UNITS, &s.offsetUnits);
    s.activeTexture = glInt(GL_ACTIVE_TEXTURE);
    if (s.activeTexture != GL_TEXTURE0) glActiveTexture(GL_TEXTURE0);
    s.texture0 = glInt(GL_TEXTURE_BINDING_2D);
    if (s.activeTexture != GL_TEXTURE0) glActiveTexture(GLenum(s.activeTexture));
    for (int i = 0; i < s.attributes; ++i) s.attribute[size_t(i)] = readAttribute(GLuint(i), divisor);
    return s;
}

void GlState::write(GlVertexAttribDivisorFn divisor) const {
    glUseProgram(GLuint(program));
    setEnabled(GL_BLEND, blend);
    glBlendFuncSeparate(GLenum(blendSrcRgb), GLenum(blendDstRgb), GLenum(blendSrcAlpha), GLenum(blendDstAlpha));
    setEnabled(GL_DEPTH_TEST, depthTest);
    glDepthFunc(GLenum(depthFunc));
    glDepthMask(depthMask);
    setEnabled(GL_CULL_FACE, cull);
    glCullFace(GLenum(cullFace));
    glFrontFace(GLenum(frontFace));
    setEnabled(GL_POLYGON_OFFSET_FILL, polygonOffset);
    glPolygonOffset(offsetFactor, offsetUnits);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, GLuint(texture0));
    glActiveTexture(GLenum(activeTexture));
    for (int i = 0; i < attributes; ++i) writeAttribute(GLuint(i), attribute[size_t(i)], divisor);
    glBindBuffer(GL_ARRAY_BUFFER, GLuint(arrayBuffer));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, GLuint(elementBuffer));
}

GlState GlStateCache::state(int attributes, GlVertexAttribDivisorFn divisor) {
    if (!owned_) return GlState::read(attributes, divisor);
    if (!rest_ || rest_->attributes < std::clamp(attributes, 0, GlState::kMaxAttributes))
        rest_ = GlState::read(attributes, divisor);
    GlState s = *rest_;
    s.attributes = std::min(s.attributes, std::clamp(attributes, 0, GlState::kMaxAttributes));
    return s;
}

GlStateBackup::GlStateBackup(int attributes, GlVertexAttribDivisorFn divisor)
    : divisor_(divisor), saved_(GlState::read(attributes, divisor)) {}

GlStateBackup::GlStateBackup(GlStateCache& cache, int attributes, GlVertexAttribDivisorFn divisor)
    : divisor_(divisor), saved_(cache.state(attributes, divisor)) {}

GlStateBackup::~GlStateBackup() { saved_.write(divisor_); }

}  // namespace stripview
