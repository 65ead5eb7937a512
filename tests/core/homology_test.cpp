#include "core/mesh/homology.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/common/error.h"
#include "core/mesh/primitives.h"
#include "core/mesh/topology.h"
#include "tests/core/homology_checks.h"

using namespace bcs;
using bcs::test::expect_homology_basis;


TEST(Homology, SphereHasNoGenerators) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_icosphere(320));
  EXPECT_TRUE(homology_generators(m).dual_loops.empty());
}

TEST(Homology, TorusHasTwoIndependentLoops) { expect_homology_basis(SurfaceMesh::from_soup(make_torus(1200)), 1); }

TEST(Homology, GenusSurfacesHaveTwoGIndependentLoops) {
  for (int g = 2; g <= 8; ++g) {
    SCOPED_TRACE(g);
    expect_homology_basis(SurfaceMesh::from_soup(make_genus_surface(g, 3000)), g);
  }
}

// Kept-out regions: the fans of vertices sharing no face (every third vertex with no such
// neighbour yet, so many loops would meet them), and on the genus surfaces also a few disks
// of three rings. No primal loop passes through a vertex inside one; the loops stay simple
// and a basis, on the torus and on genus 2 to 4.
TEST(Homology, PrimalLoopsKeepOutOfRegions) {
  for (int g = 1; g <= 4; ++g) {
    SCOPED_TRACE(g);
    const SurfaceMesh m = SurfaceMesh::from_soup(g == 1 ? make_torus(1200) : make_genus_surface(g, 3000));
    std::vector<int> keep_out(m.num_faces(), -1);
    std::vector<char> used(m.num_vertices(), 0);  // a vertex of a region, or next to one
    const auto claim = [&](int centre, int rings) {
      std::vector<int> ring{centre}, all{centre};
      std::vector<char> seen(m.num_vertices(), 0);
      seen[centre] = 1;
      // Regions apart: no face of one within the other's rings (fans: centres not adjacent).
      for (int r = 0; r < (rings == 1 ? 1 : 2 * rings); ++r) {
        std::vector<int> next;
        for (int v : ring)
          for (int h : m.outgoing_halfedges(v))
            if (!seen[m.head(h)]) seen[m.head(h)] = 1, next.push_back(m.head(h));
        ring = next;
        all.insert(all.end(), next.begin(), next.end());
      }
      for (int v : all)
        if (used[v]) return;
      for (int v : all) used[v] = 1;
      std::vector<char> near(m.num_vertices(), 0);
      std::vector<int> frontier{centre};
      near[centre] = 1;
      for (int r = 0; r < rings; ++r) {
        std::vector<int> next;
        for (int v : frontier)
          for (int h : m.outgoing_halfedges(v))
            if (!near[m.head(h)]) near[m.head(h)] = 1, next.push_back(m.head(h));
        frontier = next;
      }
      for (int f = 0; f < m.num_faces(); ++f) {
        const auto& t = m.triangle(f);
        if (near[t[0]] && near[t[1]] && near[t[2]]) keep_out[f] = centre;
      }
    };
    if (g > 1)
      for (int v : {0, m.num_vertices() / 3, 2 * m.num_vertices() / 3}) claim(v, 3);
    for (int v = 0; v < m.num_vertices(); v += 3) claim(v, 1);
    std::vector<char> inner(m.num_vertices(), 1);  // every face round it in one region
    for (int v = 0; v < m.num_vertices(); ++v) {
      const std::vector<int> out = m.outgoing_halfedges(v);
      const int r = keep_out[SurfaceMesh::face_of(out.front())];
      for (int h : out) inner[v] = inner[v] && r >= 0 && keep_out[SurfaceMesh::face_of(h)] == r;
    }
    const int flagged = static_cast<int>(std::count(inner.begin(), inner.end(), 1));
    EXPECT_GT(flagged, m.num_vertices() / 20);
    // Without the regions tree-cotree does meet them: the test is not vacuous.
    int met = 0;
    for (const auto& loop : homology_generators(m).primal_loops)
      for (int h : loop) met += inner[m.tail(h)];
    EXPECT_GT(met, 0);
    const HomologyBasis b = expect_homology_basis(m, g, keep_out);
    for (size_t i = 0; i < b.primal_loops.size(); ++i) {
      std::vector<char> seen(m.num_vertices(), 0);
      for (int h : b.primal_loops[i]) {
        const int v = m.tail(h);
        EXPECT_FALSE(inner[v]) << "loop " << i << " passes through vertex " << v << " inside a region";
        EXPECT_FALSE(seen[v]) << "loop " << i << " passes twice through " << v;
        seen[v] = 1;
      }
    }
  }
}

TEST(Homology, BoundingLoopIntersectsNothing) {
  // Sanity of the pairing itself: the dual loop around one vertex bounds, so it meets every
  // primal generator an even number of times.
  const SurfaceMesh m = SurfaceMesh::from_soup(make_genus_surface(2, 2000));
  const HomologyBasis b = homology_generators(m);
  for (int v : {0, 17, 123}) {
    DualLoop around;
    for (int h : m.outgoing_halfedges(v)) around.halfedges.push_back(h);
    // Outgoing halfedges in ccw order: crossing h leaves face(h) for face(twin(h)), which is
    // the previous face in ccw order, so walk them in reverse.
    std::reverse(around.halfedges.begin(), around.halfedges.end());
    ASSERT_TRUE(is_closed_dual_loop(m, around));
    for (const auto& p : b.primal_loops) EXPECT_EQ(intersection_mod2(m, around, p), 0);
  }
}

TEST(Homology, RefusesOpenOrDisconnectedMeshes) {
  auto s = make_torus(600);
  s.triangles.pop_back();
  EXPECT_THROW(homology_generators(SurfaceMesh::from_soup(s)), MeshError);
}
