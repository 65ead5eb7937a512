#pragma once
// Small owning wrappers for WebGL2 objects (move-only, deleted with their owner) and the
// shader program builder. Every call needs a current WebGL2 context (web/platform/gl_context.h).
#include <GLES3/gl3.h>

#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

namespace bcs::web {

template <void (*Delete)(GLuint)>
class GlHandle {
 public:
  GlHandle() = default;
  explicit GlHandle(GLuint id) : id_(id) {}
  GlHandle(GlHandle&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
  GlHandle& operator=(GlHandle&& o) noexcept {
    if (this != &o) { reset(); id_ = std::exchange(o.id_, 0); }
    return *this;
  }
  GlHandle(const GlHandle&) = delete;
  GlHandle& operator=(const GlHandle&) = delete;
  ~GlHandle() { reset(); }
  GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }
  void reset() { if (id_) Delete(id_); id_ = 0; }

 private:
  GLuint id_ = 0;
};

void delete_buffer(GLuint id);
void delete_vertex_array(GLuint id);
void delete_texture(GLuint id);
void delete_framebuffer(GLuint id);
using GlBuffer = GlHandle<delete_buffer>;
using GlVertexArray = GlHandle<delete_vertex_array>;
using GlTexture = GlHandle<delete_texture>;
using GlFramebuffer = GlHandle<delete_framebuffer>;

GlBuffer make_buffer();
GlVertexArray make_vertex_array();
// A 2D texture of the given sized format with nearest filtering and clamped edges.
GlTexture make_texture_2d(GLenum internal_format, GLenum format, GLenum type, int width, int height);
// Framebuffer with the given colour attachments (in order) and optional depth texture.
// Throws bcs::Error when the combination is incomplete (names the status).
GlFramebuffer make_framebuffer(const std::vector<GLuint>& colour_textures, GLuint depth_texture = 0);

// Draws one triangle covering the viewport (shaders/fullscreen.vert.glsl); program set by caller.
void draw_fullscreen_triangle();

// A linked program from two files of shaders/ (see web/render/shader_library.h); throws
// bcs::InternalError with the driver's log when compiling or linking fails.
class GlProgram {
 public:
  GlProgram() = default;
  GlProgram(const std::string& vertex_file, const std::string& fragment_file,
            const std::vector<std::string>& defines = {});
  GlProgram(GlProgram&&) noexcept;
  GlProgram& operator=(GlProgram&&) noexcept;
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;
  ~GlProgram();

  void use() const { glUseProgram(id_); }
  GLuint id() const { return id_; }
  // Setters on the program in use; unknown names (optimised away) are ignored.
  void set(const char* name, int v) const;
  void set(const char* name, float v) const;
  void set(const char* name, const glm::vec2& v) const;
  void set(const char* name, const glm::vec3& v) const;
  void set(const char* name, const glm::vec4& v) const;
  void set(const char* name, const glm::mat3& v) const;
  void set(const char* name, const glm::mat4& v) const;

 private:
  GLint location(const char* name) const;
  GLuint id_ = 0;
  mutable std::unordered_map<std::string, GLint> locations_;
};

}  // namespace bcs::web
