// Editing a tube realization (paper section 6): stations moved, layers dragged and tubes
// re-routed by strokes re-place only what they touch and never change the topology; and
// the realization's refusals, one line each.
#include <gtest/gtest.h>

#include <functional>
#include <optional>

#include "core/common/error.h"
#include "core/field/designed_field.h"
#include "core/mesh/homology.h"
#include "core/mesh/primitives.h"
#include "core/realize/realization_presets.h"
#include "core/realize/tube_path.h"
#include "core/realize/tube_realization.h"
#include "tests/core/realize_test_support.h"
#include "tests/core/realize_tube_test_support.h"

using namespace bcs;

namespace {

TubeRealization preset(const std::string& name) { return bcs_test::tube_preset(name); }

std::vector<char> marks(size_t n, const std::vector<int>& ids) {
  std::vector<char> out(n, 0);
  for (int v : ids) out[v] = 1;
  return out;
}

// The cover vertices a tube places (its interior).
const std::vector<int>& tube_interior(const TubeRealization& r, int i, int l) { return r.tubes[i].interior[l]; }

using bcs_test::tube_middle;

}  // namespace

TEST(RealizeTubesEdit, MovingAStationPlacesOnlyItAndItsTubes) {
  TubeRealization r = preset("torus-3-two-pairs");
  const std::vector<Vec3> before = r.realization.positions;
  const LayerTransform old = r.layout.stations[1];
  const TubeLayout layout = r.layout;
  const Vec3 delta(0.1, -0.05, -0.15);  // a move its tubes follow without routing round anything
  move_station(r, 1, Vec3(old.translate[0], old.translate[1], old.translate[2]) + delta);
  const auto station = marks(before.size(), r.stations[1].vertices);
  std::vector<char> tube(before.size(), 0);
  for (int l = 0; l < r.N(); ++l)
    for (int v : tube_interior(r, 1, l)) tube[v] = 1;
  EXPECT_EQ(r.layout.tubes, layout.tubes);  // nothing was routed
  int moved_tube = 0;
  for (size_t v = 0; v < before.size(); ++v) {
    if (station[v]) {
      EXPECT_LT((r.realization.positions[v] - (before[v] + delta)).norm(), 1e-12) << v;  // rigidly
    } else if (tube[v]) {
      moved_tube += r.realization.positions[v] != before[v];
    } else {
      EXPECT_EQ(r.realization.positions[v], before[v]) << v;  // bit for bit: nothing else was placed
    }
  }
  EXPECT_GT(moved_tube, 0);
  EXPECT_EQ(r.layout.stations[1].translate[2], old.translate[2] + delta.z());
  bcs_test::expect_cover_topology(r.base.verified, r.realization.positions);
}

TEST(RealizeTubesEdit, DraggingALayerTakesItsTubesAlong) {
  TubeRealization r = preset("torus-2-two-pairs");
  TubePath routed = r.layout.tubes[0 * r.N() + 1];
  routed.via = {tube_middle(r, 0, 1) + Vec3(0, 0, 0.3)};
  set_tube_path(r, 0, 1, routed);
  const std::vector<Vec3> before = r.realization.positions;
  LayerTransform t = r.layout.layers[1];
  t.translate[1] += 0.5;
  set_layer_placement(r, 1, t);
  const auto layer = marks(before.size(), r.layer_vertices[1]);
  std::vector<char> tube(before.size(), 0);
  for (int i = 0; i < r.components(); ++i)
    for (int v : tube_interior(r, i, 1)) tube[v] = 1;
  for (size_t v = 0; v < before.size(); ++v) {
    if (layer[v])
      EXPECT_LT((r.realization.positions[v] - (before[v] + Vec3(0, 0.5, 0))).norm(), 1e-12) << v;
    else if (!tube[v])
      EXPECT_EQ(r.realization.positions[v], before[v]) << v;
  }
  EXPECT_LT((r.layout.tubes[0 * r.N() + 1].via[0] - (routed.via[0] + Vec3(0, 0.5, 0))).norm(), 1e-12);
  bcs_test::expect_cover_topology(r.base.verified, r.realization.positions);
}

TEST(RealizeTubesEdit, AStrokeReroutesOneTube) {
  TubeRealization r = preset("sphere-4");
  const std::vector<Vec3> before = r.realization.positions;
  const TubeEnds ends = tube_ends(r.tubes[0], 0, before);
  // A stroke bulging far to one side of the straight route, drawn with a shaky hand.
  const Vec3 side = (ends.end - ends.start).cross(Vec3::UnitZ()).normalized();
  std::vector<Vec3> stroke;
  for (int i = 0; i <= 40; ++i) {
    const double t = i / 40.0;
    stroke.push_back((1 - t) * ends.start + t * ends.end + 4 * t * (1 - t) * 1.2 * side +
                     0.01 * std::sin(37.0 * i) * Vec3::UnitZ());
  }
  const Vec3 bulge = 0.5 * (ends.start + ends.end) + 1.2 * side;
  const double far_before = (tube_middle(r, 0, 0) - bulge).norm();
  reroute_tube(r, 0, 0, stroke);
  EXPECT_EQ(r.layout.tubes[0].via, filter_stroke(stroke));
  EXPECT_LT((tube_middle(r, 0, 0) - bulge).norm(), 0.6 * far_before);
  const auto tube = marks(before.size(), tube_interior(r, 0, 0));
  for (size_t v = 0; v < before.size(); ++v)
    if (!tube[v]) EXPECT_EQ(r.realization.positions[v], before[v]) << v;
  bcs_test::expect_cover_topology(r.base.verified, r.realization.positions);
}

