// Construction steps as data, the cover map file, and the memory estimate.
#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "core/common/error.h"
#include "core/cover/branched_cover.h"
#include "core/cover/construction_steps.h"
#include "core/cover/cover_layout.h"
#include "core/cover/cover_map_file.h"
#include "core/cover/cover_memory.h"
#include "core/cover/cut_graph.h"
#include "core/cover/layer_palette.h"
#include "core/cover/verify_cover.h"
#include "core/field/face_frames.h"
#include "core/field/singularities.h"
#include "core/field/transport.h"
#include "core/mesh/geometry.h"
#include "core/mesh/primitives.h"
#include "tests/core/cover_test_support.h"

using namespace bcs;

namespace {

struct Fixture {
  SurfaceMesh base;
  RosyField field;
  std::vector<int> k;
  CutGraph cut;
  BranchedCover cover;
};

Fixture make(int N, unsigned seed = 9) {
  Fixture x;
  x.base = SurfaceMesh::from_soup(make_torus(600));
  x.field = bcs_test::random_rosy_field(x.base.num_faces(), N, seed);
  const EdgeMatching mt = principal_matching(x.base, edge_transport(x.base, face_frames(x.base)), x.field);
  x.k = vertex_index_k(x.base, mt, angle_defects(x.base));
  x.cut = grow_cut_graph(x.base, mt, x.k);
  x.cover = build_cover(x.base, x.cut, x.k);
  return x;
}

}  // namespace

TEST(CoverSteps, CutOpenMeshHasTheEssentialCutGraphAsBoundary) {
  const Fixture x = make(4);
  const ConstructionSteps s = construction_steps(x.base, x.cut);
  ASSERT_EQ(s.growth_order.size(), static_cast<size_t>(x.base.num_faces()));
  ASSERT_EQ(s.growth_edge.size(), s.growth_order.size());
  EXPECT_EQ(s.growth_edge[0], -1);
  for (size_t i = 1; i < s.growth_edge.size(); ++i) ASSERT_GE(s.growth_edge[i], 0);
  ASSERT_FALSE(s.essential_edges.empty());
  EXPECT_EQ(s.essential_edges.size(), s.essential_gaps.size());
  EXPECT_EQ(s.stitch_order.size(), s.essential_edges.size());
  for (int g : s.essential_gaps) EXPECT_NE(g, 0);
  // Same faces; every essential edge is cut (two boundary halfedges), nothing else is.
  EXPECT_EQ(s.cut_open.num_faces(), x.base.num_faces());
  int boundary = 0;
  for (int h = 0; h < s.cut_open.num_halfedges(); ++h) {
    const bool ess = x.cut.layer_gap[x.base.edge(h)] != 0;
    EXPECT_EQ(s.cut_open.is_boundary_halfedge(h), ess);
    boundary += s.cut_open.is_boundary_halfedge(h);
  }
  EXPECT_EQ(boundary, 2 * static_cast<int>(s.essential_edges.size()));
  // Base vertex v with m essential edges splits into max(m, 1) vertices.
  std::vector<int> m(x.base.num_vertices(), 0);
  for (int e : s.essential_edges) {
    const int h = x.base.edge_halfedge(e);
    ++m[x.base.tail(h)];
    ++m[x.base.head(h)];
  }
  int expected = 0;
  for (int c : m) expected += std::max(c, 1);
  EXPECT_EQ(s.cut_open.num_vertices(), expected);
  for (int v = 0; v < s.cut_open.num_vertices(); ++v) ASSERT_GE(s.cut_open.vertex_halfedge(v), 0);
}

TEST(CoverMapFile, RoundTripAndVerifyFromTheMap) {
  const Fixture x = make(3);
  const CoverMap map = cover_map_of(x.cover, x.base.num_vertices());
  const std::string text = cover_map_string(map);
  EXPECT_EQ(text.substr(0, text.find('\n')), "bcsmap 3 " + std::to_string(x.base.num_faces()) + " " +
                                                   std::to_string(x.base.num_vertices()) + " " +
                                                   std::to_string(x.cover.mesh.num_faces()) + " " +
                                                   std::to_string(x.cover.mesh.num_vertices()));
  const CoverMap back = parse_cover_map(text, "t.map");
  EXPECT_EQ(back.N, 3);
  EXPECT_EQ(back.base_face, map.base_face);
  EXPECT_EQ(back.layer, map.layer);
  EXPECT_EQ(back.direction, map.direction);
  EXPECT_EQ(back.base_vertex, map.base_vertex);
  const CoverReport r = check_cover(x.base, x.field, x.cover.mesh, back.base_face, back.direction, back.base_vertex);
  EXPECT_TRUE(r.ok()) << (r.failures.empty() ? "" : r.failures[0]);
  // The N faces over a base face carry each direction once, layers too.
  for (int f = 0; f < x.base.num_faces(); ++f) {
    std::vector<int> seen(3, 0);
    for (int l = 0; l < 3; ++l) ++seen[back.direction[x.cover.cover_face(l, f)]];
    for (int c : seen) ASSERT_EQ(c, 1);
  }
}

