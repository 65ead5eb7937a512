// Binary little-endian PLY: `double` x y z (exact round trip) and `uchar int` index lists.
#include <bit>
#include <cstring>
#include <string>

#include "core/mesh/io/mesh_io.h"
#include "core/mesh/io/mesh_writers.h"

namespace bcs {

namespace {

template <class T>
void put_le(std::uint8_t*& out, T value) {
  std::uint8_t b[sizeof(T)];
  std::memcpy(b, &value, sizeof b);
  if constexpr (std::endian::native == std::endian::big)
    for (std::size_t i = 0; i < sizeof b / 2; ++i) std::swap(b[i], b[sizeof b - 1 - i]);
  std::memcpy(out, b, sizeof b);
  out += sizeof b;
}

}  // namespace

std::vector<std::uint8_t> ply_binary_bytes(const TriangleSoup& mesh) {
  const std::string header = "ply\nformat binary_little_endian 1.0\ncomment " +
                             (mesh.name.empty() ? std::string("mesh") : mesh.name) +
                             " (written by bcs)\nelement vertex " + std::to_string(mesh.positions.size()) +
                             "\nproperty double x\nproperty double y\nproperty double z\nelement face " +
                             std::to_string(mesh.triangles.size()) +
                             "\nproperty list uchar int vertex_indices\nend_header\n";
  std::vector<std::uint8_t> bytes(header.size() + mesh.positions.size() * 24 + mesh.triangles.size() * 13);
  std::memcpy(bytes.data(), header.data(), header.size());
  std::uint8_t* out = bytes.data() + header.size();
  for (const Vec3& p : mesh.positions)
    for (int c = 0; c < 3; ++c) put_le(out, p[c]);
  for (const auto& t : mesh.triangles) {
    *out++ = 3;
    for (int c = 0; c < 3; ++c) put_le(out, static_cast<std::int32_t>(t[c]));
  }
  return bytes;
}

void write_ply_binary(const std::string& path, const TriangleSoup& mesh) {
  const std::vector<std::uint8_t> bytes = ply_binary_bytes(mesh);
  detail::write_file(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace bcs
