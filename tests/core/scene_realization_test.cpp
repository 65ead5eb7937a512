// The realization as a scene parameter (core/scene/realization_stage.h): every mode through
// the Scene measures the abstract cover's topology on its realized mesh, survives the JSON,
// undoes in one step per edit, refuses what it cannot build with one line, and re-places
// without rebuilding when only positions change.
#include <gtest/gtest.h>

#include <cctype>
#include <numeric>

#include "core/common/error.h"
#include "core/realize/layer_placement.h"
#include "core/realize/realization_presets.h"
#include "core/realize/self_intersections.h"
#include "core/realize/tube_path.h"
#include "core/scene/preset_scene.h"
#include "core/scene/scene.h"
#include "tests/core/realize_test_support.h"
#include "tests/core/realize_tube_test_support.h"

using namespace bcs;

namespace {

// What the stage measured equals the cover it realizes, which the scene verified; and the
// measurement is the test's own too: chi from V - E + F of the realized mesh, the count from
// count_self_intersections.
void expect_measured_topology(const Scene& s) {
  const RealizationStage& r = s.realization();
  ASSERT_TRUE(r.measured());
  const CoverReport& cover = r.cover->report;
  const CoverReport& measured = r.check->report;
  EXPECT_TRUE(r.check->ok()) << (measured.failures.empty() ? "" : measured.failures.front());
  EXPECT_EQ(r.check->wrong_lifted_indices, 0);
  EXPECT_EQ(r.check->lifts_checked, r.cover->cover.mesh.num_vertices());
  EXPECT_EQ(measured.chi_cover, cover.chi_cover);
  EXPECT_EQ(measured.components, cover.components);
  EXPECT_EQ(measured.components_genus, cover.components_genus);
  const SurfaceMesh m = r.mesh();
  EXPECT_EQ(m.num_vertices() - m.num_edges() + m.num_faces(), cover.chi_cover);
  EXPECT_EQ(*r.self_intersections, count_self_intersections(m));
  bcs_test::expect_cover_topology(*r.cover, r.positions());
}

std::string error_of(const std::function<void()>& f) { return bcs_test::message_of(f); }

// The scene's cover with the realized positions: the lifts of one base vertex on layer l.
Vec3 lift_on_layer(const Scene& s, int layer, int base_vertex) {
  const BranchedCover& c = s.realization().cover->cover;
  for (int cf = 0; cf < c.mesh.num_faces(); ++cf) {
    if (c.layer(cf) != layer) continue;
    for (int v : c.mesh.triangle(cf))
      if (c.base_vertex[v] == base_vertex) return s.realization().positions()[v];
  }
  return Vec3::Constant(std::nan(""));
}

}  // namespace

TEST(SceneRealization, ColocatedStackedAndLaplacianRealizeTheScenesCover) {
  Scene s;  // torus, N = 2, a +- pair: genus 2
  EXPECT_EQ(s.realization().mode, RealizationMode::colocated);
  EXPECT_EQ(s.realization().cover.get(), &s.cover());
  EXPECT_FALSE(s.realization().measured());  // edits show before they are counted
  s.measure_realization();
  expect_measured_topology(s);
  // Colocated: every cover vertex at its base vertex (the cover mesh's own positions, not a
  // copy), so every face touches its copies.
  EXPECT_TRUE(s.realization().at_cover_positions());
  const SurfaceMesh& base = s.cover_base();
  for (int v = 0; v < s.cover().cover.mesh.num_vertices(); ++v)  // a mean over a vertex's corners: to rounding
    ASSERT_LT((s.realization().positions()[v] - base.position(s.cover().cover.base_vertex[v])).norm(), 1e-14) << v;
  EXPECT_GE(*s.realization().self_intersections, base.num_faces());

  const double radius = bounds_of(base.positions()).radius;
  for (RealizationMode mode : {RealizationMode::stacked, RealizationMode::laplacian}) {
    s.set_realization(mode);
    EXPECT_EQ(s.realization().mode, mode);
    EXPECT_FALSE(s.realization().at_cover_positions());
    s.measure_realization();
    expect_measured_topology(s);
    if (mode == RealizationMode::laplacian) {
      // Far from the cut the layers sit 1.5 radii apart along z (the web view's stacked spread).
      const auto& distance = s.realization().connection->cut_distance();
      const int far = static_cast<int>(std::max_element(distance.begin(), distance.end()) - distance.begin());
      const Vec3 d = lift_on_layer(s, 1, far) - lift_on_layer(s, 0, far);
      EXPECT_NEAR(d.z(), kDefaultLayerSpacing * radius, 1e-9 * radius);
      EXPECT_LT(*s.realization().self_intersections, 16000);  // fewer than colocated (docs: ~800)
    }
  }
}

