#pragma once
// The meshes of tests/data with the figures tests/data/CREDITS.md gives them: the one list
// every per-mesh suite runs over, as a parametrised test:
//   INSTANTIATE_TEST_SUITE_P(DataMeshes, Suite,
//                            ::testing::ValuesIn(bcs_test::closed_test_meshes()),
//                            bcs_test::test_mesh_name);
// DataMeshes.EveryFileInTheFolderIsListed keeps the list and the folder in step.
#include <gtest/gtest.h>

#include <cctype>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace bcs_test {

struct TestMesh {
  const char* file;
  int V, F;                   // as read: the glTF box welded by its reader, quads fan-triangulated
  std::optional<int> genus;   // of a closed connected orientable manifold; none for the others
  int boundary_loops = 0, nonmanifold_edges = 0, nonmanifold_vertices = 0;
  bool orientable = true;

  std::string path() const { return std::string(BCS_TEST_DATA_DIR) + "/" + file; }
};

inline const std::vector<TestMesh>& test_meshes() {
  static const std::vector<TestMesh> list = {
      {"genus0_tet.obj", 4, 4, 0},
      {"genus0_bunny.off", 3485, 6966, 0},
      {"genus0_box_khronos.gltf", 8, 12, 0},
      {"genus1_torus.obj", 576, 1152, 1},
      {"genus1_bob_small.ply", 250, 500, 1},
      {"genus2_eight.off", 5544, 11092, 2},
      {"genus3_3holes.off", 3596, 7200, 3},
      {"genus4_fertility.off", 4494, 9000, 4},
      {"genus4_thingi_1146164.off", 2056, 4124, 4},
      {"open_camelhead.off", 11381, 22704, std::nullopt, 1},
      {"open_chipped-torus.obj", 560, 1102, std::nullopt, 1},
      {"bad_nonmanifold_edges_triple_vierbein.obj", 75, 108, std::nullopt, 1, 20},
      {"bad_nonmanifold_vertex_hourglass_ico.obj", 23, 40, std::nullopt, 0, 0, 1},
      {"bad_nonorientable_moebius.obj", 280, 448, std::nullopt, 1, 0, 0, false},
  };
  return list;
}

// The closed, connected, orientable manifolds (those with a genus): fields and covers run on them.
inline std::vector<TestMesh> closed_test_meshes() {
  std::vector<TestMesh> out;
  for (const TestMesh& m : test_meshes())
    if (m.genus) out.push_back(m);
  return out;
}

// One of the list by file name (a test that names a mesh must name a listed one).
inline const TestMesh& test_mesh(const std::string& file) {
  for (const TestMesh& m : test_meshes())
    if (file == m.file) return m;
  throw std::runtime_error(file + " is not in tests/core/test_meshes.h");
}

// The test name of a mesh: its file name with every other character than a letter or digit as '_'.
inline std::string test_mesh_name(const ::testing::TestParamInfo<TestMesh>& info) {
  std::string name = info.param.file;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

inline void PrintTo(const TestMesh& m, std::ostream* os) { *os << m.file; }

}  // namespace bcs_test
