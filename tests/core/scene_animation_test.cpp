// The animation as a scene parameter (core/scene: RealizationStage's animation steps):
// ramification-point and handle inflation through the Scene, position-only edits of t and of
// the target shape, undo, JSON, refusals, stale targets and stepped preparation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "core/animate/handle_loops.h"
#include "core/animate/ramification_inflation.h"
#include "core/scene/preset_scene.h"
#include "core/scene/scene.h"
#include "tests/core/animate_test_support.h"

using namespace bcs;

namespace {

Scene torus_pair() { return bcs_test::realize_scene("torus", 1200, 2, {{10, 1}, {300, -1}}); }

InflationParams ramification(int vertex, double t) {
  InflationParams a;
  a.kind = InflationKind::ramification;
  a.ramification.vertex = vertex;
  a.t = t;
  return a;
}

InflationParams handle(int loop, double t) {
  InflationParams a;
  a.kind = InflationKind::handle;
  a.handle.loop = loop;
  a.t = t;
  return a;
}

// The frame an inflation built on its own gives for the scene's rest pose (vertex -1: the
// first ramification point).
std::vector<Vec3> standalone_frame(const Scene& s, const InflationParams& a) {
  const RealizationStage& r = s.realization();
  const VerifiedCover& c = *r.cover;
  const auto loops = cover_handle_loops(c.cover, c.safe.mesh);
  InflationParams at_rest = a;
  at_rest.t = 0;
  if (at_rest.ramification.vertex < 0) at_rest.ramification.vertex = ramification_points(c.cover)[0];
  return make_inflation(c.cover, c.safe.mesh, r.rest(), at_rest, loops)->positions(a.t);
}

}  // namespace

TEST(SceneAnimation, RamificationInflationIsTheRealizationMorphedToT) {
  Scene s = torus_pair();
  const std::vector<int> points = ramification_points(s.cover().cover);
  ASSERT_FALSE(points.empty());
  s.set_animation(ramification(-1, 0));  // -1: the first ramification point
  const RealizationStage& r0 = s.realization();
  ASSERT_TRUE(r0.inflation);
  EXPECT_EQ(r0.animation.kind, InflationKind::ramification);
  EXPECT_EQ(r0.animation.ramification.vertex, points[0]);
  EXPECT_TRUE(r0.animation.ramification.size && r0.animation.ramification.radius);  // automatic values filled in
  EXPECT_EQ(r0.positions(), r0.rest());  // t = 0: the rest pose bit for bit
  EXPECT_EQ(r0.rest(), s.cover().cover.mesh.positions());

  s.set_animation_t(1);
  const RealizationStage& r1 = s.realization();
  EXPECT_EQ(r1.positions(), standalone_frame(s, ramification(points[0], 1)));
  const auto& parts = r1.inflation->inflation->vertex_parts();
  int moved = 0;
  for (size_t v = 0; v < parts.size(); ++v) {
    if (parts[v] == MorphPart::fixed) ASSERT_EQ(r1.positions()[v], r1.rest()[v]) << v;
    moved += r1.positions()[v] != r1.rest()[v];
  }
  EXPECT_GT(moved, 6);
  s.measure_realization();  // the inflated realization is the cover: same topology, no wrong index
  ASSERT_TRUE(s.realization().check);
  EXPECT_TRUE(s.realization().check->ok());
  EXPECT_EQ(s.realization().check->report.chi_cover, s.cover().report.chi_cover);
  EXPECT_EQ(s.realization().check->report.genus, s.cover().report.genus);
  EXPECT_EQ(s.realization().check->lifts_checked, s.cover().cover.mesh.num_vertices());
  for (double t : {0.25, 0.5, 0.75}) {
    s.set_animation_t(t);
    bcs_test::expect_sound_frame(s.cover(), s.realization().positions());
  }
}

