// Validation, repairs and homology over every mesh of tests/data (tests/core/test_meshes.h),
// with the figures of tests/data/CREDITS.md.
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
#include "tests/core/test_meshes.h"

using namespace bcs;
using bcs_test::TestMesh;

namespace {

std::string data(const std::string& name) { return bcs_test::test_mesh(name).path(); }

// The gate's one line for a file, or "accepted".
std::string gate_message(const std::string& path) {
  try {
    require_closed_manifold(read_mesh(path));
  } catch (const MeshError& e) {
    return std::string(e.what());
  }
  return std::string("accepted");
}

class DataMesh : public ::testing::TestWithParam<TestMesh> {};
class ClosedDataMesh : public ::testing::TestWithParam<TestMesh> {};

}  // namespace

TEST(DataMeshes, EveryFileInTheFolderIsListed) {
  int seen = 0;
  for (const auto& entry : std::filesystem::directory_iterator(BCS_TEST_DATA_DIR)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() == ".md") continue;
    EXPECT_NO_THROW(bcs_test::test_mesh(name)) << name << ": a test mesh without expected figures";
    ++seen;
  }
  EXPECT_EQ(seen, static_cast<int>(bcs_test::test_meshes().size()));
  EXPECT_EQ(bcs_test::closed_test_meshes().size(), 9u);
}

TEST_P(DataMesh, ValidationGivesItsCreditedFigures) {
  const TestMesh& x = GetParam();
  const ValidationReport r = validate(read_mesh(x.path()));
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
}

TEST_P(DataMesh, GateMessageIsOneLine) {
  const std::string m = gate_message(GetParam().path());
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  EXPECT_EQ(m == "accepted", GetParam().genus.has_value()) << m;
}

TEST(DataMeshes, GateMessagesSayWhatIsWrongAndWhatToDo) {
  EXPECT_EQ(gate_message(data("open_camelhead.off")),
            "mesh has 1 boundary loop (56 edges): branched covers need a closed surface; add --fill-holes");
  EXPECT_EQ(gate_message(data("open_chipped-torus.obj")),
            "mesh has 1 boundary loop (20 edges): branched covers need a closed surface; add --fill-holes");
  EXPECT_NE(gate_message(data("bad_nonmanifold_edges_triple_vierbein.obj"))
                .find("mesh has 20 non-manifold edges (edges with more than two faces)"),
            std::string::npos);
  EXPECT_NE(gate_message(data("bad_nonmanifold_vertex_hourglass_ico.obj")).find("1 non-manifold vertex"), std::string::npos);
  EXPECT_NE(gate_message(data("bad_nonorientable_moebius.obj")).find("mesh is not orientable (a Moebius-like band)"),
            std::string::npos);
  EXPECT_EQ(gate_message(data("genus2_eight.off")), "accepted");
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

TEST_P(ClosedDataMesh, HasAHomologyBasisOfItsGenus) {
  const SurfaceMesh m = require_closed_manifold(read_mesh(GetParam().path()));
  test::expect_homology_basis(m, *GetParam().genus);
}

INSTANTIATE_TEST_SUITE_P(DataMeshes, DataMesh, ::testing::ValuesIn(bcs_test::test_meshes()), bcs_test::test_mesh_name);
INSTANTIATE_TEST_SUITE_P(DataMeshes, ClosedDataMesh, ::testing::ValuesIn(bcs_test::closed_test_meshes()),
                         bcs_test::test_mesh_name);
