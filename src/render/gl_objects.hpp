// Move-only owners of GL object names; each deletes its name when destroyed.
//
// How to use (a context must be current while any of these live):
//   Buffer vbo = Buffer::create();
//   vbo.upload(GL_ARRAY_BUFFER, data, bytes, GL_STATIC_DRAW);        // binds it
//   Program p = Program::link(shaders::strip_vert, shaders::strip_frag,
//                             {{"a_position", 0}, {"a_normal", 1}});  // throws GlError
//   p.use();
//   glUniform4fv(p.requireUniform("u_plate"), n, data);
//
// A default-constructed object owns nothing (id() == 0); create() makes the GL name.
// Compile and link failures throw GlError with the stage and the driver's full info log.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "render/gl_caps.hpp"

namespace stripview {

// Shared move-only core: owns one name, deleted through `Delete` (a plain function).
template <void (*Delete)(GLuint)>
class GlName {
public:
    GlName() = default;
    explicit GlName(GLuint id) : id_(id) {}
    ~GlName() { reset(); }
    GlName(GlName&& o) noexcept : id_(o.id_) { o.id_ = 0; }
    GlName& operator=(GlName&& o) noexcept {
        if (this != &o) {
            reset();
            id_ = o.id_;
            o.id_ = 0;
        }
        return *this;
    }
    GlName(const GlName&) = delete;
    GlName& operator=(const GlName&) = delete;

    GLuint id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }
    void reset() {
        if (id_ != 0) Delete(id_);
        id_ = 0;
    }

private:
    GLuint id_ = 0;
};

namespace detail {
void deleteBuffer(GLuint id);
void deleteTexture(GLuint id);
void deleteRenderbuffer(GLuint id);
void deleteFramebuffer(GLuint id);
void deleteShader(GLuint id);
void deleteProgram(GLuint id);
}  // namespace detail

class Buffer : public GlName<detail::deleteBuffer> {
public:
    using GlName::GlName;
    static Buffer create();
    void bind(GLenum target) const;
    // glBindBuffer + glBufferData.
    void upload(GLenum target, const void* data, size_t bytes, GLenum usage);
};

class Texture : public GlName<detail::deleteTexture> {
public:
    using GlName::GlName;
    static Texture create();
    void bind(GLenum target = GL_TEXTURE_2D) const;
};

class Renderbuffer : public GlName<detail::deleteRenderbuffer> {
public:
    using GlName::GlName;
    static Renderbuffer create();
    void bind() const;  // GL_RENDERBUFFER
};

class Framebuffer : public GlName<detail::deleteFramebuffer> {
public:
    using GlName::GlName;
    static Framebuffer create();
    void bind(GLenum target = GL_FRAMEBUFFER) const;
};

// The info logs, empty when the driver has none.
std::string shaderInfoLog(GLuint shader);
std::string programInfoLog(GLuint program);

// "vertex", "fragment", or the enum in hex.
std::string shaderStageName(GLenum stage);

// Tests only: a rewrite of every fragment shader's source before it is compiled, or null (the
// default) for none. The GL tests compile the programs as a GLES2 GPU with no highp in the
// fragment stage would (tests/gl/test_precision.cpp). Set it with no compile in flight.
using ShaderSourceRewrite = std::string (*)(std::string_view source);
void setFragmentSourceRewrite(ShaderSourceRewrite rewrite);

class Shader : public GlName<detail::deleteShader> {
public:
    using GlName::GlName;
    // Throws GlError "<stage> shader compile failed:\n<info log>".
    static Shader compile(GLenum stage, std::string_view source);
};

struct AttributeBinding {
    std::string name;
    GLuint location;
};

class Program : public GlName<detail::deleteProgram> {
public:
    using GlName::GlName;
    // Compiles both stages, binds the attribute locations, links. Throws GlError naming the
    // stage ("vertex shader compile failed", "fragment ...", "program link failed") followed
    // by the full info log.
    static Program link(std::string_view vertexSource, std::string_view fragmentSource,
                        const std::vector<AttributeBinding>& attributeBindings = {});
    void use() const;
    GLint uniformLocation(const char* name) const;  // -1 when not active
    GLint attribLocation(const char* name) const;   // -1 when not active
    // As uniformLocation, but throws GlError naming the uniform when it is not active.
    GLint requireUniform(const char* name) const;
};

}  // namespace stripview