TEST(SceneRealization, TubesOnAPresetMeasureTheRefinedCoversTopologyAndDoNotCross) {
  Scene s(preset_scene_params("torus-2-pair"));
  const RealizationStage& r = s.realization();
  ASSERT_EQ(r.mode, RealizationMode::tubes);
  ASSERT_TRUE(r.tubes);
  EXPECT_NE(r.cover.get(), &s.cover());  // the cover rebuilt on the refined base
  EXPECT_GT(r.cover->safe.mesh.num_faces(), s.cover_base().num_faces());
  EXPECT_EQ(r.cover->report.chi_cover, s.cover().report.chi_cover);  // the same cover topologically
  EXPECT_EQ(r.cover->report.genus, s.cover().report.genus);
  s.measure_realization();
  expect_measured_topology(s);
  EXPECT_EQ(*s.realization().self_intersections, 0);
  EXPECT_EQ(s.realization().check->report.genus, realization_preset("torus-2-pair").genus);
}

TEST(SceneRealization, EveryPresetLoadsAsASceneWithItsGenusAndNoCrossings) {
  for (const RealizationPreset& p : realization_presets()) {
    Scene s(preset_scene_params(p.name));
    EXPECT_EQ(s.params().N, p.N) << p.name;
    EXPECT_EQ(s.cover().report.genus, p.genus) << p.name;
    s.measure_realization();
    EXPECT_EQ(s.realization().check->report.genus, p.genus) << p.name;
    EXPECT_EQ(*s.realization().self_intersections, 0) << p.name;
    EXPECT_EQ(s.realization().tubes->components(), static_cast<int>(p.groups.size())) << p.name;
  }
  // By name in a scene file or link, its realization changed beside it.
  const SceneParams named = scene_from_json(R"({"schema":1,"preset":"sphere-6","realization":{"mode":"laplacian"}})");
  EXPECT_EQ(named.realization, RealizationMode::laplacian);
  EXPECT_EQ(named.singularities, preset_scene_params("sphere-6").singularities);
  EXPECT_EQ(named.tubes.groups, preset_scene_params("sphere-6").tubes.groups);
  EXPECT_EQ(error_of([] { scene_from_json(R"({"schema":1,"preset":"sphere-7"})"); }).rfind("unknown realization preset 'sphere-7'", 0), 0u);
}

