// One mesh reader (BCS_FUZZ_FORMAT: obj, off, ply, gltf or glb) on arbitrary bytes, as the page
// and `bcs` read a user's file. A refusal is a one-line ParseError naming the buffer. A mesh
// read has faces and in-range indices, validates with the counts as read, reads back exactly
// from the OBJ and binary PLY writers, and when validation finds nothing that rules it out,
// the halfedge mesh builds with the Euler characteristic validation measured.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "core/common/error.h"
#include "core/mesh/io/mesh_io.h"
#include "core/mesh/repair/require_closed_manifold.h"
#include "core/mesh/repair/validate.h"
#include "tests/fuzz/fuzz_check.h"

using namespace bcs;
using bcs::fuzz::require;

namespace {

#define BCS_FUZZ_STR2(x) #x
#define BCS_FUZZ_STR(x) BCS_FUZZ_STR2(x)
constexpr MeshFormat kFormat = MeshFormat::BCS_FUZZ_FORMAT;
const std::string kName = "fuzz." BCS_FUZZ_STR(BCS_FUZZ_FORMAT);

void require_same_soup(const TriangleSoup& a, const TriangleSoup& b, const char* writer) {
  require(a.positions.size() == b.positions.size() && a.triangles == b.triangles, writer, "changed the topology");
  for (std::size_t v = 0; v < a.positions.size(); ++v)
    for (int c = 0; c < 3; ++c)
      require(fuzz::same_double(a.positions[v][c], b.positions[v][c]), writer, "changed a coordinate");
}

TriangleSoup read_back(std::span<const std::uint8_t> bytes, MeshFormat format, const char* name) {
  try {
    return read_mesh_from_memory(bytes, format, name);
  } catch (const ParseError& e) {
    require(false, "a written mesh does not read back:", e.what());
  }
  return {};
}

void check_topology(const TriangleSoup& soup, const ValidationReport& report) {
  if (!closed_manifold_problem(report).empty()) return;
  const SurfaceMesh mesh = SurfaceMesh::from_soup(soup);
  require(mesh.num_vertices() - mesh.num_edges() + mesh.num_faces() == report.chi,
          "the halfedge mesh's Euler characteristic differs from validation's");
  require(report.genus && 2 - 2 * *report.genus == report.chi, "an accepted mesh has no genus matching chi");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  TriangleSoup soup;
  try {
    soup = read_mesh_from_memory({data, size}, kFormat, kName);
  } catch (const ParseError& e) {
    fuzz::require_one_line(e, kName);
    return 0;
  }
  require(!soup.triangles.empty(), "a mesh was read without faces");
  require(soup.name == "fuzz", "the mesh is not named after the buffer");
  const int V = static_cast<int>(soup.positions.size());
  for (const auto& t : soup.triangles)
    for (int i : t) require(i >= 0 && i < V, "a face index is out of range");

  const ValidationReport report = validate(soup);
  require(report.V == V && report.F == static_cast<int>(soup.triangles.size()) && report.invalid_faces == 0,
          "validation counts differ from the mesh read");
  const std::string obj = obj_string(soup);
  require_same_soup(soup, read_back({reinterpret_cast<const std::uint8_t*>(obj.data()), obj.size()}, MeshFormat::obj, "back.obj"), "OBJ");
  require_same_soup(soup, read_back(ply_binary_bytes(soup), MeshFormat::ply, "back.ply"), "PLY");
  check_topology(soup, report);
  return 0;
}
