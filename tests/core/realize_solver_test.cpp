#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <random>
#include <utility>

#include "core/common/error.h"
#include "core/cover/cover_layout.h"
#include "core/mesh/geometry.h"
#include "core/mesh/primitives.h"
#include "core/realize/cotan_laplacian.h"
#include "core/realize/dirichlet_solver.h"
#include "core/realize/layer_placement.h"
#include "tests/core/realize_test_support.h"

using namespace bcs;

namespace {

// An n x n grid of unit squares in the plane z = 0, each split along a diagonal that
// alternates (so angles of 45 and 90 degrees both occur), corners slightly jittered.
SurfaceMesh jittered_grid(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  std::vector<Vec3> p;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool inner = i > 0 && j > 0 && i < n && j < n;
      p.emplace_back(i + (inner ? jitter(rng) : 0), j + (inner ? jitter(rng) : 0), 0);
    }
  std::vector<std::array<int, 3>> t;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      if ((i + j) % 2 == 0) {
        t.push_back({a, b, d});
        t.push_back({a, d, c});
      } else {
        t.push_back({a, b, c});
        t.push_back({b, d, c});
      }
    }
  return SurfaceMesh::from_triangles(std::move(p), std::move(t));
}

}  // namespace

TEST(RealizeLaplacian, EnergyOfALinearFunctionIsAreaTimesItsTangentialGradient) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_primitive("torus", 2000));
  const Eigen::SparseMatrix<double> K = cotan_laplacian(m);
  const Vec3 a(0.3, -1.2, 0.7);
  Eigen::VectorXd u(m.num_vertices());
  for (int v = 0; v < m.num_vertices(); ++v) u[v] = a.dot(m.position(v));
  double want = 0;
  for (int f = 0; f < m.num_faces(); ++f) {
    const Vec3 n = face_normal(m, f);
    want += face_area(m, f) * (a - a.dot(n) * n).squaredNorm();
  }
  EXPECT_NEAR(u.dot(K * u), want, 1e-10 * want);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(m.num_vertices());
  EXPECT_LT((K * ones).lpNorm<Eigen::Infinity>(), 1e-12);  // constants are in the kernel
  EXPECT_LT((Eigen::SparseMatrix<double>(K.transpose()) - K).norm(), 1e-14 * K.norm());
}

TEST(RealizeLaplacian, CoverWeightsAreTheBasesOnAColocatedCover) {
  const Scene s = bcs_test::realize_scene("torus", 800, 3, {{10, 1}, {200, -1}});
  const VerifiedCover& c = s.cover();
  // Colocated, the cover's own cotangents are the base's: both constructions must agree.
  const Eigen::SparseMatrix<double> lifted = cover_cotan_laplacian(c.cover, c.safe.mesh);
  const Eigen::SparseMatrix<double> own = cotan_laplacian(c.cover.mesh);
  EXPECT_LT((lifted - own).norm(), 1e-12 * own.norm());
  // Placed (stacked, turned), the lifted weights stay those of the base.
  SurfaceMesh placed = c.cover.mesh;
  placed.positions() = placed_positions(c.cover, c.safe.mesh, layer_placement(c.safe.mesh, 3, {{{0, 0, 0}, {0, 40, 0}, 1}}));
  EXPECT_EQ(cover_cotan_laplacian(c.cover, c.safe.mesh).nonZeros(), own.nonZeros());
  EXPECT_GT((cotan_laplacian(placed) - own).norm(), 1e-3 * own.norm());  // the stitches are stretched
}

// K as the triplets (a, b, -w), (b, a, -w) per halfedge a -> b and the diagonal give it
// through Eigen's setFromTriplets: what cotan_laplacian builds directly, bit for bit.
Eigen::SparseMatrix<double> triplet_laplacian(const SurfaceMesh& m, const std::vector<double>& cot) {
  std::vector<Eigen::Triplet<double>> t;
  std::vector<double> diagonal(m.num_vertices(), 0.0);
  for (int h = 0; h < m.num_halfedges(); ++h) {
    const int a = m.tail(h), b = m.head(h);
    const double w = 0.5 * cot[h];
    t.emplace_back(a, b, -w);
    t.emplace_back(b, a, -w);
    diagonal[a] += w;
    diagonal[b] += w;
  }
  for (int v = 0; v < m.num_vertices(); ++v) t.emplace_back(v, v, diagonal[v]);
  Eigen::SparseMatrix<double> K(m.num_vertices(), m.num_vertices());
  K.setFromTriplets(t.begin(), t.end());
  return K;
}

