// Writing: the file helper the writers share, and the choice of writer by extension.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "core/common/error.h"
#include "core/mesh/io/mesh_io.h"
#include "core/mesh/io/mesh_writers.h"

namespace bcs {

namespace detail {

void write_file(const std::string& path, std::string_view bytes) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!f) throw Error(path + ": cannot write: " + std::strerror(errno));
  if (std::fwrite(bytes.data(), 1, bytes.size(), f.get()) != bytes.size() || std::fflush(f.get()) != 0)
    throw Error(path + ": write failed: " + std::strerror(errno));
}

}  // namespace detail

void write_mesh(const std::string& path, const TriangleSoup& mesh,
                const std::vector<std::array<float, 3>>& face_colors) {
  MeshFormat format;
  try {
    format = mesh_format_from_path(path);
  } catch (const ParseError&) {
    throw Error(path + ": cannot write this format: use .obj, .ply or .glb");
  }
  switch (format) {
    case MeshFormat::obj: write_obj(path, mesh); return;
    case MeshFormat::ply: write_ply_binary(path, mesh); return;
    case MeshFormat::glb: write_glb(path, mesh, face_colors); return;
    case MeshFormat::off:
    case MeshFormat::gltf: break;
  }
  throw Error(path + ": cannot write this format: use .obj, .ply or .glb");
}

}  // namespace bcs