TEST(SceneRealization, RefusalsSayWhyAndKeepTheScene) {
  // Tubes on a torus whose holonomy turns the layers round a handle: the preset's pair with
  // the first generator's holonomy shifted.
  SceneParams twist = preset_scene_params("torus-2-pair");
  const std::vector<std::optional<int>> good = twist.holonomy;
  twist.holonomy[0] = (*twist.holonomy[0] + 1) % 2;
  twist.realization = RealizationMode::colocated;
  Scene s(twist);
  const int rev = s.revision();
  const std::string twisted = error_of([&] { s.set_realization(RealizationMode::tubes); });
  EXPECT_NE(twisted.find("the field turns the layers round a handle (generator holonomies ("), std::string::npos) << twisted;
  EXPECT_NE(twisted.find("the tube realization needs ("), std::string::npos) << twisted;
  EXPECT_NE(twisted.find("laplacian, stacked or colocated"), std::string::npos) << twisted;
  EXPECT_EQ(twisted.find('\n'), std::string::npos);
  EXPECT_EQ(s.revision(), rev);
  EXPECT_EQ(s.params().realization, RealizationMode::colocated);
  EXPECT_EQ(s.realization().mode, RealizationMode::colocated);
  // The holonomies it names are the fix: the preset's own.
  const std::string needs = twisted.substr(twisted.find("needs (") + 7);
  std::vector<int> fix;
  for (size_t i = 0; i < needs.size() && needs[i] != ')'; ++i)
    if (std::isdigit(static_cast<unsigned char>(needs[i]))) fix.push_back(needs[i] - '0');
  ASSERT_EQ(fix.size(), good.size());
  for (size_t g = 0; g < fix.size(); ++g) {
    EXPECT_EQ(fix[g], *good[g]);
    s.set_holonomy(static_cast<int>(g), fix[g]);
  }
  s.set_realization(RealizationMode::tubes);
  s.measure_realization();
  expect_measured_topology(s);
  s.set_realization(RealizationMode::colocated);

  // Higher-order singularities: the tubes join first-order ones only.
  SceneParams hi = default_scene_params();
  hi.mesh = {MeshSourceKind::primitive, "icosphere", 320, nullptr};
  hi.N = 4;
  hi.singularities = {{0, 2}, {1, 2}, {2, 2}, {3, 2}};
  Scene h(hi);
  const std::string higher = error_of([&] { h.set_realization(RealizationMode::tubes); });
  EXPECT_NE(higher.find("vertex 0 has index 1/2: the tube realization joins first-order singularities only"), std::string::npos) << higher;
  EXPECT_NE(higher.find("use the laplacian, stacked or colocated realization"), std::string::npos);
  EXPECT_EQ(h.params().realization, RealizationMode::colocated);

  // A Laplacian threshold that holds nothing, and one that is not a number.
  s.set_realization(RealizationMode::laplacian);
  const std::string far = error_of([&] { s.set_connection_threshold(50); });
  EXPECT_NE(far.find("the connection threshold 50 radii holds no vertex at its layer"), std::string::npos) << far;
  EXPECT_NE(far.find("choose a smaller threshold"), std::string::npos);
  EXPECT_EQ(s.params().connection_threshold, kDefaultConnectionThreshold);
  EXPECT_THROW(s.set_connection_threshold(std::nan("")), CoverError);
  // Station and tube edits outside the tube realization, and a handle that does not exist.
  EXPECT_EQ(error_of([&] { s.move_station(0, Vec3::Zero()); }),
            "docking stations belong to the tube realization: set the realization to tubes first");
  EXPECT_NE(error_of([&] { s.set_handle_motion(0, {}); }).find("handle 0 does not exist"), std::string::npos);
  EXPECT_NE(error_of([&] { s.set_deformation_handles({{999999}}); }).find("names triangle 999999"), std::string::npos);
  EXPECT_TRUE(s.params().deformation.handles.empty());
}