void expect_same_bits(const Eigen::SparseMatrix<double>& a, const Eigen::SparseMatrix<double>& b) {
  ASSERT_TRUE(a.isCompressed() && b.isCompressed());
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.nonZeros(), b.nonZeros());
  for (Eigen::Index c = 0; c <= a.outerSize(); ++c) ASSERT_EQ(a.outerIndexPtr()[c], b.outerIndexPtr()[c]) << c;
  for (Eigen::Index i = 0; i < a.nonZeros(); ++i) {
    ASSERT_EQ(a.innerIndexPtr()[i], b.innerIndexPtr()[i]) << i;
    ASSERT_EQ(std::memcmp(&a.valuePtr()[i], &b.valuePtr()[i], sizeof(double)), 0) << i;
  }
}

TEST(RealizeLaplacian, IsBitForBitTheMatrixOfItsTriplets) {
  const SurfaceMesh grid = jittered_grid(6, 3);  // open
  expect_same_bits(cotan_laplacian(grid), triplet_laplacian(grid, halfedge_cotangents(grid)));
  const Scene s = bcs_test::realize_scene("torus", 800, 3, {{0, 1}, {200, -1}});  // stitched, closed
  const BranchedCover& c = s.cover().cover;
  std::vector<double> cot(c.mesh.num_halfedges());
  const std::vector<double> base_cot = halfedge_cotangents(s.cover().safe.mesh);
  for (int h = 0; h < c.mesh.num_halfedges(); ++h) cot[h] = base_cot[3 * c.base_face(h / 3) + h % 3];
  expect_same_bits(cover_cotan_laplacian(c, s.cover().safe.mesh), triplet_laplacian(c.mesh, cot));
  // Vertices 0 and 1 joined by two edges (faces 0 | 1 and 2 | 3 glued): the entry is a sum.
  const SurfaceMesh two_edges = SurfaceMesh::from_gluing(
      {{0, 0, 0}, {1, 0, 0}, {0.4, 1, 0}, {0.6, -1, 0}, {0.5, 0.3, 1}, {0.5, -0.2, -1}},
      {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}, {1, 0, 5}}, {3, -1, -1, 0, -1, -1, 9, -1, -1, 6, -1, -1});
  const Eigen::SparseMatrix<double> K = cotan_laplacian(two_edges);
  expect_same_bits(K, triplet_laplacian(two_edges, halfedge_cotangents(two_edges)));
  EXPECT_EQ(K.col(1).nonZeros(), 6) << "rows 0 (once, summed), 1 to 5";
}

TEST(RealizeLaplacian, DegenerateFaceIsRefused) {
  SurfaceMesh m = SurfaceMesh::from_soup(make_primitive("icosphere", 80));
  m.positions()[m.triangle(5)[1]] = m.position(m.triangle(5)[0]);
  try {
    halfedge_cotangents(m);
    FAIL() << "no error";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("zero area"), std::string::npos) << e.what();
  }
}

TEST(RealizeDirichlet, ReproducesLinearFunctionsOnAPlanarMesh) {
  // The cotangent Laplacian has linear precision on a planar mesh: boundary values of a
  // linear map give that map inside, whatever the triangles.
  const SurfaceMesh m = jittered_grid(12, 7);
  std::vector<char> held(m.num_vertices(), 0);
  for (int v = 0; v < m.num_vertices(); ++v) held[v] = m.is_boundary_vertex(v);
  const Eigen::Matrix3d A = (Eigen::Matrix3d() << 1, 2, 0, -1, 0.5, 0, 0.25, 0.25, 3).finished();
  const Vec3 t(0.1, -2, 5);
  std::vector<Vec3> want(m.num_vertices()), values(m.num_vertices(), Vec3(1e9, 1e9, 1e9));
  for (int v = 0; v < m.num_vertices(); ++v) {
    want[v] = A * m.position(v) + t;
    if (held[v]) values[v] = want[v];  // free rows of `values` must be ignored
  }
  const DirichletSolver solver(cotan_laplacian(m), held);
  EXPECT_EQ(solver.num_free(), 11 * 11);
  const std::vector<Vec3> x = solver.solve(values);
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (held[v]) EXPECT_EQ(x[v], want[v]) << v;  // held exactly, bit for bit
    EXPECT_LT((x[v] - want[v]).norm(), 1e-11) << v;
  }
}

TEST(RealizeDirichlet, RightHandSideRecoversAnyFieldAndSteppingChangesNothing) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_primitive("torus", 3000));
  const Eigen::SparseMatrix<double> K = cotan_laplacian(m);
  std::vector<char> held(m.num_vertices(), 0);
  for (int v = 0; v < m.num_vertices(); v += 97) held[v] = 1;
  const Eigen::MatrixXd truth = Eigen::MatrixXd::Random(m.num_vertices(), 4);
  const Eigen::MatrixXd rhs = K * truth;
  const DirichletSolver now(K, held);
  const Eigen::MatrixXd x = now.solve(truth, &rhs);
  EXPECT_LT((x - truth).lpNorm<Eigen::Infinity>(), 1e-9);

  DirichletSolver stepped(K, held, Factorise::in_steps);
  EXPECT_FALSE(stepped.ready());
  EXPECT_THROW(stepped.solve(truth, &rhs), InternalError);
  int steps = 0;
  while (!stepped.prepare(0.0)) ++steps;
  EXPECT_GT(steps, 1);
  EXPECT_DOUBLE_EQ(stepped.prepare_progress(), 1.0);
  EXPECT_EQ(stepped.solve(truth, &rhs), x);
}

