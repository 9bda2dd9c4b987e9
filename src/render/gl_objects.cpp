#include "render/gl_objects.hpp"

#include <sstream>

namespace stripview {

namespace detail {
void deleteBuffer(GLuint id) { glDeleteBuffers(1, &id); }
void deleteTexture(GLuint id) { glDeleteTextures(1, &id); }
void deleteRenderbuffer(GLuint id) { glDeleteRenderbuffers(1, &id); }
void deleteFramebuffer(GLuint id) { glDeleteFramebuffers(1, &id); }
void deleteShader(GLuint id) { glDeleteShader(id); }
void deleteProgram(GLuint id) { glDeleteProgram(id); }
}  // namespace detail

namespace {
GLuint checkedName(GLuint id, const char* what) {
    if (id == 0) {
        checkGl(what);
        throw GlError(std::string(what) + " returned 0 (no current context?)");
    }
    return id;
}
}  // namespace

Buffer Buffer::create() {
    GLuint id = 0;
    glGenBuffers(1, &id);
    return Buffer(checkedName(id, "glGenBuffers"));
}
void Buffer::bind(GLenum target) const { glBindBuffer(target, id()); }
void Buffer::upload(GLenum target, const void* data, size_t bytes, GLenum usage) {
    glBindBuffer(target, id());
    glBufferData(target, static_cast<GLsizeiptr>(bytes), data, usage);
}

Texture Texture::create() {
    GLuint id = 0;
    glGenTextures(1, &id);
    return Texture(checkedName(id, "glGenTextures"));
}
void Texture::bind(GLenum target) const { glBindTexture(target, id()); }

Renderbuffer Renderbuffer::create() {
    GLuint id = 0;
    glGenRenderbuffers(1, &id);
    return Renderbuffer(checkedName(id, "glGenRenderbuffers"));
}
void Renderbuffer::bind() const { glBindRenderbuffer(GL_RENDERBUFFER, id()); }

Framebuffer Framebuffer::create() {
    GLuint id = 0;
    glGenFramebuffers(1, &id);
    return Framebuffer(checkedName(id, "glGenFramebuffers"));
}
void Framebuffer::bind(GLenum target) const { glBindFramebuffer(target, id()); }

std::string shaderInfoLog(GLuint shader) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    if (length <= 1) return "";
    std::string log(static_cast<size_t>(length), '\0');
    GLsizei written = 0;
    glGetShaderInfoLog(shader, length, &written, &log[0]);
    log.resize(static_cast<size_t>(written));
    return log;
}

std::string programInfoLog(GLuint program) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    if (length <= 1) return "";
    std::string log(static_cast<size_t>(length), '\0');
    GLsizei written = 0;
    glGetProgramInfoLog(program, length, &written, &log[0]);
    log.resize(static_cast<size_t>(written));
    return log;
}

std::string shaderStageName(GLenum stage) {
    if (stage == GL_VERTEX_SHADER) return "vertex";
    if (stage == GL_FRAGMENT_SHADER) return "fragment";
    std::ostringstream s;
    s << "stage 0x" << std::hex << stage;
    return s.str();
}

namespace {
ShaderSourceRewrite fragmentRewrite = nullptr;
}  // namespace

void setFragmentSourceRewrite(ShaderSourceRewrite rewrite) { fragmentRewrite = rewrite; }

Shader Shader::compile(GLenum stage, std::string_view source) {
    std::string rewritten;
    if (stage == GL_FRAGMENT_SHADER && fragmentRewrite) source = rewritten = fragmentRewrite(source);
    const std::string stageName = shaderStageName(stage);
    Shader shader(glCreateShader(stage));
    if (!shader) {
        checkGl(("glCreateShader(" + stageName + ")").c_str());
        throw GlError("glCreateShader(" + stageName + ") returned 0 (no current context?)");
    }
    const GLchar* text = source.data();
    const GLint length = static_cast<GLint>(source.size());
    glShaderSource(shader.id(), 1, &text, &length);
    glCompileShader(shader.id());
    GLint ok = GL_FALSE;
    glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        throw GlError(stageName + " shader compile failed:\n" + shaderInfoLog(shader.id()));
    }
    debugCheckGl(("compile " + stageName + " shader").c_str());
    return shader;
}

Program Program::link(std::string_view vertexSource, std::string_view fragmentSource,
                      const std::vector<AttributeBinding>& attributeBindings) {
    const Shader vs = Shader::compile(GL_VERTEX_SHADER, vertexSource);
    const Shader fs = Shader::compile(GL_FRAGMENT_SHADER, fragmentSource);
    Program program(glCreateProgram());
    if (!program) {
        checkGl("glCreateProgram");
        throw GlError("glCreateProgram returned 0 (no current context?)");
    }
    glAttachShader(program.id(), vs.id());
    glAttachShader(program.id(), fs.id());
    for (const AttributeBinding& b : attributeBindings) {
        glBindAttribLocation(program.id(), b.location, b.name.c_str());
    }
    debugCheckGl("glBindAttribLocation");
    glLinkProgram(program.id());
    GLint ok = GL_FALSE;
    glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        throw GlError("program link failed:\n" + programInfoLog(program.id()));
    }
    // The shaders are flagged for deletion with the program; detaching frees them now.
    glDetachShader(program.id(), vs.id());
    glDetachShader(program.id(), fs.id());
    debugCheckGl("link program");
    return program;
}

void Program::use() const { glUseProgram(id()); }

GLint Program::uniformLocation(const char* name) const {
    return glGetUniformLocation(id(), name);
}

GLint Program::attribLocation(const char* name) const { return glGetAttribLocation(id(), name); }

GLint Program::requireUniform(const char* name) const {
    const GLint loc = uniformLocation(name);
    if (loc < 0) throw GlError(std::string("uniform not active in program: ") + name);
    return loc;
}

}  // namespace stripview
