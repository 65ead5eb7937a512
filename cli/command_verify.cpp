// `bcs verify`: checks a base mesh, its field and a cover (mesh + map), from this tool or any
// other, against each other, and says what fails.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/cover_report_json.h"
#include "core/common/error.h"
#include "core/cover/cover_map_file.h"
#include "core/cover/verify_cover.h"
#include "core/field/rosy_file.h"
#include "core/mesh/io/mesh_io.h"
#include "core/mesh/repair/require_closed_manifold.h"

namespace bcs::cli {

namespace {

const char* kHelp =
    "usage: bcs verify BASE FIELD.rosy COVER MAP [--json]\n\n"
    "Checks a branched cover against its base and field: the covering map face for face with\n"
    "orientation, directions matched across every cover edge by the base edge's matching, gcd(k, N)\n"
    "preimages, a closed orientable manifold, Riemann-Hurwitz and the lifted indices. BASE and COVER\n"
    "are .obj/.off/.ply files read with their ids as stored (no welding, no repairs); MAP is the\n"
    "`bcsmap` file. Exits 0 when every check passes, 1 otherwise (each failure on its own line).\n";

}  // namespace

int run_verify(const std::vector<std::string>& argv) {
  const Args args(argv, {}, {"json", "help"});
  if (args.has("help")) {
    std::printf("%s", kHelp);
    return 0;
  }
  if (args.positional().size() != 4) throw Error("bcs verify needs BASE FIELD.rosy COVER MAP (see bcs verify --help)");
  const auto& p = args.positional();
  for (const std::string& path : {p[0], p[2]})
    if (mesh_format_from_path(path) == MeshFormat::glb || mesh_format_from_path(path) == MeshFormat::gltf)
      throw Error(path + ": glTF files split vertices per face and do not keep the topology: verify an .obj or .ply");
  const SurfaceMesh base = require_closed_manifold(read_mesh(p[0]));
  const RosyField field = rosy_field_on_mesh(read_rosy_file(p[1]), face_frames(base), 0);
  const CoverMap map = read_cover_map(p[3]);
  if (map.N != field.N || map.base_faces != base.num_faces() || map.base_vertices != base.num_vertices())
    throw Error(p[3] + ": the map is for N = " + std::to_string(map.N) + ", " + std::to_string(map.base_faces) +
                " base faces and " + std::to_string(map.base_vertices) + " base vertices, but the field is a " +
                std::to_string(field.N) + "-RoSy on " + std::to_string(base.num_faces()) + " faces and " +
                std::to_string(base.num_vertices()) + " vertices");
  CoverReport report;
  const TriangleSoup cover_soup = read_mesh(p[2]);
  try {
    const SurfaceMesh cover = SurfaceMesh::from_soup(cover_soup);
    report = check_cover(base, field, cover, map.base_face, map.direction, map.base_vertex);
  } catch (const MeshError& e) {
    report.N = field.N;
    report.chi_base = base.euler_characteristic();
    report.failures.push_back(std::string("the cover is not a halfedge surface: ") + e.what());
  }
  for (size_t f = 0; f < map.layer.size() && f < map.base_face.size(); ++f)
    if (map.layer[f] < 0 || map.layer[f] >= map.N) {
      report.failures.push_back("cover face " + std::to_string(f) + " has layer " + std::to_string(map.layer[f]));
      break;
    }
  if (args.has("json")) {
    std::printf("%s\n", cover_report_json(report).dump(2).c_str());
  } else if (report.ok()) {
    std::printf("cover verified: %d-fold, chi %d, %d component%s, handles %d, Riemann-Hurwitz %d = %d\n", report.N,
                report.chi_cover, report.components, report.components == 1 ? "" : "s", report.handles,
                report.riemann_hurwitz_lhs, report.riemann_hurwitz_rhs);
  } else {
    for (const auto& f : report.failures) std::printf("FAIL: %s\n", f.c_str());
  }
  return report.ok() ? 0 : 1;
}

}  // namespace bcs::cli