TEST(SceneRealization, PositionOnlyEditsRebuildNothingAndUndoBitForBit) {
  Scene s(preset_scene_params("sphere-6"));
  const auto built = s.realization_ptr();
  const std::vector<Vec3> start = s.realization().positions();
  const TubeRealization& r = *built->tubes;
  // A station moved: its vertices move rigidly, the shared parts stay the same objects.
  const LayerTransform at = s.realization().layout.stations[1];
  const Vec3 to = Vec3(at.translate[0], at.translate[1], at.translate[2]) + Vec3(0, 0.3, 0);
  s.move_station(1, to);
  EXPECT_EQ(s.realization().tubes, built->tubes);
  EXPECT_EQ(s.realization().cover, built->cover);
  ASSERT_TRUE(s.params().tubes.layout);
  for (int v : r.stations[1].vertices) EXPECT_LT((s.realization().positions()[v] - start[v] - Vec3(0, 0.3, 0)).norm(), 1e-12);
  for (int v : r.stations[0].vertices) EXPECT_EQ(s.realization().positions()[v], start[v]);
  for (int v : r.layer_vertices[0]) EXPECT_EQ(s.realization().positions()[v], start[v]);
  // The same as placing the saved layout from scratch.
  TubeRealization fresh = r;
  set_tube_layout(fresh, *s.params().tubes.layout);
  EXPECT_EQ(fresh.realization.positions, s.realization().positions());
  // A layer dragged and a tube re-routed by a stroke: its via points come from the stroke.
  LayerTransform layer = s.realization().layout.layers[0];
  layer.translate[2] += 0.5;
  s.set_layer_transform(0, layer);
  s.reroute_tube(0, 1, {Vec3(0, 0, 0), Vec3(0.1, 0.5, 0), Vec3(0.2, 1, 0)});
  EXPECT_EQ(s.params().tubes.layout->tubes[1].via.size(), filter_stroke({Vec3(0, 0, 0), Vec3(0.1, 0.5, 0), Vec3(0.2, 1, 0)}).size());
  EXPECT_EQ(s.realization().tubes, built->tubes);
  s.measure_realization();
  expect_measured_topology(s);
  // Three edits, three undo steps, back to the built layout bit for bit.
  ASSERT_TRUE(s.undo());
  ASSERT_TRUE(s.undo());
  ASSERT_TRUE(s.undo());
  EXPECT_FALSE(s.params().tubes.layout);
  EXPECT_EQ(s.realization().positions(), start);
  EXPECT_EQ(s.realization().tubes, built->tubes);
  ASSERT_TRUE(s.redo());
  EXPECT_LT((s.realization().positions()[r.stations[1].vertices[0]] - start[r.stations[1].vertices[0]]).norm(), 0.31);

  // Laplacian: a layer transform is a back-substitution on the same factorisation.
  Scene l;
  l.set_realization(RealizationMode::laplacian);
  const auto connection = l.realization().connection;
  ASSERT_TRUE(connection);
  l.set_layer_transform(1, LayerTransform{{0.2, 0, 0}, {0, 0, 30}, 1});
  EXPECT_EQ(l.realization().connection, connection);
  const LayerPlacement placement =
      layer_placement(l.cover_base(), 2, l.params().layer_transforms, layer_spacing_radii(RealizationMode::laplacian, 0));
  const std::vector<Vec3> placed = placed_positions(l.cover().cover, l.cover_base(), placement);
  for (int v = 0; v < l.cover().cover.mesh.num_vertices(); ++v)
    if (connection->roles()[v] != ConnectionRole::smoothed) ASSERT_EQ(l.realization().positions()[v], placed[v]) << v;
  // A new threshold is a new constraint set: refactorised.
  l.set_connection_threshold(0.2);
  EXPECT_NE(l.realization().connection, connection);
}

TEST(SceneRealization, AStationDragIsOneUndoStep) {
  Scene s(preset_scene_params("torus-2-pair"));
  const std::vector<Vec3> start = s.realization().positions();
  const LayerTransform at = s.realization().layout.stations[0];
  s.begin_gesture();
  for (int i = 1; i <= 3; ++i) s.move_station(0, Vec3(at.translate[0], at.translate[1], at.translate[2] + 0.1 * i));
  s.end_gesture();
  EXPECT_NEAR(s.params().tubes.layout->stations[0].translate[2], at.translate[2] + 0.3, 1e-12);
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.realization().positions(), start);
  EXPECT_FALSE(s.can_undo());
}

TEST(SceneRealization, AStationMovedWhereItsTubesCannotFollowStopsShortWithANote) {
  // Issue 10's case through the scene: station 1 of torus-2-two-pairs 30% of the way towards
  // the middle of tube (0, 0). The router stops it short, the page gets one line saying so,
  // nothing crosses, and undo puts everything back bit for bit.
  Scene s(preset_scene_params("torus-2-two-pairs"));
  const std::vector<Vec3> start = s.realization().positions();
  const TubeRealization& r = *s.realization().tubes;
  const Vec3 middle = bcs_test::tube_middle(r, 0, 0, start);
  const LayerTransform at = s.realization().layout.stations[1];
  const Vec3 from(at.translate[0], at.translate[1], at.translate[2]);
  s.move_station(1, from + 0.3 * (middle - from));
  EXPECT_EQ(s.last_note().rfind("docking station 1 stopped at ", 0), 0u) << s.last_note();
  EXPECT_EQ(s.last_note().find('\n'), std::string::npos);
  EXPECT_EQ(count_self_intersections(s.realization().positions(), r.cover_mesh().triangles()), 0);
  bcs_test::expect_cover_topology(r.base.verified, s.realization().positions());
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.realization().positions(), start);
}

