// Random fields (many singularities of every kind) on closed meshes: every cover passes every
// verification, its figures agree with Riemann-Hurwitz, and the seed does not change them.
#include <gtest/gtest.h>

#include <numbers>
#include <numeric>
#include <random>
#include <set>

#include "core/cover/branched_cover.h"
#include "core/cover/cut_graph.h"
#include "core/cover/safe_base.h"
#include "core/cover/verify_cover.h"
#include "core/field/face_frames.h"
#include "core/field/matching.h"
#include "core/field/singularities.h"
#include "core/field/transport.h"
#include "core/mesh/geometry.h"
#include "core/mesh/primitives.h"
#include "tests/core/cover_test_support.h"

using namespace bcs;

namespace {

RosyField random_field(int nf, int N, unsigned seed) { return bcs_test::random_rosy_field(nf, N, seed); }

struct Built {
  std::vector<int> k;
  CutGraph cut;
  BranchedCover cover;
  CoverReport report;
};

Built build_and_verify(const SurfaceMesh& m, const RosyField& field, int seed = -1) {
  const FaceFrames fr = face_frames(m);
  const EdgeMatching mt = principal_matching(m, edge_transport(m, fr), field);
  Built b;
  b.k = vertex_index_k(m, mt, angle_defects(m));
  b.cut = grow_cut_graph(m, mt, b.k, seed);
  b.cover = build_cover(m, b.cut, b.k);
  b.report = verify_cover(m, field, b.cover);
  return b;
}

}  // namespace

TEST(CoverRandomField, EveryCoverPassesVerificationOnPrimitives) {
  for (const auto& soup : {make_icosphere(320), make_torus(600)}) {
    const SurfaceMesh m = SurfaceMesh::from_soup(soup);
    for (int N : {1, 2, 3, 4, 5, 6, 8, 20, 100}) {
      const RosyField field = random_field(m.num_faces(), N, 11 + N);
      Built b;
      ASSERT_NO_THROW(b = build_and_verify(m, field)) << soup.name << " N=" << N;
      long long rhs = static_cast<long long>(N) * m.euler_characteristic();
      for (int x : b.k) rhs -= N - std::gcd(x, N);
      const SurfaceMesh& c = b.cover.mesh;
      EXPECT_EQ(c.num_vertices() - c.num_edges() + c.num_faces(), rhs) << soup.name << " N=" << N;
      EXPECT_EQ(b.report.chi_cover, rhs) << soup.name << " N=" << N;
      EXPECT_EQ(b.cover.mesh.num_faces(), N * m.num_faces());
      EXPECT_EQ(b.report.components, b.cover.num_components) << soup.name << " N=" << N;
    }
  }
}

TEST(CoverRandomField, DifferentSeedsGiveTheSameTopology) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_torus(600));
  for (int N : {2, 3, 4, 6}) {
    const RosyField field = random_field(m.num_faces(), N, 100 + N);
    const Built a = build_and_verify(m, field);
    for (int seed : {0, 17, m.num_faces() - 1}) {
      const Built b = build_and_verify(m, field, seed);
      EXPECT_EQ(b.cut.seeds[0], seed);
      EXPECT_EQ(b.report.chi_cover, a.report.chi_cover);
      EXPECT_EQ(b.report.components_genus, a.report.components_genus);
      EXPECT_EQ(b.cover.mesh.num_vertices(), a.cover.mesh.num_vertices());
    }
  }
}

TEST(CoverRandomField, CutGraphCombsTheTreeAndSeedsFarFromSingularities) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_icosphere(1280));
  const RosyField field = random_field(m.num_faces(), 5, 3);
  const Built b = build_and_verify(m, field);
  const std::vector<int> dist = dual_distance_to_singularities(m, b.k);
  for (int f = 0; f < m.num_faces(); ++f) EXPECT_LE(dist[f], dist[b.cut.seeds[0]]);
  ASSERT_EQ(b.cut.order.size(), static_cast<size_t>(m.num_faces()));
  EXPECT_EQ(b.cut.order[0], b.cut.seeds[0]);
  int tree_edges = 0;
  for (int e = 0; e < m.num_edges(); ++e)
    if (b.cut.in_tree[e]) {
      ++tree_edges;
      EXPECT_EQ(b.cut.layer_gap[e], 0);
    }
  EXPECT_EQ(tree_edges, m.num_faces() - 1);
  // Cut graph of a sphere: V - 1 edges (a spanning tree of the vertices); the essential part
  // is the subset with non-zero gap, and every ramified vertex touches it.
  EXPECT_EQ(static_cast<int>(cut_graph_edges(m, b.cut).size()), m.num_vertices() - 1);
  const auto ess = essential_cut_graph_edges(b.cut);
  std::vector<char> touched(m.num_vertices(), 0);
  for (int e : ess) {
    EXPECT_FALSE(b.cut.in_tree[e]);
    touched[m.tail(m.edge_halfedge(e))] = touched[m.head(m.edge_halfedge(e))] = 1;
  }
  for (int v = 0; v < m.num_vertices(); ++v)
    if (b.k[v] % 5 != 0) EXPECT_TRUE(touched[v]) << v;
}

