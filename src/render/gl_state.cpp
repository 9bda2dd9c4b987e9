#include "render/gl_state.hpp"

#include <algorithm>

namespace stripview {

namespace {

void setEnabled(GLenum capability, GLboolean on) {
    if (on) glEnable(capability);
    else glDisable(capability);
}

}  // namespace

GlBufferBackup::GlBufferBackup()
    : arrayBuffer_(glInt(GL_ARRAY_BUFFER_BINDING)), elementBuffer_(glInt(GL_ELEMENT_ARRAY_BUFFER_BINDING)) {}

GlBufferBackup::~GlBufferBackup() {
    glBindBuffer(GL_ARRAY_BUFFER, GLuint(arrayBuffer_));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, GLuint(elementBuffer_));
}

GlStateBackup::GlStateBackup(int attributes, GlVertexAttribDivisorFn divisor)
    : attributes_(std::clamp(attributes, 0, kMaxAttributes)), divisor_(divisor) {
    program_ = glInt(GL_CURRENT_PROGRAM);
    blend_ = glIsEnabled(GL_BLEND);
    blendSrcRgb_ = glInt(GL_BLEND_SRC_RGB);
    blendDstRgb_ = glInt(GL_BLEND_DST_RGB);
    blendSrcAlpha_ = glInt(GL_BLEND_SRC_ALPHA);
    blendDstAlpha_ = glInt(GL_BLEND_DST_ALPHA);
    depthTest_ = glIsEnabled(GL_DEPTH_TEST);
    depthFunc_ = glInt(GL_DEPTH_FUNC);
    glGetBooleanv(GL_DEPTH_WRITEMASK, &depthMask_);
    cull_ = glIsEnabled(GL_CULL_FACE);
    cullFace_ = glInt(GL_CULL_FACE_MODE);
    frontFace_ = glInt(GL_FRONT_FACE);
    polygonOffset_ = glIsEnabled(GL_POLYGON_OFFSET_FILL);
    glGetFloatv(GL_POLYGON_OFFSET_FACTOR, &offsetFactor_);
    glGetFloatv(GL_POLYGON_OFFSET_UNITS, &offsetUnits_);
    activeTexture_ = glInt(GL_ACTIVE_TEXTURE);
    if (activeTexture_ != GL_TEXTURE0) glActiveTexture(GL_TEXTURE0);
    texture0_ = glInt(GL_TEXTURE_BINDING_2D);
    if (activeTexture_ != GL_TEXTURE0) glActiveTexture(GLenum(activeTexture_));
    saveAttributes();
}

GlStateBackup::~GlStateBackup() {
    glUseProgram(GLuint(program_));
    setEnabled(GL_BLEND, blend_);
    glBlendFuncSeparate(GLenum(blendSrcRgb_), GLenum(blendDstRgb_), GLenum(blendSrcAlpha_), GLenum(blendDstAlpha_));
    setEnabled(GL_DEPTH_TEST, depthTest_);
    glDepthFunc(GLenum(depthFunc_));
    glDepthMask(depthMask_);
    setEnabled(GL_CULL_FACE, cull_);
    glCullFace(GLenum(cullFace_));
    glFrontFace(GLenum(frontFace_));
    setEnabled(GL_POLYGON_OFFSET_FILL, polygonOffset_);
    glPolygonOffset(offsetFactor_, offsetUnits_);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, GLuint(texture0_));
    glActiveTexture(GLenum(activeTexture_));
    restoreAttributes();
}  // then buffers_ puts the buffer bindings back

void GlStateBackup::saveAttributes() {
    for (int i = 0; i < attributes_; ++i) {
        Attribute& a = saved_[size_t(i)];
        const GLuint index = GLuint(i);
        glGetVertexAttribiv(index, GL_VERTEX_ATTRIB_ARRAY_ENABLED, &a.enabled);
        glGetVertexAttribiv(index, GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING, &a.buffer);
        glGetVertexAttribiv(index, GL_VERTEX_ATTRIB_ARRAY_SIZE, &a.size);
        glGetVertexAttribiv(index, GL_VERTEX_ATTRIB_ARRAY_TYPE, &a.type);
        glGetVertexAttribiv(index, GL_VERTEX_ATTRIB_ARRAY_NORMALIZED, &a.normalized);
        glGetVertexAttribiv(index, GL_VERTEX_ATTRIB_ARRAY_STRIDE, &a.stride);
        glGetVertexAttribPointerv(index, GL_VERTEX_ATTRIB_ARRAY_POINTER, &a.pointer);
        // ES 3 core, EXT_ and ANGLE_instanced_arrays all answer this query (same enum value).
        if (divisor_) glGetVertexAttribiv(index, GL_VERTEX_ATTRIB_ARRAY_DIVISOR, &a.divisor);
    }
}

void GlStateBackup::restoreAttributes() const {
    for (int i = 0; i < attributes_; ++i) {
        const Attribute& a = saved_[size_t(i)];
        const GLuint index = GLuint(i);
        // Buffer 0 with a pointer: a client-side array (ES 2); WebGL accepts buffer 0 only with
        // offset 0, which is what an untouched attribute has.
        glBindBuffer(GL_ARRAY_BUFFER, GLuint(a.buffer));
        glVertexAttribPointer(index, a.size, GLenum(a.type), GLboolean(a.normalized), a.stride, a.pointer);
        if (a.enabled) glEnableVertexAttribArray(index);
        else glDisableVertexAttribArray(index);
        if (divisor_) divisor_(index, GLuint(a.divisor));
    }
}

}  // namespace stripview