TEST(SceneRealization, DeformationHandlesMoveTheirRegionAndIdentityChangesNothing) {
  Scene s;
  s.set_realization(RealizationMode::laplacian);
  s.use_default_deformation_handles();
  const auto stage0 = s.realization_ptr();
  const RealizationStage& r0 = *stage0;
  ASSERT_EQ(s.params().deformation.handles.size(), 2u);  // one seed triangle per layer
  ASSERT_TRUE(r0.deformation);
  const double radius = bounds_of(s.cover_base().positions()).radius;
  for (size_t v = 0; v < r0.positions().size(); ++v) ASSERT_LT((r0.positions()[v] - r0.placed()[v]).norm(), 1e-9 * radius);
  const auto deformation = r0.deformation;
  HandleMotion m;
  m.translate = {0, 0, 0.4 * radius};
  s.set_handle_motion(0, m);
  EXPECT_EQ(s.realization().deformation, deformation);  // a re-solve, not a refactorisation
  const int face = s.params().deformation.handles[0][0];
  for (int v : s.cover().cover.mesh.triangle(face))
    EXPECT_LT((s.realization().positions()[v] - s.realization().placed()[v] - Vec3(0, 0, 0.4 * radius)).norm(), 1e-12);
  // A layer moved under the handles: the same factorisation deforms the new rest pose.
  s.set_layer_transform(0, LayerTransform{{0, 0.3, 0}, {0, 0, 0}, 1});
  EXPECT_EQ(s.realization().deformation, deformation);
  s.measure_realization();
  expect_measured_topology(s);
  ASSERT_TRUE(s.undo());  // the layer
  ASSERT_TRUE(s.undo());  // the motion
  for (size_t v = 0; v < r0.positions().size(); ++v)
    ASSERT_LT((s.realization().positions()[v] - s.realization().placed()[v]).norm(), 1e-9 * radius);
  // Handles name cover faces: a new field (so a new cover) drops them.
  s.set_holonomy(0, 0);
  EXPECT_TRUE(s.params().deformation.handles.empty());
}

TEST(SceneRealization, JsonRoundTripOfEveryRealizationParameter) {
  SceneParams p = preset_scene_params("torus-cut-b");
  p.connection_threshold = 0.25;
  p.explode = 0.5;
  p.layer_transforms = {LayerTransform{{0, 0, 1}, {0, 90, 0}, 2}};
  p.tubes.routing_rounds = 3;
  TubeLayout layout;
  layout.layers = {LayerTransform{{1, 2, 3}, {10, 20, 30}, 1}, LayerTransform{}};
  layout.stations = {LayerTransform{{0, 0, 0.5}, {0, 0, 0}, 0.3}, LayerTransform{{0, 0, -0.5}, {0, 0, 0}, 0.3}};
  layout.tubes.assign(4, TubePath{});
  layout.tubes[2] = {0.1, 0.2, {Vec3(1, 0, 0), Vec3(0.5, 0.25, 0.125)}};
  p.tubes.layout = layout;
  p.deformation = {{{1, 2}, {300}}, {HandleMotion{{0, 0, 1}, {0, 45, 0}}, HandleMotion{}}};
  const SceneParams back = scene_from_json(scene_to_json(p));
  EXPECT_EQ(realization_params(back), realization_params(p));
  EXPECT_EQ(back.tubes.groups, preset_scene_params("torus-cut-b").tubes.groups);
  EXPECT_EQ(back.holonomy, p.holonomy);
  // Unset parts are not written (short links), and bad ones are refused with the key.
  const std::string plain = scene_to_json(default_scene_params());
  EXPECT_EQ(plain.find("\"tubes\""), std::string::npos);
  EXPECT_EQ(plain.find("\"deformation\""), std::string::npos);
  const std::string head = R"({"schema":1,"mesh":{"kind":"primitive","name":"torus","faces":1200},"N":2,"field":{"mode":"smoothest","singularities":[]},)";
  EXPECT_EQ(error_of([&] { scene_from_json(head + R"("realization":{"deformation":{"handles":[[1]],"motions":[]}}})"); }),
            "scene: realization.deformation has 0 motions for 1 handles (give one per handle)");
  EXPECT_EQ(error_of([&] { scene_from_json(head + R"("realization":{"tubes":{"groups":"near"}}})"); }),
            "scene: realization.tubes.groups has the wrong type");
  EXPECT_EQ(error_of([&] { scene_from_json(head + R"("realization":{"mode":"exploded"}})"); }),
            "scene: realization.mode must be colocated, stacked, laplacian or tubes, got 'exploded'");
  // A saved layout is the scene's layout when it loads.
  SceneParams moved = preset_scene_params("torus-2-pair");
  Scene a(moved);
  a.move_station(0, Vec3(0.1, 0.2, 0.3));
  Scene b(scene_from_json(scene_to_json(a.params())));
  EXPECT_EQ(b.realization().positions(), a.realization().positions());
}