TEST(SceneAnimation, TAndTheTargetShapeRebuildNothingAndUndoBitForBit) {
  Scene s = torus_pair();
  s.set_animation(ramification(-1, 0.5));
  const auto built = s.realization_ptr();
  const std::vector<Vec3> half = built->positions();
  // A new t: the same inflation and rest pose, one frame.
  s.set_animation_t(0.8);
  EXPECT_EQ(s.realization().inflation, built->inflation);
  EXPECT_EQ(s.realization().rest_at, built->rest_at);
  // A new hemisphere radius keeps the region: retargeted in place.
  InflationParams bigger = s.params().animation;
  bigger.ramification.radius = 1.5 * *built->animation.ramification.radius;
  s.set_animation(bigger);
  EXPECT_EQ(s.realization().inflation, built->inflation);
  EXPECT_NEAR(*s.realization().animation.ramification.radius, *bigger.ramification.radius, 1e-15);
  EXPECT_EQ(s.realization().positions(), standalone_frame(s, s.params().animation));
  // A new size is a new region: a new inflation.
  InflationParams wider = bigger;
  wider.ramification.size = 0.8 * *built->animation.ramification.size;
  s.set_animation(wider);
  EXPECT_NE(s.realization().inflation, built->inflation);
  // Back to the start: the shared inflation is set to the old target again.
  ASSERT_TRUE(s.undo());
  ASSERT_TRUE(s.undo());
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.params().animation.t, 0.5);
  EXPECT_EQ(s.realization().positions(), half);
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.params().animation.kind, InflationKind::none);
  EXPECT_FALSE(s.realization().inflation);
  EXPECT_EQ(s.realization().positions(), s.cover().cover.mesh.positions());
}

TEST(SceneAnimation, PlayingTInAGestureIsOneUndoStep) {
  Scene s = torus_pair();
  s.set_animation(ramification(-1, 0));
  s.begin_gesture();
  for (int i = 1; i <= 10; ++i) s.set_animation_t(0.1 * i);
  s.end_gesture();
  EXPECT_NEAR(s.params().animation.t, 1, 1e-12);
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.params().animation.t, 0);
  ASSERT_TRUE(s.undo());
  EXPECT_FALSE(s.can_undo());
}

TEST(SceneAnimation, HandleInflationOnTheCoversLoops) {
  Scene s = torus_pair();
  s.set_animation(handle(1, 1));
  const RealizationStage& r = s.realization();
  ASSERT_TRUE(r.handle_loops);
  EXPECT_EQ(static_cast<int>(r.handle_loops->size()), 2 * *s.cover().report.genus);
  EXPECT_EQ(r.animation.kind, InflationKind::handle);
  EXPECT_TRUE(r.animation.handle.width && r.animation.handle.outer_radius && r.animation.handle.inner_radius);
  EXPECT_EQ(r.positions(), standalone_frame(s, handle(1, 1)));
  bcs_test::expect_sound_frame(s.cover(), r.positions());
  // Another loop is another band; the loops are kept (the same cover).
  const auto loops = r.handle_loops;
  const auto first = r.inflation;
  s.set_animation(handle(2, 1));
  EXPECT_EQ(s.realization().handle_loops, loops);
  EXPECT_NE(s.realization().inflation, first);
}

TEST(SceneAnimation, ALayerMovedUnderTheAnimationIsANewRestPoseNotANewInflation) {
  Scene s = torus_pair();
  s.set_realization(RealizationMode::stacked);
  s.set_animation(ramification(-1, 1));
  const auto built = s.realization_ptr();
  s.set_layer_transform(1, LayerTransform{{0, 0.2, 0}, {0, 0, 10}, 1});
  EXPECT_EQ(s.realization().inflation, built->inflation);
  EXPECT_NE(s.realization().rest_at, built->rest_at);
  EXPECT_EQ(s.realization().positions(), standalone_frame(s, s.params().animation));
  ASSERT_TRUE(s.undo());  // and back: the same inflation given the old rest pose again
  EXPECT_EQ(s.realization().positions(), built->positions());
}