TEST(RealizeDirichlet, PartWithoutConstraintIsRefused) {
  // Two icospheres, constraints on one only: the other's position is not determined.
  SurfaceMesh m = SurfaceMesh::from_soup(make_primitive("icosphere", 80));
  TriangleSoup two = m.to_soup();
  const int n = static_cast<int>(two.positions.size());
  for (int v = 0; v < n; ++v) two.positions.push_back(two.positions[v] + Vec3(3, 0, 0));
  const size_t nt = two.triangles.size();
  for (size_t i = 0; i < nt; ++i) two.triangles.push_back({two.triangles[i][0] + n, two.triangles[i][1] + n, two.triangles[i][2] + n});
  m = SurfaceMesh::from_soup(two);
  std::vector<char> held(m.num_vertices(), 0);
  held[0] = 1;
  EXPECT_THROW(DirichletSolver(cotan_laplacian(m), held), CoverError);
  held[n + 3] = 1;
  EXPECT_NO_THROW(DirichletSolver(cotan_laplacian(m), held));
  // Nothing free: the values come back as they are.
  std::vector<char> all(m.num_vertices(), 1);
  const DirichletSolver none(cotan_laplacian(m), all);
  EXPECT_TRUE(none.ready());
  EXPECT_EQ(none.solve(m.positions()), m.positions());
}

TEST(RealizePlacement, VertexLayersAreEachVertexsDistinctLayersInOrderWithTheirCorners) {
  const Scene s = bcs_test::realize_scene("torus", 800, 3, {{10, 1}, {200, -1}});
  const BranchedCover& c = s.cover().cover;
  const VertexLayers L = vertex_layers(c);
  ASSERT_EQ(static_cast<int>(L.first.size()), c.mesh.num_vertices() + 1);
  std::vector<std::map<int, int>> want(c.mesh.num_vertices());  // layer -> corners
  for (int h = 0; h < c.mesh.num_halfedges(); ++h) ++want[c.mesh.tail(h)][c.layer(h / 3)];
  for (int v = 0; v < c.mesh.num_vertices(); ++v) {
    ASSERT_EQ(L.count(v), static_cast<int>(want[v].size())) << v;
    int i = L.first[v];
    for (const auto& [layer, corners] : want[v]) {
      EXPECT_EQ(L.layers[i], layer) << v;
      EXPECT_EQ(L.corners[i++], corners) << v;
    }
  }
}

TEST(RealizePlacement, LayersSpreadAboutTheCentreAsStackedDoes) {
  const Scene s = bcs_test::realize_scene("torus", 800, 3, {{10, 1}, {200, -1}});
  const VerifiedCover& c = s.cover();
  const LayerPlacement p = layer_placement(c.safe.mesh, 3, {}, 1.0);
  const Bounds b = bounds_of(c.safe.mesh.positions());
  EXPECT_DOUBLE_EQ(p.spacing, b.radius);
  // Without transforms: stacked_positions (which starts layer 0 at the base), centred.
  const std::vector<Vec3> x = placed_positions(c.cover, c.safe.mesh, p), stacked = stacked_positions(c.cover, b.radius);
  const VertexLayers L = vertex_layers(c.cover);
  int stitched = 0;
  for (int v = 0; v < c.cover.mesh.num_vertices(); ++v) {
    EXPECT_LT((x[v] + Vec3(0, 0, b.radius) - stacked[v]).norm(), 1e-12) << v;
    if (L.count(v) > 1) ++stitched;
  }
  EXPECT_GT(stitched, 0);
  // A transform moves its layer's own vertices by exactly that similarity about the centre.
  LayerTransform t{{0.5, 0, 0}, {0, 0, 90}, 2};
  const std::vector<Vec3> turned = placed_positions(c.cover, c.safe.mesh, layer_placement(c.safe.mesh, 3, {{}, t}, 1.0));
  for (int v = 0; v < c.cover.mesh.num_vertices(); ++v)
    if (L.count(v) == 1 && L.layers[L.first[v]] == 1) {
      const Vec3 want = apply_layer_transform(t, b.centre, c.safe.mesh.position(c.cover.base_vertex[v]));
      EXPECT_LT((turned[v] - want).norm(), 1e-12) << v;  // layer 1 of 3 is the middle one: no spread
    }
  EXPECT_THROW(layer_placement(c.safe.mesh, 3, std::vector<LayerTransform>(4)), CoverError);
  EXPECT_THROW(layer_placement(c.safe.mesh, 3, {}, -1), CoverError);
}
