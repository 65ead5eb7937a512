# cmake -DOUT=file.cpp -DSHADER_DIR=dir -P embed_shaders.cmake
# Writes a .cpp that defines bcs::web::embedded_shaders() (web/render/shader_library.h): one
# entry per dir/*.glsl, name = file name, text = the file verbatim (as a raw string literal).
file(GLOB files "${SHADER_DIR}/*.glsl")
list(SORT files)
set(body "")
foreach(f ${files})
  get_filename_component(name "${f}" NAME)
  file(READ "${f}" text)
  if(text MATCHES "\\)bcs_glsl\"")
    message(FATAL_ERROR "${name} contains the raw-string delimiter )bcs_glsl\"")
  endif()
  string(APPEND body "    {\"${name}\", R\"bcs_glsl(${text})bcs_glsl\"},\n")
endforeach()
file(WRITE "${OUT}.tmp"
"// Generated from shaders/*.glsl by web/render/embed_shaders.cmake. Do not edit.
#include \"web/render/shader_library.h\"

namespace bcs::web {
const std::vector<EmbeddedShader>& embedded_shaders() {
  static const std::vector<EmbeddedShader> shaders = {
${body}  };
  return shaders;
}
}  // namespace bcs::web
")
file(COPY_FILE "${OUT}.tmp" "${OUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUT}.tmp")