TEST(RealizeTubesEdit, ALayoutIsPlainDataThatPlacesTheSame) {
  TubeRealization r = preset("torus-2-pair");
  const TubeLayout layout = r.layout;
  const std::vector<Vec3> placed = r.realization.positions;
  move_station(r, 0, Vec3(1, 2, 3));
  EXPECT_NE(r.realization.positions, placed);
  set_tube_layout(r, layout);
  EXPECT_EQ(r.realization.positions, placed);
  TubeLayout wrong = layout;
  wrong.stations.push_back({});
  EXPECT_NE(bcs_test::cover_error_of([&] { set_tube_layout(r, wrong); }).find("does not fit this realization"), std::string::npos);
  EXPECT_EQ(r.realization.positions, placed);  // refused edits change nothing
}

TEST(RealizeTubesEdit, BadEditsAreRefusedWithAReason) {
  TubeRealization r = preset("torus-2-pair");
  const std::vector<Vec3> placed = r.realization.positions;
  EXPECT_NE(bcs_test::cover_error_of([&] { move_station(r, 3, Vec3::Zero()); }).find("docking station 3 does not exist"), std::string::npos);
  EXPECT_NE(bcs_test::cover_error_of([&] { set_layer_placement(r, 2, {}); }).find("layer 2 does not exist"), std::string::npos);
  LayerTransform bad;
  bad.translate[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(bcs_test::cover_error_of([&] { set_station_placement(r, 0, bad); }).find("not finite"), std::string::npos);
  TubePath path;
  path.leave = -1;
  EXPECT_NE(bcs_test::cover_error_of([&] { set_tube_path(r, 0, 0, path); }).find("straight runs >= 0"), std::string::npos);
  EXPECT_EQ(r.realization.positions, placed);
}

TEST(RealizeTubesEdit, HigherOrderAndTwistedHandlesAreRefused) {
  const SurfaceMesh sphere = SurfaceMesh::from_soup(make_icosphere(320));
  PrescribedFieldSolver s(sphere, {});
  const PrescribedField hi = s.solve(4, {{0, 2}, {1, 2}, {2, 2}, {3, 2}});
  std::vector<int> k(sphere.num_vertices(), 0);
  for (int v : {0, 1, 2, 3}) k[v] = 2;
  const std::string higher = bcs_test::cover_error_of([&] { realize_tubes(sphere, hi.field, k); });
  EXPECT_NE(higher.find("first-order singularities only"), std::string::npos) << higher;
  EXPECT_NE(higher.find("laplacian, stacked or colocated"), std::string::npos) << higher;
  EXPECT_EQ(higher.find('\n'), std::string::npos);

  // A torus pair whose generator holonomy turns the layers round a handle.
  const RealizationPreset& p = realization_preset("torus-2-pair");
  const SurfaceMesh torus = SurfaceMesh::from_soup(make_primitive(p.primitive, p.faces));
  const std::vector<DualLoop> gens = homology_generators(torus).dual_loops;
  PrescribedFieldSolver ts(torus, gens);
  const std::vector<Singularity> sing = preset_singularities(p, torus);
  const PresetField good = preset_field(p);
  std::vector<std::optional<int>> twisted = {(good.holonomy[0] + 1) % 2, good.holonomy[1]};
  const DesignedField d = design_field(torus, gens, ts, 2, sing, twisted);
  const std::string twist = bcs_test::cover_error_of([&] { realize_tubes(d.mesh, d.field, d.analysis.k); });
  EXPECT_NE(twist.find("holonomy"), std::string::npos) << twist;
  EXPECT_NE(twist.find("laplacian, stacked or colocated"), std::string::npos) << twist;
  EXPECT_EQ(tube_holonomy(d.mesh, d.field, d.analysis.k, d.generators), good.holonomy);

  // A group whose indices do not add up to a whole number.
  TubeOptions o;
  o.groups = {{good.groups[0][0]}, {good.groups[0][1]}};
  EXPECT_NE(bcs_test::cover_error_of([&] { realize_tubes(good.mesh, good.field, good.k, o); }).find("group 1"), std::string::npos);
}

TEST(RealizeTubesEdit, OneLayerIsTheBaseItself) {
  const SurfaceMesh sphere = SurfaceMesh::from_soup(make_icosphere(320));
  PrescribedFieldSolver s(sphere, {});
  const PrescribedField f = s.solve(1, {{0, 1}, {5, 1}});
  std::vector<int> k(sphere.num_vertices(), 0);
  k[0] = k[5] = 1;
  const TubeRealization r = realize_tubes(sphere, f.field, k);
  EXPECT_EQ(r.components(), 0);
  ASSERT_EQ(r.realization.positions.size(), static_cast<size_t>(sphere.num_vertices()));
  for (int v = 0; v < sphere.num_vertices(); ++v) EXPECT_EQ(r.realization.positions[v], sphere.position(v));
}