TEST(SceneRealization, StaleLayoutsAndGroupsAreDroppedAndMovedMembersStayInTheirGroup) {
  Scene s(preset_scene_params("torus-cut-a"));
  const auto groups = s.params().tubes.groups;
  s.move_station(0, Vec3(0, 0, 1));
  ASSERT_TRUE(s.params().tubes.layout);
  // A member dragged to a free neighbour: the field changed, so the layout no longer fits;
  // the group follows its member.
  const int from = groups[0][0];
  int to = -1;
  for (int h : s.input_mesh().outgoing_halfedges(from))
    if (k_at(s.params().singularities, s.input_mesh().head(h)) == 0) to = s.input_mesh().head(h);
  ASSERT_GE(to, 0);
  s.move_singularity(from, to);
  EXPECT_FALSE(s.params().tubes.layout);
  EXPECT_EQ(s.params().tubes.groups[0][0], to);
  EXPECT_EQ(s.params().tubes.groups[1], groups[1]);
  s.measure_realization();
  expect_measured_topology(s);
}

TEST(SceneRealization, MeasuringIsAJobOfItsOwnInSteps) {
  Scene s(preset_scene_params("torus-2-pair"));
  std::unique_ptr<SceneJob> job = s.make_job([](Scene& sc) { sc.measure_realization(); });
  ASSERT_TRUE(job);
  EXPECT_FALSE(s.realization().measured());
  std::vector<std::string> names;
  while (!job->done()) {
    names.push_back(job->step_name());
    job->step();
  }
  s.finish(*job);
  EXPECT_TRUE(s.realization().measured());
  EXPECT_FALSE(s.can_undo());  // no undo step
  EXPECT_EQ(names.front(), "measuring the realization: closed, manifold, genus");
  // The lifted indices in parts (core/realize/realized_field.h; how many share a step
  // depends on the time they take), in order from the first, then the count.
  const std::vector<std::string> parts = {"the frames", "the lifted field", "the transport", "the angle defects", "the matching"};
  size_t i = 1, part = 0;
  for (; i < names.size() && names[i].rfind("measuring the realization: lifted indices, ", 0) == 0; ++i) {
    const std::string name = names[i].substr(43);
    while (part < parts.size() && parts[part] != name) ++part;
    EXPECT_LT(part, parts.size()) << names[i] << " is not a part, or out of order";
    EXPECT_TRUE(i > 1 || name == parts[0]) << names[i];
  }
  EXPECT_GT(i, 1u);
  ASSERT_LT(i, names.size());
  EXPECT_EQ(names[i], "counting self-intersections");
  const RealizationCheck& check = *s.realization().check;
  EXPECT_EQ(check.lifts_checked, s.realization().cover->cover.mesh.num_vertices());  // the tubes' refined cover
  EXPECT_EQ(check.wrong_lifted_indices, 0);
  EXPECT_EQ(s.make_job([](Scene& sc) { sc.measure_realization(); }), nullptr);  // measured already


  // Building tubes in a job runs the tube base, its verification and the routing as steps.
  Scene t;
  job = t.make_job([](Scene& sc) { sc.apply(preset_scene_params("sphere-4")); });
  names.clear();
  while (!job->done()) {
    names.push_back(job->step_name());
    job->step();
  }
  t.finish(*job);
  for (const char* step : {"tubes: refining the base round each docking station",
                           "tubes: verifying the refined cover: lifted indices", "tubes: routing round what they cross (round 1)"})
    EXPECT_NE(std::find(names.begin(), names.end(), step), names.end()) << step;
  EXPECT_EQ(t.realization().mode, RealizationMode::tubes);
}