TEST(SceneAnimation, RefusalsSayWhyAndKeepTheScene) {
  Scene s = torus_pair();
  const std::vector<int> points = ramification_points(s.cover().cover);
  int regular = 0;
  while (std::binary_search(points.begin(), points.end(), regular)) ++regular;
  const int revision = s.revision();
  EXPECT_NE(bcs_test::cover_error_of([&] { s.set_animation(ramification(regular, 1)); }).find("is not a ramification point"),
            std::string::npos);
  EXPECT_NE(bcs_test::cover_error_of([&] { s.set_animation(ramification(-1, 1.5)); }).find("from 0 to 1"), std::string::npos);
  EXPECT_NE(bcs_test::cover_error_of([&] { s.set_animation_t(0.5); }).find("no animation to play"), std::string::npos);
  EXPECT_NE(bcs_test::cover_error_of([&] { s.set_animation(handle(99, 1)); }), "");
  InflationParams bad = ramification(-1, 1);
  bad.ramification.radius = -1;
  EXPECT_NE(bcs_test::cover_error_of([&] { s.set_animation(bad); }).find("radius"), std::string::npos);
  EXPECT_EQ(s.revision(), revision);
  EXPECT_EQ(s.params().animation.kind, InflationKind::none);
  EXPECT_FALSE(s.can_undo());
  // A cover without ramification points has nothing to inflate.
  Scene plain = bcs_test::realize_scene("torus", 1200, 2, {});
  EXPECT_NE(bcs_test::cover_error_of([&] { plain.set_animation(ramification(-1, 1)); }).find("no ramification point"),
            std::string::npos);
}

TEST(SceneAnimation, ANewCoverDropsTheAnimation) {
  Scene s = torus_pair();
  s.set_animation(ramification(-1, 1));
  s.add_pair(50, 500);  // the cover vertex ids are of the old cover
  EXPECT_EQ(s.params().animation.kind, InflationKind::none);
  EXPECT_EQ(s.realization().positions(), s.cover().cover.mesh.positions());
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.params().animation.kind, InflationKind::ramification);
  EXPECT_EQ(s.realization().positions(), standalone_frame(s, s.params().animation));
}

TEST(SceneAnimation, JsonRoundTripAndBadKeys) {
  SceneParams p = torus_pair().params();
  p.animation = ramification(7, 0.25);
  p.animation.ramification.size = 0.1;
  p.animation.ramification.axis = std::array<double, 3>{0, 0, 1};
  p.animation.ramification.spin_deg = 30;
  EXPECT_EQ(scene_from_json(scene_to_json(p)).animation, p.animation);
  p.animation = handle(2, 0.75);
  p.animation.handle.outer_radius = 0.3;
  p.animation.handle.inner_radius = 0.1;
  p.animation.handle.centre = std::array<double, 3>{1, 2, 3};
  EXPECT_EQ(scene_from_json(scene_to_json(p)).animation, p.animation);
  p.animation = {};
  EXPECT_EQ(scene_to_json(p).find("animation"), std::string::npos);  // older readers see no new key
  const auto error = [](const std::string& animation) {
    try {
      scene_from_json(R"({"schema": 1, "preset": "sphere-4", "realization": {"animation": )" + animation + "}}");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error(R"({"kind": "ramification", "loop": 1})").find("has no \"loop\""), std::string::npos);
  EXPECT_NE(error(R"({"kind": "blow-up"})").find("ramification"), std::string::npos);  // names the kinds
  EXPECT_NE(error(R"({"kind": "handle", "t": 2})").find("from 0 to 1"), std::string::npos);
  EXPECT_NE(error(R"({"kind": "handle", "width": "wide"})").find("animation.width has the wrong type"), std::string::npos);
  // A scene file with an animation opens animated.
  const Scene opened(scene_from_json(R"({"schema": 1, "preset": "sphere-4", "realization": {"mode": "colocated",
      "animation": {"kind": "ramification", "t": 1}}})"));
  EXPECT_EQ(opened.realization().animation.kind, InflationKind::ramification);
  EXPECT_NE(opened.realization().positions(), opened.realization().rest());
}

