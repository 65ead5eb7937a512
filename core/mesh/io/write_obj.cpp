// OBJ text with exact positions: each double is written in its shortest round-trip form
// (std::to_chars), or with 17 significant digits where the library lacks it (Emscripten).
#include <charconv>
#include <cstdio>
#include <string>

#include "core/mesh/io/mesh_io.h"
#include "core/mesh/io/mesh_writers.h"

namespace bcs {

namespace {

void append_double(std::string& out, double x) {
  char buf[32];
#if defined(__cpp_lib_to_chars)
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
#else
  const int n = std::snprintf(buf, sizeof buf, "%.17g", x);
  out.append(buf, n);
#endif
}

}  // namespace

std::string obj_string(const TriangleSoup& mesh) {
  std::string out;
  out.reserve(mesh.positions.size() * 60 + mesh.triangles.size() * 24 + 100);
  out += "# " + (mesh.name.empty() ? std::string("mesh") : mesh.name) + ": " +
         std::to_string(mesh.positions.size()) + " vertices, " + std::to_string(mesh.triangles.size()) +
         " triangles (written by bcs)\n";
  for (const Vec3& p : mesh.positions) {
    out += 'v';
    for (int c = 0; c < 3; ++c) {
      out += ' ';
      append_double(out, p[c]);
    }
    out += '\n';
  }
  char buf[16];
  for (const auto& t : mesh.triangles) {
    out += 'f';
    for (int c = 0; c < 3; ++c) {
      out += ' ';
      out.append(buf, std::to_chars(buf, buf + sizeof buf, t[c] + 1).ptr);
    }
    out += '\n';
  }
  return out;
}

void write_obj(const std::string& path, const TriangleSoup& mesh) { detail::write_file(path, obj_string(mesh)); }

}  // namespace bcs
