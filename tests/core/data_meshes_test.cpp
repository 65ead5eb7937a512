// Validation, repairs and homology over every mesh of tests/data, with the figures of
// tests/data/CREDITS.md.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <optional>

#include "core/common/error.h"
#include "core/mesh/homology.h"
#include "core/mesh/io/mesh_io.h"
#include "core/mesh/repair/repair.h"
#include "core/mesh/repair/require_closed_manifold.h"
#include "core/mesh/repair/validate.h"
#include "tests/core/homology_checks.h"

using namespace bcs;

namespace {

struct Expected {
  int V, F;
  std::optional<int> genus;  // whole-mesh genus (closed connected orientable manifold)
  int boundary_loops, nonmanifold_edges, nonmanifold_vertices;
  bool orientable;
};

const std::map<std::string, Expected>& expected() {
  static const std::map<std::string, Expected> table = {
      {"genus0_tet.obj", {4, 4, 0, 0, 0, 0, true}},
      {"genus0_bunny.off", {3485, 6966, 0, 0, 0, 0, true}},
      {"genus0_box_khronos.gltf", {8, 12, 0, 0, 0, 0, true}},  // welded on load
      {"genus1_torus.obj", {576, 1152, 1, 0, 0, 0, true}},
      {"genus1_bob_small.ply", {250, 500, 1, 0, 0, 0, true}},
      {"genus2_eight.off", {5544, 11092, 2, 0, 0, 0, true}},
      {"genus3_3holes.off", {3596, 7200, 3, 0, 0, 0, true}},
      {"genus4_fertility.off", {4494, 9000, 4, 0, 0, 0, true}},
      {"genus4_thingi_1146164.off", {2056, 4124, 4, 0, 0, 0, true}},
      {"open_camelhead.off", {11381, 22704, std::nullopt, 1, 0, 0, true}},
      {"open_chipped-torus.obj", {560, 1102, std::nullopt, 1, 0, 0, true}},
      {"bad_nonmanifold_edges_triple_vierbein.obj", {75, 108, std::nullopt, 1, 20, 0, true}},
      {"bad_nonmanifold_vertex_hourglass_ico.obj", {23, 40, std::nullopt, 0, 0, 1, true}},
      {"bad_nonorientable_moebius.obj", {280, 448, std::nullopt, 1, 0, 0, false}},
  };
  return table;
}

std::string data(const std::string& name) { return std::string(BCS_TEST_DATA_DIR) + "/" + name; }

}  // namespace

TEST(DataMeshes, EveryFileHasItsExpectedFigures) {
  int seen = 0;
  for (const auto& entry : std::filesystem::directory_iterator(BCS_TEST_DATA_DIR)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() == ".md") continue;
    SCOPED_TRACE(name);
    ASSERT_TRUE(expected().count(name)) << "a test mesh without expected figures";
    const Expected& x = expected().at(name);
    const ValidationReport r = validate(read_mesh(entry.path().string()));
    EXPECT_EQ(r.V, x.V);
    EXPECT_EQ(r.F, x.F);
    EXPECT_EQ(r.genus, x.genus);
    EXPECT_EQ(r.boundary_loops(), x.boundary_loops);
    EXPECT_EQ(r.nonmanifold_edges, x.nonmanifold_edges);
    EXPECT_EQ(r.nonmanifold_vertices, x.nonmanifold_vertices);
    EXPECT_EQ(r.orientable, x.orientable);
    if (x.genus) {
      EXPECT_EQ(r.chi, 2 - 2 * *x.genus);
      EXPECT_EQ(closed_manifold_problem(r), "");
    } else {
      EXPECT_NE(closed_manifold_problem(r), "");
    }
    ++seen;
  }
  EXPECT_EQ(seen, static_cast<int>(expected().size()));
}

TEST(DataMeshes, GateMessagesSayWhatIsWrongAndWhatToDo) {
  auto message = [](const std::string& file) {
    try {
      require_closed_manifold(read_mesh(data(file)));
    } catch (const MeshError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("open_camelhead.off"),
            "mesh has 1 boundary loop (56 edges): branched covers need a closed surface; add --fill-holes");
  EXPECT_EQ(message("open_chipped-torus.obj"),
            "mesh has 1 boundary loop (20 edges): branched covers need a closed surface; add --fill-holes");
  EXPECT_NE(message("bad_nonmanifold_edges_triple_vierbein.obj")
                .find("mesh has 20 non-manifold edges (edges with more than two faces)"),
            std::string::npos);
  EXPECT_NE(message("bad_nonmanifold_vertex_hourglass_ico.obj").find("1 non-manifold vertex"), std::string::npos);
  EXPECT_NE(message("bad_nonorientable_moebius.obj").find("mesh is not orientable (a Moebius-like band)"),
            std::string::npos);
  EXPECT_EQ(message("genus2_eight.off"), "accepted");
  for (const auto& [file, x] : expected()) {
    const std::string m = message(file);
    EXPECT_EQ(m.find('\n'), std::string::npos) << file << ": one line";
  }
}

TEST(DataMeshes, FillingHolesClosesTheOpenMeshes) {
  RepairOptions o;
  o.orient = o.fill_holes = true;
  for (const auto& [file, genus] : std::map<std::string, int>{{"open_chipped-torus.obj", 1}, {"open_camelhead.off", 0}}) {
    SCOPED_TRACE(file);
    TriangleSoup s = read_mesh(data(file));
    const ValidationReport before = validate(s);
    ASSERT_EQ(before.components, 1);
    EXPECT_EQ(before.component_reports[0].genus, genus);  // an orientable surface with one hole
    EXPECT_EQ(before.chi, 2 - 2 * genus - 1);
    const auto original = s.positions;
    apply_repairs(s, o);
    const ValidationReport r = validate(s);
    EXPECT_EQ(r.genus, genus);
    EXPECT_EQ(r.V, static_cast<int>(original.size()) + 1);  // one loop, one appended centre
    for (size_t v = 0; v < original.size(); ++v) ASSERT_EQ(s.positions[v], original[v]);
    EXPECT_NO_THROW(require_closed_manifold(s));
  }
}

TEST(DataMeshes, LargestComponentOfTheHourglassIsASphere) {
  TriangleSoup s = read_mesh(data("bad_nonmanifold_vertex_hourglass_ico.obj"));
  const ValidationReport before = validate(s);
  EXPECT_EQ(before.components, 2);
  for (const auto& c : before.component_reports) EXPECT_EQ(c.genus, 0);  // two spheres at a point
  keep_largest_component(s);
  EXPECT_EQ(validate(s).genus, 0);
}

TEST(DataMeshes, HomologyGeneratorsOnEveryClosedMesh) {
  for (const auto& [file, x] : expected()) {
    if (!x.genus) continue;
    SCOPED_TRACE(file);
    const SurfaceMesh m = require_closed_manifold(read_mesh(data(file)));
    test::expect_homology_basis(m, *x.genus);
  }
}