TEST(SceneAnimation, PreparationRunsAsJobSteps) {
  Scene s = torus_pair();
  std::unique_ptr<SceneJob> job = s.make_job([](Scene& x) { x.set_animation(handle(0, 1)); });
  ASSERT_TRUE(job);
  std::vector<std::string> names;
  while (!job->done()) {
    names.push_back(job->step_name());
    job->step();
  }
  s.finish(*job);
  EXPECT_GE(names.size(), 4u);
  const auto has = [&](const std::string& what) {
    return std::any_of(names.begin(), names.end(), [&](const std::string& n) { return n.find(what) != std::string::npos; });
  };
  EXPECT_TRUE(has("handle loops"));
  EXPECT_TRUE(has("factorising"));
  EXPECT_EQ(s.realization().positions(), standalone_frame(s, handle(0, 1)));
  // A new t is one step.
  job = s.make_job([](Scene& x) { x.set_animation_t(0.5); });
  int steps = 0;
  while (!job->done()) job->step(), ++steps;
  EXPECT_EQ(steps, 1);
}

TEST(SceneAnimation, AClickChoosesTheNearestTarget) {
  Scene s = torus_pair();
  const std::vector<int> points = ramification_points(s.cover().cover);
  ASSERT_EQ(points.size(), 2u);
  const SurfaceMesh& m = s.cover().cover.mesh;
  for (int p : points) {  // a face at each point picks that point
    int face = -1;
    for (int f = 0; f < m.num_faces() && face < 0; ++f)
      for (int v : m.triangle(f)) face = v == p ? f : face;
    ASSERT_GE(face, 0);
    s.set_animation_target_at(face);
    EXPECT_EQ(s.params().animation.kind, InflationKind::ramification);
    EXPECT_EQ(s.realization().animation.ramification.vertex, p);
  }
  // With a handle inflated, a click picks the loop through the face.
  s.set_animation(handle(0, 0));
  const auto& loops = *s.realization().handle_loops;
  std::set<int> elsewhere;  // edges of the other loops (tree-cotree loops may share some)
  for (int i = 0; i < 3; ++i)
    for (int e : loops[i]) elsewhere.insert(m.edge(e));
  const auto own = std::find_if(loops[3].begin(), loops[3].end(), [&](int e) { return !elsewhere.count(m.edge(e)); });
  ASSERT_NE(own, loops[3].end());
  s.set_animation_target_at(*own / 3);  // the face of a halfedge of loop 3 alone
  EXPECT_EQ(s.params().animation.handle.loop, 3);
  EXPECT_NE(bcs_test::cover_error_of([&] { s.set_animation_target_at(m.num_faces()); }).find("does not exist"), std::string::npos);
}

namespace {
double smallest_face(const VerifiedCover& c, const std::vector<Vec3>& x) {
  double smallest = INFINITY;
  for (const auto& t : c.cover.mesh.triangles())
    smallest = std::min(smallest, 0.5 * (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]).norm());
  return smallest;
}
}  // namespace

TEST(SceneAnimation, TheTubeRealizationInflatesToo) {
  Scene s(preset_scene_params("sphere-4"));
  const double at_rest = smallest_face(*s.realization().cover, s.realization().positions());
  // A point in a docking station, on the refined cover; then the torus the four singularities make.
  for (const InflationParams& a : {ramification(-1, 1), handle(0, 1)}) {
    s.set_animation(a);
    const RealizationStage& r = s.realization();
    EXPECT_NE(r.positions(), r.rest());
    bcs_test::expect_cover_structure(*r.cover, r.positions());
    // The tube realization has small faces of its own (where tubes meet layers): none is
    // made much smaller.
    EXPECT_GT(smallest_face(*r.cover, r.positions()), 0.1 * at_rest);
  }
}