TEST(CoverMapFile, BadFilesSayWhatIsWrong) {
  auto message = [](const std::string& text) {
    try {
      parse_cover_map(text, "m.map");
    } catch (const ParseError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("").find("empty"), std::string::npos);
  EXPECT_NE(message("bcsmap 2 1 3\n").find("m.map:1: expected the header"), std::string::npos);
  EXPECT_NE(message("bcsmap 2 1 3 2 100\nf 0 0 0\nf 0 1 1\nv 0\n").find("file is too short"), std::string::npos);
  EXPECT_NE(message("bcsmap 2 1 3 2 1\nf 0 0 0\nf 1 1 1\nv 0\n").find("m.map:3: base face 1 out of range"),
            std::string::npos);
  EXPECT_NE(message("bcsmap 2 1 3 2 1\nf 0 0 0\nf 0 1 2\nv 0\n").find("out of range 0..1"), std::string::npos);
  EXPECT_NE(message("bcsmap 2 1 3 2 1\nf 0 0 0\nq 0 1 1\nv 0\n").find("unknown line `q`"), std::string::npos);
  EXPECT_NE(message("bcsmap 2 1 3 2 2\nf 0 0 0\nf 0 1 1\nv 0\n          \n").find("lists 2 and 1"),
            std::string::npos);
}

TEST(CoverMemory, RefusesAboveTheLimitWithTheEstimate) {
  EXPECT_NO_THROW(check_cover_memory(100, 11092));
  try {
    check_cover_memory(1000, 100000, 2048);
    FAIL() << "no refusal";
  } catch (const CoverError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("1000-fold cover of 100000 faces"), std::string::npos) << m;
    EXPECT_NE(m.find("MB"), std::string::npos);
    EXPECT_NE(m.find("--max-memory"), std::string::npos);
  }
  EXPECT_EQ(cover_memory_estimate(10, 100), 1000LL * kCoverBytesPerTriangle);
}

TEST(CoverSteps, StitchOrderFollowsTheGrowthAndLayersStack) {
  const Fixture x = make(5, 4);
  const ConstructionSteps s = construction_steps(x.base, x.cut);
  std::vector<int> rank(x.base.num_faces());
  for (size_t i = 0; i < s.growth_order.size(); ++i) rank[s.growth_order[i]] = static_cast<int>(i);
  int last = -1;
  for (int e : s.stitch_order) {
    const int h = x.base.edge_halfedge(e);
    const int closed = std::max(rank[SurfaceMesh::face_of(h)], rank[SurfaceMesh::face_of(x.base.twin(h))]);
    EXPECT_GE(closed, last);
    last = closed;
  }
  // Offsets in the steps are the ones the cover uses: layer l of f carries (l + offset) mod N.
  for (int f = 0; f < x.base.num_faces(); ++f)
    for (int l = 0; l < 5; ++l) ASSERT_EQ(x.cover.direction(x.cover.cover_face(l, f)), (l + s.offset[f]) % 5);
}

TEST(CoverLayout, StackedLayersRiseByLayer) {
  const Fixture x = make(4, 6);
  const std::vector<Vec3> p = stacked_positions(x.cover, 2.0);
  ASSERT_EQ(p.size(), static_cast<size_t>(x.cover.mesh.num_vertices()));
  for (int v = 0; v < x.cover.mesh.num_vertices(); ++v) {
    const double dz = p[v].z() - x.cover.mesh.position(v).z();
    EXPECT_GE(dz, -1e-12);
    EXPECT_LE(dz, 2.0 * 3 + 1e-12);
    EXPECT_EQ(p[v].x(), x.cover.mesh.position(v).x());
  }
  // A regular vertex away from the essential cut graph sits exactly at its layer's height.
  const auto ess = essential_cut_graph_edges(x.cut);
  std::vector<char> on_cut(x.base.num_vertices(), 0);
  for (int e : ess) {
    const int h = x.base.edge_halfedge(e);
    on_cut[x.base.tail(h)] = on_cut[x.base.head(h)] = 1;
  }
  for (int v = 0; v < x.base.num_vertices(); ++v) {
    if (on_cut[v] || x.k[v] != 0) continue;
    const std::vector<int> lifts = x.cover.cover_vertices_over(v);
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(p[lifts[c]].z() - x.base.position(v).z(), 2.0 * c, 1e-9);
    break;
  }
  const auto colors = cover_face_colours(x.cover);
  ASSERT_EQ(colors.size(), static_cast<size_t>(x.cover.mesh.num_faces()));
  EXPECT_NE(colors[x.cover.cover_face(0, 0)], colors[x.cover.cover_face(1, 0)]);
}
