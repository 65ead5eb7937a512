#pragma once
// The GLSL sources of shaders/*.glsl, embedded at build time (web/render/embed_shaders.cmake writes
// embedded_shaders()). Shader files are GLSL ES 3.00; a line `#include "name.glsl"` is
// replaced by that file's text, so passes share lighting and wireframe code.
#include <string>
#include <string_view>
#include <vector>

namespace bcs::web {

struct EmbeddedShader {
  const char* name;  // file name, e.g. "surface.frag.glsl"
  const char* text;  // the file verbatim
};

const std::vector<EmbeddedShader>& embedded_shaders();  // generated

// `name` with its #include lines expanded (each file at most once) and each `defines` line
// (e.g. "#define PEEL 1") inserted right after the #version line. Throws bcs::InternalError
// naming the file when a shader or an included file does not exist.
std::string shader_source(std::string_view name, const std::vector<std::string>& defines = {});

}  // namespace bcs::web