namespace {

// On the ring torus: direction at angle phi/N * j from the direction along the major circle
// (phi the longitude of the face centroid). A smooth N-RoSy field without singularities whose
// holonomy around the major circle is j (mod N).
RosyField twisting_torus_field(const SurfaceMesh& m, int N, int j) {
  const FaceFrames fr = face_frames(m);
  std::vector<Vec3> v(m.num_faces());
  for (int f = 0; f < m.num_faces(); ++f) {
    const Vec3 c = face_centroid(m, f);
    const double phi = std::atan2(c.y(), c.x());
    const Vec3 along(-std::sin(phi), std::cos(phi), 0);
    const Vec3 across = fr.normal[f].cross(along);
    const double a = phi * j / N;
    v[f] = std::cos(a) * along + std::sin(a) * across;
  }
  return rosy_from_vectors(fr, N, v);
}

}  // namespace

TEST(CoverRandomField, NoSingularitiesOnATorusGiveComponentsByHolonomy) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_torus(2400));
  for (int N : {1, 2, 3, 4, 6}) {
    for (int j = 0; j < N; ++j) {
      const Built b = build_and_verify(m, twisting_torus_field(m, N, j));
      for (int x : b.k) ASSERT_EQ(x, 0);
      const int comps = std::gcd(j, N);
      EXPECT_EQ(b.report.components, comps) << "N=" << N << " j=" << j;
      EXPECT_EQ(b.cover.num_components, comps);
      EXPECT_EQ(b.report.chi_cover, 0);
      for (int g : b.report.components_genus) EXPECT_EQ(g, 1);
      EXPECT_TRUE(essential_cut_graph_edges(b.cut).empty() == (j == 0));
    }
  }
}

TEST(CoverRandomField, SplittingSingularEdgesGivesASimplicialCover) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_icosphere(320));
  for (int N : {2, 3, 4, 5, 8}) {
    const RosyField field = random_field(m.num_faces(), N, 40 + N);
    const EdgeMatching mt = principal_matching(m, edge_transport(m, face_frames(m)), field);
    const std::vector<int> k = vertex_index_k(m, mt, angle_defects(m));
    const int before = static_cast<int>(singular_edges(m, k).size());
    ASSERT_GT(before, 0) << "a random field should have adjacent singularities";
    const SafeBase safe = split_singular_edges(m, field, k);
    EXPECT_EQ(safe.edges_split, before);
    EXPECT_EQ(safe.vertices_added, before);
    EXPECT_EQ(safe.mesh.num_vertices(), m.num_vertices() + before);
    EXPECT_EQ(safe.mesh.num_faces(), m.num_faces() + safe.faces_added);
    EXPECT_TRUE(singular_edges(safe.mesh, safe.k).empty());
    for (int v = 0; v < m.num_vertices(); ++v) ASSERT_EQ(safe.k[v], k[v]);
    for (int v = m.num_vertices(); v < safe.mesh.num_vertices(); ++v) ASSERT_EQ(safe.k[v], 0);
    const Built b = build_and_verify(safe.mesh, safe.field);
    std::set<std::pair<int, int>> pairs;
    for (int e = 0; e < b.cover.mesh.num_edges(); ++e) {
      const int h = b.cover.mesh.edge_halfedge(e);
      pairs.insert(std::minmax(b.cover.mesh.tail(h), b.cover.mesh.head(h)));
    }
    EXPECT_EQ(static_cast<int>(pairs.size()), b.cover.mesh.num_edges()) << "multi-edges in the cover, N=" << N;
    // Without the split the cover has multi-edges (the reason for the split).
    const Built raw = build_and_verify(m, field);
    pairs.clear();
    for (int e = 0; e < raw.cover.mesh.num_edges(); ++e) {
      const int h = raw.cover.mesh.edge_halfedge(e);
      pairs.insert(std::minmax(raw.cover.mesh.tail(h), raw.cover.mesh.head(h)));
    }
    EXPECT_LT(static_cast<int>(pairs.size()), raw.cover.mesh.num_edges());
    EXPECT_EQ(raw.report.chi_cover, b.report.chi_cover);
  }
}
