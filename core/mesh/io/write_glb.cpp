// glTF 2.0 binary for viewers: one node, one non-indexed TRIANGLES primitive with POSITION,
// NORMAL (the face normal at each corner) and COLOR_0 (the face colour), so every face is
// flat-shaded in its own colour. Vertices are split per face: not a topology file.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "core/common/error.h"
#include "core/mesh/io/mesh_io.h"
#include "core/mesh/io/mesh_writers.h"

namespace bcs {

namespace {

void append_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));  // little-endian
}

void append_f32(std::vector<std::uint8_t>& out, float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  append_u32(out, u);
}

}  // namespace

std::vector<std::uint8_t> glb_bytes(const TriangleSoup& mesh, const std::vector<std::array<float, 3>>& face_colors) {
  const std::size_t nf = mesh.triangles.size();
  const std::string name = mesh.name.empty() ? "mesh" : mesh.name;
  if (!face_colors.empty() && face_colors.size() != nf)
    throw Error(name + ": " + std::to_string(face_colors.size()) + " face colours for " + std::to_string(nf) +
                " faces (give one per face, or none)");
  if (nf == 0) throw Error(name + ": no faces to write");
  const std::size_t nv = 3 * nf;
  if (nv * 36 > std::numeric_limits<std::uint32_t>::max() - 4096)
    throw Error(name + ": too many faces for a .glb (the binary buffer would exceed 4 GB)");
  for (std::size_t v = 0; v < mesh.positions.size(); ++v)
    if (!std::all_of(mesh.positions[v].data(), mesh.positions[v].data() + 3,
                     [](double x) { return std::abs(x) <= std::numeric_limits<float>::max(); }))  // NaN too
      throw Error(name + ": vertex " + std::to_string(v) +
                  " has a NaN, infinite or huge coordinate, which glTF's 32-bit floats cannot hold");

  // Layout of the binary chunk: all positions, then all normals, then all colours (float VEC3).
  std::vector<std::uint8_t> bin;
  bin.reserve(nv * 36);
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max()), hi = -lo;
  for (const auto& t : mesh.triangles)
    for (int c = 0; c < 3; ++c) {
      if (t[c] < 0 || t[c] >= static_cast<int>(mesh.positions.size()))
        throw Error(name + ": a face refers to vertex " + std::to_string(t[c]) + ", which does not exist");
      const Eigen::Vector3f p = mesh.positions[t[c]].cast<float>();
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
      for (int k = 0; k < 3; ++k) append_f32(bin, p[k]);
    }
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.positions[t[0]];
    Vec3 n = (mesh.positions[t[1]] - a).cross(mesh.positions[t[2]] - a);
    // glTF requires unit normals; a degenerate face gets an arbitrary one.
    n = n.norm() > 0 ? Vec3(n.normalized()) : Vec3(0, 0, 1);
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) append_f32(bin, static_cast<float>(n[k]));
  }
  for (std::size_t f = 0; f < nf; ++f) {
    std::array<float, 3> rgb = face_colors.empty() ? std::array<float, 3>{0.7f, 0.7f, 0.7f} : face_colors[f];
    for (float& x : rgb) x = std::isfinite(x) ? std::clamp(x, 0.0f, 1.0f) : 0.0f;
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) append_f32(bin, rgb[k]);
  }

  using nlohmann::json;
  const std::size_t block = nv * 12;
  json views = json::array(), accessors = json::array();
  for (int i = 0; i < 3; ++i) {
    views.push_back({{"buffer", 0}, {"byteOffset", i * block}, {"byteLength", block}, {"target", 34962}});
    json a = {{"bufferView", i}, {"componentType", 5126}, {"count", nv}, {"type", "VEC3"}};
    if (i == 0) {
      a["min"] = {lo.x(), lo.y(), lo.z()};
      a["max"] = {hi.x(), hi.y(), hi.z()};
    }
    accessors.push_back(a);
  }
  const json doc = {
      {"asset", {{"version", "2.0"}, {"generator", "bcs"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"mesh", 0}, {"name", name}}}},
      {"materials",
       {{{"name", "face colours"},
         {"doubleSided", true},
         {"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 1}}, {"metallicFactor", 0}, {"roughnessFactor", 0.8}}}}}},
      {"meshes",
       {{{"name", name},
         {"primitives", {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"COLOR_0", 2}}}, {"material", 0}, {"mode", 4}}}}}}},
      {"accessors", accessors},
      {"bufferViews", views},
      {"buffers", {{{"byteLength", bin.size()}}}}};
  std::string text = doc.dump();
  while (text.size() % 4) text += ' ';  // chunks are 4-byte aligned; JSON pads with spaces
  while (bin.size() % 4) bin.push_back(0);

  std::vector<std::uint8_t> out;
  out.reserve(12 + 8 + text.size() + 8 + bin.size());
  append_u32(out, 0x46546C67);  // "glTF"
  append_u32(out, 2);
  append_u32(out, static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + bin.size()));
  append_u32(out, static_cast<std::uint32_t>(text.size()));
  append_u32(out, 0x4E4F534A);  // "JSON"
  out.insert(out.end(), text.begin(), text.end());
  append_u32(out, static_cast<std::uint32_t>(bin.size()));
  append_u32(out, 0x004E4942);  // "BIN\0"
  out.insert(out.end(), bin.begin(), bin.end());
  return out;
}

void write_glb(const std::string& path, const TriangleSoup& mesh, const std::vector<std::array<float, 3>>& face_colors) {
  const std::vector<std::uint8_t> bytes = glb_bytes(mesh, face_colors);
  detail::write_file(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace bcs
