#include "web/render/gl_objects.h"

#include <optional>

#include <glm/gtc/type_ptr.hpp>

#include "core/common/error.h"
#include "web/render/shader_library.h"

namespace bcs::web {

void delete_buffer(GLuint id) { glDeleteBuffers(1, &id); }
void delete_vertex_array(GLuint id) { glDeleteVertexArrays(1, &id); }
void delete_texture(GLuint id) { glDeleteTextures(1, &id); }
void delete_framebuffer(GLuint id) { glDeleteFramebuffers(1, &id); }

GlBuffer make_buffer() {
  GLuint id = 0;
  glGenBuffers(1, &id);
  return GlBuffer(id);
}

GlVertexArray make_vertex_array() {
  GLuint id = 0;
  glGenVertexArrays(1, &id);
  return GlVertexArray(id);
}

GlTexture make_texture_2d(GLenum internal_format, GLenum format, GLenum type, int width, int height) {
  GLuint id = 0;
  glGenTextures(1, &id);
  glBindTexture(GL_TEXTURE_2D, id);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal_format), width, height, 0, format, type, nullptr);
  glBindTexture(GL_TEXTURE_2D, 0);
  return GlTexture(id);
}

GlFramebuffer make_framebuffer(const std::vector<GLuint>& colour_textures, GLuint depth_texture) {
  GLuint id = 0;
  glGenFramebuffers(1, &id);
  GlFramebuffer fb(id);
  glBindFramebuffer(GL_FRAMEBUFFER, id);
  std::vector<GLenum> draw_buffers;
  for (size_t i = 0; i < colour_textures.size(); ++i) {
    const GLenum attachment = GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i);
    glFramebufferTexture2D(GL_FRAMEBUFFER, attachment, GL_TEXTURE_2D, colour_textures[i], 0);
    draw_buffers.push_back(attachment);
  }
  if (depth_texture)
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_texture, 0);
  glDrawBuffers(static_cast<GLsizei>(draw_buffers.size()), draw_buffers.data());
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw Error("this browser cannot render to an offscreen target of this kind (framebuffer status " +
                std::to_string(status) + ")");
  return fb;
}

void draw_fullscreen_triangle() {
  static GlVertexArray empty = make_vertex_array();  // WebGL2 draws need a bound VAO
  glBindVertexArray(empty.id());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
}

namespace {
// The driver's log when `status` (GL_COMPILE_STATUS of a shader, GL_LINK_STATUS of a program)
// of `id` is not set, else nullopt. Shaders and programs have the same query shapes.
std::optional<std::string> failure_log(GLuint id, GLenum status, decltype(&glGetShaderiv) get,
                                       decltype(&glGetShaderInfoLog) get_log) {
  GLint ok = 0;
  get(id, status, &ok);
  if (ok) return std::nullopt;
  char log[2048] = {0};
  get_log(id, sizeof log, nullptr, log);
  return std::string(log);
}

GLuint compile(GLenum kind, const std::string& file, const std::string& source) {
  const GLuint s = glCreateShader(kind);
  const char* src = source.c_str();
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  if (const auto log = failure_log(s, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog)) {
    glDeleteShader(s);
    throw InternalError("shader " + file + " does not compile: " + *log);
  }
  return s;
}
}  // namespace

GlProgram::GlProgram(const std::string& vertex_file, const std::string& fragment_file,
                     const std::vector<std::string>& defines) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex_file, shader_source(vertex_file, defines));
  GLuint fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, fragment_file, shader_source(fragment_file, defines));
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  id_ = glCreateProgram();
  glAttachShader(id_, vs);
  glAttachShader(id_, fs);
  glLinkProgram(id_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  if (const auto log = failure_log(id_, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog)) {
    glDeleteProgram(id_);
    id_ = 0;
    throw InternalError("shaders " + vertex_file + " + " + fragment_file + " do not link: " + *log);
  }
}

GlProgram::GlProgram(GlProgram&& o) noexcept : id_(std::exchange(o.id_, 0)), locations_(std::move(o.locations_)) {}

GlProgram& GlProgram::operator=(GlProgram&& o) noexcept {
  if (this != &o) {
    if (id_) glDeleteProgram(id_);
    id_ = std::exchange(o.id_, 0);
    locations_ = std::move(o.locations_);
  }
  return *this;
}

GlProgram::~GlProgram() {
  if (id_) glDeleteProgram(id_);
}

GLint GlProgram::location(const char* name) const {
  auto it = locations_.find(name);
  if (it == locations_.end()) it = locations_.emplace(name, glGetUniformLocation(id_, name)).first;
  return it->second;
}

void GlProgram::set(const char* n, int v) const { glUniform1i(location(n), v); }
void GlProgram::set(const char* n, float v) const { glUniform1f(location(n), v); }
void GlProgram::set(const char* n, const glm::vec2& v) const { glUniform2fv(location(n), 1, glm::value_ptr(v)); }
void GlProgram::set(const char* n, const glm::vec3& v) const { glUniform3fv(location(n), 1, glm::value_ptr(v)); }
void GlProgram::set(const char* n, const glm::vec4& v) const { glUniform4fv(location(n), 1, glm::value_ptr(v)); }
void GlProgram::set(const char* n, const glm::mat3& v) const {
  glUniformMatrix3fv(location(n), 1, GL_FALSE, glm::value_ptr(v));
}
void GlProgram::set(const char* n, const glm::mat4& v) const {
  glUniformMatrix4fv(location(n), 1, GL_FALSE, glm::value_ptr(v));
}

}  // namespace bcs::web
