#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/mesh/io/mesh_io.h"
#include "core/mesh/repair/require_closed_manifold.h"
#include "core/realize/layer_placement.h"
#include "core/scene/base64.h"
#include "core/scene/cover_export.h"
#include "core/scene/scene.h"
#include "tests/core/error_message.h"

#include <algorithm>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>

using namespace bcs;

namespace {
int chi_of(const SurfaceMesh& m) { return m.num_vertices() - m.num_edges() + m.num_faces(); }

using bcs_test::message_of;
}  // namespace

TEST(Scene, DefaultSceneIsAGenusTwoCoverOfTheTorus) {
  Scene s;  // a scene holds only verified covers: it throws otherwise
  EXPECT_EQ(s.params().N, 2);
  EXPECT_EQ(s.input_mesh().euler_characteristic(), 0);
  EXPECT_EQ(s.params().singularities.size(), 2u);
  const CoverReport& r = s.cover().report;
  EXPECT_EQ(r.chi_cover, -2);  // sanity table: torus, N = 2, (+1, -1)
  // Riemann-Hurwitz from the cover mesh itself: 2 x 0 - 2 x (2 - gcd(1, 2)) = -2.
  EXPECT_EQ(chi_of(s.cover().cover.mesh), -2);
  ASSERT_TRUE(r.genus.has_value());
  EXPECT_EQ(*r.genus, 2);
}

TEST(Scene, EditsUndoRedoAndFailedEditsKeepTheScene) {
  Scene s;
  const int mesh_rev = s.mesh_revision();
  const auto before = s.params().singularities;
  s.set_n(4);
  EXPECT_EQ(s.params().N, 4);
  // Changing N keeps the indices (+-1/2 become k = +-2 of N = 4): chi = 0 - 2 (4 - gcd(2, 4)).
  EXPECT_EQ(s.params().singularities[0].k * s.params().singularities[1].k, -4);
  EXPECT_EQ(s.cover().report.chi_cover, -4);
  EXPECT_EQ(s.mesh_revision(), mesh_rev);    // the mesh was not reloaded
  const int v = s.params().singularities[0].vertex;
  s.move_singularity(v, s.input_mesh().head(s.input_mesh().vertex_halfedge(v)));
  EXPECT_EQ(s.cover().report.chi_cover, -4);
  const auto params = s.params();
  const int rev = s.revision();
  EXPECT_THROW(s.move_singularity(99999, 3), FieldError);
  EXPECT_THROW(s.set_holonomy(7, 1), FieldError);
  EXPECT_THROW(s.edit([](SceneParams& p) { p.singularities.push_back({5, 3}); }), FieldError);  // wrong sum
  EXPECT_EQ(s.revision(), rev);
  EXPECT_EQ(s.params().singularities, params.singularities);
  ASSERT_TRUE(s.undo());  // the move
  ASSERT_TRUE(s.undo());  // N 4 -> 2
  EXPECT_EQ(s.params().N, 2);
  EXPECT_EQ(s.params().singularities, before);
  EXPECT_FALSE(s.undo());
  ASSERT_TRUE(s.redo());
  EXPECT_EQ(s.params().N, 4);
}

TEST(Scene, JsonRoundTripAndBadJson) {
  Scene s;
  s.set_n(3);
  s.add_pair(10, 500);
  s.set_holonomy(0, 1);
  const std::string json = scene_to_json(s.params());
  Scene t(scene_from_json(json));
  EXPECT_EQ(t.params().N, 3);
  EXPECT_EQ(t.params().singularities, s.params().singularities);
  EXPECT_EQ(t.cover().report.chi_cover, s.cover().report.chi_cover);
  EXPECT_EQ(t.field().analysis.holonomy, s.field().analysis.holonomy);
  EXPECT_EQ(scene_to_json(t.params()), json);
  for (const char* bad : {"", "{", "[]", "{\"schema\":2}", "{\"schema\":1}",
                          "{\"schema\":1,\"mesh\":{\"kind\":\"x\",\"name\":\"y\"},\"N\":2,\"field\":{}}",
                          "{\"schema\":1,\"mesh\":{\"kind\":\"primitive\",\"name\":\"torus\",\"faces\":100},\"N\":0,\"field\":{}}"}) {
    EXPECT_THROW(scene_from_json(bad), Error) << bad;
  }
}

TEST(Scene, UserFileMeshAndSmoothestMode) {
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  SceneParams p;
  p.mesh = {MeshSourceKind::file, "tet.obj", 0, std::make_shared<const std::string>(obj)};
  p.N = 1;
  p.field_mode = FieldMode::smoothest;
  Scene s(p);
  EXPECT_EQ(s.field().analysis.sum_k, 2);
  EXPECT_EQ(chi_of(s.cover().cover.mesh), 2);  // N = 1: the cover is the tetrahedron again
  s.set_field_mode(FieldMode::prescribed);  // continues from the measured singularities
  EXPECT_EQ(s.params().singularities, s.field().analysis.singularities);
  // A broken file is refused and the scene stays.
  EXPECT_THROW(s.edit([](SceneParams& q) { q.mesh = {MeshSourceKind::file, "x.obj", 0, std::make_shared<const std::string>("v 0 0\n")}; }), Error);
  EXPECT_EQ(s.params().mesh.name, "tet.obj");
}

TEST(Scene, BinaryMeshFileSurvivesTheSceneJson) {
  std::ifstream f(std::string(BCS_TEST_DATA_DIR) + "/genus1_bob_small.ply", std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  SceneParams p;
  p.mesh = {MeshSourceKind::file, "bob.ply", 0, std::make_shared<const std::string>(ss.str())};
  p.N = 2;
  p.singularities = {{3, 1}, {100, -1}};
  Scene s(p);
  const std::string json = scene_to_json(s.params());
  const SceneParams back = scene_from_json(json);
  ASSERT_TRUE(back.mesh.data);
  EXPECT_EQ(*back.mesh.data, ss.str());
  Scene t(back);
  EXPECT_EQ(t.cover().report.chi_cover, s.cover().report.chi_cover);
  EXPECT_EQ(base64_decode(base64_encode("ab")), "ab");
  EXPECT_EQ(base64_encode("abc"), "YWJj");
  EXPECT_EQ(base64_encode("a"), "YQ==");
  EXPECT_THROW(base64_decode("YQ="), Error);
  EXPECT_THROW(base64_decode("Y*=="), Error);
}

namespace {
// An essential edge whose replacement by the other two edges of one of its faces is allowed
// (no singular vertex of that face loses its last essential edge).
std::optional<CutGraphEdit> allowed_edge_by_two(const Scene& s) {
  const SurfaceMesh& m = s.cover_base();
  for (int e : essential_cut_graph_edges(s.cover().cut)) {
    for (int h : {m.edge_halfedge(e), m.twin(m.edge_halfedge(e))}) {
      const CutGraphEdit edit{CutGraphEditKind::replace_edge_by_two, e, SurfaceMesh::face_of(h)};
      try {
        apply_cut_graph_edit(m, s.cover().cut, s.cover().safe.k, edit);
        return edit;
      } catch (const CoverError&) {
      }
    }
  }
  return std::nullopt;
}
}  // namespace

TEST(Scene, CutGraphEditsKeepTheTopologyUndoAndSurviveTheJson) {
  Scene s;
  s.set_n(3);
  s.add_pair(10, 500);
  const auto essential_before = essential_cut_graph_edges(s.cover().cut);
  const CoverTopology topology = topology_of(s.cover().report);
  const auto edit = allowed_edge_by_two(s);
  ASSERT_TRUE(edit.has_value());
  s.edit_cut_graph(*edit);
  EXPECT_EQ(s.params().cut_edits.size(), 1u);
  EXPECT_EQ(s.cover().cut.layer_gap[edit->edge], 0);  // the edge left the essential cut graph
  EXPECT_NE(essential_cut_graph_edges(s.cover().cut), essential_before);
  EXPECT_TRUE(topology_of(s.cover().report) == topology);
  EXPECT_EQ(chi_of(s.cover().cover.mesh), topology.chi);

  // The click form: next to the (now free) edge, whose face's other two edges carry the same gap.
  s.edit_cut_graph_at(edit->face, edit->edge);
  EXPECT_EQ(s.params().cut_edits.back().kind, CutGraphEditKind::replace_two_by_third);
  EXPECT_EQ(essential_cut_graph_edges(s.cover().cut), essential_before);
  EXPECT_TRUE(topology_of(s.cover().report) == topology);

  // A saved scene reopens with the same cut graph.
  s.undo();
  const std::string json = scene_to_json(s.params());
  EXPECT_NE(json.find("\"cut_edits\":[[\"edge_by_two\""), std::string::npos) << json;
  Scene t(scene_from_json(json));
  EXPECT_EQ(t.cover().cut.layer_gap, s.cover().cut.layer_gap);
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(essential_cut_graph_edges(s.cover().cut), essential_before);

  // A click where nothing fits, and an edit that does not fit, are refused and change nothing.
  const int rev = s.revision();
  const SurfaceMesh& m = s.cover_base();  // valid until the next successful edit
  int free_face = -1, free_edge = -1;
  for (int f = 0; f < m.num_faces() && free_face < 0; ++f) {
    int essential = 0;
    for (int i = 0; i < 3; ++i) essential += s.cover().cut.layer_gap[m.edge(SurfaceMesh::halfedge(f, i))] != 0;
    if (essential == 0) free_face = f, free_edge = m.edge(SurfaceMesh::halfedge(f, 0));
  }
  ASSERT_GE(free_face, 0);
  EXPECT_THROW(s.edit_cut_graph_at(free_face, free_edge), CoverError);
  EXPECT_THROW(s.edit_cut_graph({CutGraphEditKind::replace_edge_by_two, free_edge, free_face}), CoverError);
  EXPECT_EQ(s.revision(), rev);
  EXPECT_THROW(scene_from_json(R"({"schema":1,"mesh":{"kind":"primitive","name":"torus","faces":1200},"N":2,"field":{"mode":"smoothest","singularities":[]},"cut_edits":[["sideways",1,2]]})"),
               Error);

  // A field edit drops the edits (they named edges of the old cut graph).
  s.edit_cut_graph(*allowed_edge_by_two(s));
  const SurfaceMesh& read = s.input_mesh();  // the mesh stage outlives cover edits
  int to = -1;
  for (int h : read.outgoing_halfedges(10))
    if (k_at(s.params().singularities, read.head(h)) == 0) to = read.head(h);
  s.move_singularity(10, to);
  EXPECT_TRUE(s.params().cut_edits.empty());
}

TEST(SceneJob, StagedEditsRunInStepsAndCommitLikeTheDirectOnes) {
  Scene direct, staged;
  direct.set_field_mode(FieldMode::smoothest);
  std::unique_ptr<SceneJob> job = staged.make_job([](Scene& s) { s.set_field_mode(FieldMode::smoothest); });
  ASSERT_TRUE(job);
  EXPECT_EQ(staged.params().field_mode, FieldMode::prescribed);  // nothing committed yet
  double last = -1;
  std::vector<std::string> stages;
  while (!job->done()) {
    EXPECT_GE(job->progress(), last);
    last = job->progress();
    stages.push_back(job->step_name());
    job->step();
  }
  EXPECT_EQ(job->progress(), 1.0);
  // A factorisation, at least two smoothest iterations, then the four cover steps.
  EXPECT_GE(job->steps_run(), 1 + 2 + 4);
  EXPECT_NE(std::find_if(stages.begin(), stages.end(), [](const std::string& s) { return s.find("iteration 2") != std::string::npos; }),
            stages.end());
  // The cover's last step, then the realization's (colocated: the layers placed).
  ASSERT_GE(stages.size(), 2u);
  EXPECT_EQ(stages[stages.size() - 2], "verifying the cover: lifted indices");
  EXPECT_EQ(stages.back(), "placing the realization");
  staged.finish(*job);
  EXPECT_EQ(staged.params().field_mode, FieldMode::smoothest);
  EXPECT_EQ(staged.field().field.angle, direct.field().field.angle);
  EXPECT_EQ(staged.cover().report.chi_cover, direct.cover().report.chi_cover);
  ASSERT_TRUE(staged.can_undo());

  // Undo staged too: the history moves only when the job is finished.
  job = staged.make_job([](Scene& s) { s.undo(); });
  ASSERT_TRUE(job);
  EXPECT_TRUE(staged.can_undo());
  staged.finish(*job);
  EXPECT_FALSE(staged.can_undo());
  EXPECT_TRUE(staged.can_redo());
  EXPECT_EQ(staged.params().field_mode, FieldMode::prescribed);
  EXPECT_EQ(staged.make_job([](Scene& s) { s.undo(); }), nullptr);  // nothing to undo: no job
}

// Issue 12 (no step blocks the page long): a new mesh is checked one validation check per
// step, then made into halfedges in a step of its own; a mesh the gate refuses is refused
// with the gate's line, at the step after the last check, and the scene stays. The field
// solver's set-up is split the same way.
TEST(SceneJob, AMeshIsCheckedOneCheckPerStep) {
  const auto read = [](const std::string& file) {
    std::ifstream f(std::string(BCS_TEST_DATA_DIR) + "/" + file, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return std::make_shared<const std::string>(ss.str());
  };
  Scene s;
  std::unique_ptr<SceneJob> job = s.make_job([&](Scene& sc) { sc.set_mesh({MeshSourceKind::file, "eight.off", 0, read("genus2_eight.off")}); });
  ASSERT_TRUE(job);
  std::vector<std::string> checks, names;
  while (!job->done()) {
    const std::string name = job->step_name();
    if (name.starts_with("checking the mesh: ")) checks.push_back(name.substr(19));
    names.push_back(name);
    job->step();
  }
  // After the checks and the generators, the field solver's set-up is three steps before its
  // factorisation (whose ordering and analysis are units of their own: SteppedLDLT's test).
  // The generators in four pieces (SteppedHomology), then the solver's set-up.
  const auto first = std::find(names.begin(), names.end(), "finding the homology generators: checks");
  ASSERT_GE(names.end() - first, 4);
  EXPECT_EQ(first[1], "finding the homology generators: the face tree");
  EXPECT_EQ(first[2], "finding the homology generators: the vertex tree");
  const auto at = first + 3;
  EXPECT_EQ(at[0], "finding the homology generators: the loops");
  ASSERT_GE(names.end() - at, 5);
  EXPECT_EQ(at[1], "measuring the surface: frames, angles, transport");
  EXPECT_EQ(at[2], "assembling the surface's Laplacian: constraints");
  EXPECT_EQ(at[3], "assembling the surface's Laplacian: the product");
  EXPECT_EQ(at[4], "factorising the surface's Laplacian (0%)");
  EXPECT_EQ(checks, (std::vector<std::string>{"edges", "vertices and faces", "duplicate faces", "components",
                                              "vertices per component", "boundary and non-manifold edges",
                                              "pinch vertices", "orientation", "Euler characteristic and genus",
                                              "building its halfedges"}));
  s.finish(*job);
  EXPECT_EQ(s.input_mesh().euler_characteristic(), -2);

  const int rev = s.revision();
  const auto pinch = read("bad_nonmanifold_vertex_hourglass_ico.obj");
  job = s.make_job([&](Scene& sc) { sc.set_mesh({MeshSourceKind::file, "hourglass.obj", 0, pinch}); });
  std::string refusal;
  int steps = 0;
  try {
    while (!job->done()) {
      job->step();
      ++steps;
    }
  } catch (const MeshError& e) {
    refusal = e.what();
  }
  EXPECT_EQ(steps, 10);  // reading, the nine checks; the gate's step throws
  EXPECT_EQ(refusal, closed_manifold_problem(validate(read_mesh(std::string(BCS_TEST_DATA_DIR) + "/bad_nonmanifold_vertex_hourglass_ico.obj"))));
  EXPECT_NE(refusal.find("non-manifold vert"), std::string::npos) << refusal;
  EXPECT_EQ(s.revision(), rev);
  EXPECT_EQ(s.input_mesh().euler_characteristic(), -2);

  const TriangleSoup empty;
  SteppedValidation v(empty);
  EXPECT_THROW(v.report(), InternalError);  // read before its last check ran
}

TEST(SceneJob, BadArgumentsFailAtOnceFailedStepsAndStaleJobsKeepTheScene) {
  Scene s;
  EXPECT_THROW(s.make_job([](Scene& sc) { sc.set_holonomy(9, 1); }), FieldError);
  const int rev = s.revision();
  // Indices that do not sum to N chi: the field step throws, the scene stays.
  std::unique_ptr<SceneJob> bad = s.make_job([](Scene& sc) { sc.edit([](SceneParams& p) { p.singularities = {{0, 1}}; }); });
  ASSERT_TRUE(bad);
  EXPECT_THROW(s.finish(*bad), FieldError);
  EXPECT_EQ(s.revision(), rev);
  // A job made stale by an edit committed meanwhile is refused when finished.
  std::unique_ptr<SceneJob> stale = s.make_job([](Scene& sc) { sc.set_n(3); });
  stale->step();
  s.set_n(4);
  EXPECT_THROW(s.finish(*stale), Error);
  EXPECT_EQ(s.params().N, 4);
}

TEST(Scene, AGestureIsOneUndoStep) {
  Scene s;
  const auto start = s.params().singularities;
  const SurfaceMesh& m = s.input_mesh();
  int v = start[0].vertex;
  s.begin_gesture();
  for (int i = 0; i < 3; ++i) {  // three moves along a path of neighbours
    int to = -1;
    for (int h : m.outgoing_halfedges(v))
      if (k_at(s.params().singularities, m.head(h)) == 0 && m.head(h) != start[0].vertex) to = m.head(h);
    s.move_singularity(v, to);
    v = to;
  }
  s.end_gesture();
  EXPECT_NE(s.params().singularities, start);
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.params().singularities, start);
  EXPECT_FALSE(s.can_undo());
  // A gesture that changes nothing leaves no step.
  s.begin_gesture();
  s.end_gesture();
  EXPECT_FALSE(s.can_undo());
  EXPECT_TRUE(s.can_redo());
  // Nor does one that moves away and back (a cancelled drag puts the singularity back).
  const int from = s.params().singularities[0].vertex;
  int to = -1;
  for (int h : m.outgoing_halfedges(from))
    if (k_at(s.params().singularities, m.head(h)) == 0) to = m.head(h);
  s.begin_gesture();
  s.move_singularity(from, to);
  EXPECT_NE(s.params().singularities, start);
  s.move_singularity(to, from);
  s.end_gesture();
  EXPECT_EQ(s.params().singularities, start);
  EXPECT_FALSE(s.can_undo());
}

TEST(Scene, ChangingNSaysHowTheIndicesWereRescaled) {
  Scene s;  // +-1/2 on the torus
  EXPECT_EQ(s.set_n(4), "N 2 -> 4: every index kept");
  EXPECT_EQ(s.params().N, 4);
  const std::string to3 = s.set_n(3);  // from the design (N 2), not from N 4
  EXPECT_EQ(to3.rfind("N 2 -> 3: 2 indices rounded to the nearest k/3 (vertex ", 0), 0u) << to3;
  EXPECT_NE(to3.find(": +1/2 -> +2/3"), std::string::npos) << to3;
  EXPECT_NE(to3.find(": -1/2 -> -2/3"), std::string::npos) << to3;
  EXPECT_EQ(s.field_design_note(), to3);
  EXPECT_EQ(s.last_note(), to3);  // rounded: the page says so
  EXPECT_EQ(s.set_n(2), "N 2 -> 2: every index kept");
  EXPECT_EQ(s.last_note(), "");  // nothing rounded: nothing to say
  EXPECT_EQ(s.field_design_note(), "");  // back at the design's N
  s.set_field_mode(FieldMode::smoothest);
  EXPECT_EQ(s.set_n(3), "");  // the smoothest field has no chosen singularities to rescale
  EXPECT_EQ(s.params().N, 3);
}

// Issue 13, defect 9: 2 -> 3 -> 4 -> 6 ended at +-5/6 (cover chi -10), 2 -> 6 at +-1/2 (chi -6).
TEST(Scene, ChangingNDependsOnlyOnTheDesignAndTheLastN) {
  const std::vector<std::vector<int>> paths = {{6}, {3, 4, 6}, {4, 3, 6}, {5, 2, 6}, {3, 6, 12, 6}};
  std::optional<SceneParams> first;
  const SingularitySet design = Scene().params().singularities;
  for (const auto& path : paths) {
    Scene s;
    for (int N : path) s.set_n(N);
    SCOPED_TRACE("path ending " + std::to_string(path.size()) + " long, first " + std::to_string(path[0]));
    const SceneParams& p = s.params();
    ASSERT_EQ(p.singularities.size(), 2u);
    for (size_t i = 0; i < 2; ++i) {  // same vertices, same order, index still +-1/2
      EXPECT_EQ(p.singularities[i].vertex, design[i].vertex);
      EXPECT_EQ(p.singularities[i].k, 3 * design[i].k);
    }
    EXPECT_EQ(s.cover().report.chi_cover, -6);  // 6 x 0 - 2 (6 - gcd(3, 6))
    ASSERT_TRUE(p.design.has_value());
    EXPECT_EQ(p.design->N, 2);
    EXPECT_EQ(p.design->singularities, design);
    EXPECT_EQ(s.field_design_note(), "N 2 -> 6: every index kept");
    if (!first) first = p;
    EXPECT_EQ(scene_to_json(p), scene_to_json(*first));
  }
  // A scene file carries the design: reopened at N 3, N 6 is still the design's.
  Scene a;
  a.set_n(3);
  Scene b(scene_from_json(scene_to_json(a.params())));
  b.set_n(6);
  EXPECT_EQ(b.params().singularities, first->singularities);
  // Placing a singularity makes the current set the design.
  const int v = b.params().singularities[0].vertex;
  b.move_singularity(v, b.input_mesh().head(b.input_mesh().vertex_halfedge(v)));
  EXPECT_FALSE(b.params().design.has_value());
  EXPECT_EQ(b.field_design_note(), "");
  ASSERT_TRUE(b.undo());
  EXPECT_TRUE(b.params().design.has_value());
}

TEST(Scene, TheLayerLayoutIsWrittenAsRealizationAndTheOldLayersKeyStillReads) {
  SceneParams p = default_scene_params();
  p.realization = RealizationMode::stacked;
  p.explode = 0.5;
  p.layer_transforms = {LayerTransform{{0, 0, 1}, {0, 90, 0}, 2}};
  const std::string json = scene_to_json(p);
  EXPECT_NE(json.find(R"("realization":{"explode":0.5,"mode":"stacked")"), std::string::npos) << json;
  EXPECT_EQ(json.find("\"layers\""), std::string::npos) << json;
  const SceneParams back = scene_from_json(json);
  EXPECT_EQ(back.realization, RealizationMode::stacked);
  EXPECT_EQ(back.explode, 0.5);
  ASSERT_EQ(back.layer_transforms.size(), 1u);
  EXPECT_EQ(back.layer_transforms[0].rotate_deg[1], 90);

  // A file saved before the realization key (schema 1, "layers" object, as ?scene= links carry it).
  const std::string old_format =
      R"({"schema":1,"mesh":{"kind":"primitive","name":"torus","faces":1200},"N":2,)"
      R"("field":{"mode":"prescribed","singularities":[[0,1],[300,-1]],"holonomy":[]},"seed_face":-1,"cut_edits":[],)"
      R"("layers":{"mode":"stacked","explode":0.25,"transforms":[{"t":[1,2,3],"r":[0,0,45],"s":0.5}]}})";
  const SceneParams old = scene_from_json(old_format);
  EXPECT_EQ(old.realization, RealizationMode::stacked);
  EXPECT_EQ(old.explode, 0.25);
  ASSERT_EQ(old.layer_transforms.size(), 1u);
  EXPECT_EQ(old.layer_transforms[0].translate, (std::array<double, 3>{1, 2, 3}));
  EXPECT_EQ(old.layer_transforms[0].scale, 0.5);
  EXPECT_EQ(old.singularities, (SingularitySet{{0, 1}, {300, -1}}));
  Scene t(old);
  EXPECT_EQ(t.cover().report.chi_cover, -2);
  EXPECT_NE(scene_to_json(t.params()).find(R"("realization":{"explode":0.25,"mode":"stacked")"), std::string::npos);
}

TEST(Scene, ModeNamesOutsideTheirTablesAreRefusedWithTheAcceptedOnes) {
  const auto message = [](const std::string& json) { return message_of([&] { scene_from_json(json); }); };
  const std::string head = R"({"schema":1,"mesh":{"kind":"primitive","name":"torus","faces":1200},"N":2,)";
  const std::string smoothest = R"("field":{"mode":"smoothest","singularities":[]})";
  // Every realization mode reads, from the realization key and the older layers key.
  EXPECT_EQ(message(head + smoothest + R"(,"realization":{"mode":"laplacian"}})"), "");
  EXPECT_EQ(scene_from_json(head + smoothest + R"(,"layers":{"mode":"tubes"}})").realization, RealizationMode::tubes);
  EXPECT_EQ(message(head + smoothest + R"(,"layers":{"mode":"exploded"}})"),
            "scene: layers.mode must be colocated, stacked, laplacian or tubes, got 'exploded'");
  EXPECT_EQ(message(head + R"("field":{"mode":"designed","singularities":[]}})"),
            "scene: field.mode must be prescribed or smoothest, got 'designed'");
  EXPECT_EQ(message(head + smoothest + R"(,"cut_edits":[["edgeByTwo",1,2]]})"),
            "scene: cut_edits kind must be edge_by_two or two_by_third, got 'edgeByTwo'");
  EXPECT_EQ(message(R"({"schema":1,"mesh":{"kind":"url","name":"x"},"N":2,)" + smoothest + "}"),
            "scene: mesh.kind must be primitive, sample or file, got 'url'");
  EXPECT_EQ(parse_scene_realization_mode("stacked", "layout"), RealizationMode::stacked);
  EXPECT_THROW(parse_scene_realization_mode("laplacian", "layout"), Error);
}

TEST(Scene, ASampleArrivesWithItsBytesInTheMeshSource) {
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  Scene s;
  try {
    s.set_mesh({MeshSourceKind::sample, "tet.obj", 0, nullptr});
    ADD_FAILURE() << "a sample without its bytes was accepted";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "the sample mesh 'tet.obj' was not provided to the scene");
  }
  EXPECT_EQ(s.params().mesh.kind, MeshSourceKind::primitive);
  s.set_mesh({MeshSourceKind::sample, "tet.obj", 0, std::make_shared<const std::string>(obj)});
  EXPECT_EQ(s.input_mesh().num_vertices(), 4);
  EXPECT_EQ(s.params().mesh.kind, MeshSourceKind::sample);
  // The sample's bytes are kept for undo/redo but not written: the app fetches samples by name.
  EXPECT_EQ(scene_to_json(s.params()).find("data_base64"), std::string::npos);
  ASSERT_TRUE(s.undo());
  ASSERT_TRUE(s.redo());
  EXPECT_EQ(s.input_mesh().num_vertices(), 4);
}

TEST(SceneJob, AJobCarriesOneEditAndTheThreeMeshesHaveTheirOwnNames) {
  Scene s;
  const int rev = s.revision();
  EXPECT_THROW(s.make_job([](Scene& sc) { sc.set_n(3); sc.set_n(4); }), InternalError);
  EXPECT_EQ(s.revision(), rev);
  std::unique_ptr<SceneJob> job = s.make_job([](Scene& sc) { sc.set_n(3); });  // capture ended cleanly
  ASSERT_TRUE(job);
  s.finish(*job);
  EXPECT_EQ(s.params().N, 3);
  s.set_n(2);  // direct edits commit at once again
  EXPECT_EQ(s.params().N, 2);
  // The default pair (two vertices far apart) needs no refinement: the field mesh is the input
  // mesh. The cover base has the faces of one layer of the cover.
  EXPECT_EQ(s.field_mesh().num_faces(), s.input_mesh().num_faces());
  EXPECT_EQ(s.cover_base().num_faces() * s.params().N, s.cover().cover.mesh.num_faces());
  EXPECT_EQ(&s.cover_base(), &s.cover().safe.mesh);
}

// Issue 13, defect 6: the page offers the repair a refusal suggests, as data; the CLI keeps
// its option in the message.
TEST(Scene, AMeshARepairFixesIsRefusedWithThatRepairAsDataAndOpensWithIt) {
  const std::string open_tet = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\n";
  Scene s;
  const int rev = s.revision();
  MeshSource src{MeshSourceKind::file, "open.obj", 0, std::make_shared<const std::string>(open_tet)};
  try {
    s.set_mesh(src);
    FAIL() << "an open mesh was accepted";
  } catch (const RepairableMeshError& e) {
    EXPECT_EQ(std::string(e.what()),
              "mesh has 1 boundary loop (3 edges): branched covers need a closed surface; add --fill-holes");
    EXPECT_EQ(e.problem.what, "mesh has 1 boundary loop (3 edges): branched covers need a closed surface");
    ASSERT_TRUE(e.problem.repair.has_value());
    EXPECT_EQ(*e.problem.repair, RepairKind::fill_holes);
    EXPECT_EQ(e.problem.repair_label, "Fill 1 hole and open");
    repair_enabled(src.repairs, *e.problem.repair) = true;
  }
  EXPECT_EQ(s.revision(), rev);  // refused: the scene stays
  s.set_mesh(src);
  EXPECT_EQ(s.input_mesh().num_faces(), 4);
  EXPECT_EQ(s.input_mesh().euler_characteristic(), 2);
  ASSERT_EQ(s.mesh().repairs.size(), 1u);
  EXPECT_EQ(s.mesh().repairs[0].name, "fill-holes");
  const std::string json = scene_to_json(s.params());
  EXPECT_NE(json.find(R"("repairs":["fill-holes"])"), std::string::npos) << json;
  EXPECT_TRUE(scene_from_json(json).mesh.repairs.fill_holes);
}

// Issue 13, defect 10: the cover file "as shown" carries the layout on screen.
TEST(Scene, TheCoverSoupAsShownIsPlacedByTheLayerLayoutAndExactIsColocated) {
  Scene s;
  s.edit([](SceneParams& p) {
    p.realization = RealizationMode::stacked;
    p.layer_transforms = {LayerTransform{}, LayerTransform{{1, 0, 0}, {0, 0, 0}, 1}};
  });
  const BranchedCover& c = s.cover().cover;
  const SurfaceMesh& base = s.cover_base();
  const TriangleSoup exact = scene_cover_soup(s, CoverPositions::exact);
  const TriangleSoup shown = scene_cover_soup(s, CoverPositions::shown);
  EXPECT_EQ(exact.triangles, c.mesh.triangles());
  EXPECT_EQ(shown.triangles, c.mesh.triangles());
  const double spacing = layer_spacing_radii(RealizationMode::stacked, 0) * bounds_of(base.positions()).radius;
  EXPECT_EQ(spacing, 1.5 * bounds_of(base.positions()).radius);
  const VertexLayers layers = vertex_layers(c);
  int checked[2] = {0, 0};
  for (int v = 0; v < c.mesh.num_vertices(); ++v) {
    const Vec3 b = base.position(c.base_vertex[v]);
    EXPECT_LT((exact.positions[v] - b).norm(), 1e-12);
    if (layers.count(v) != 1) continue;  // stitched vertices sit at the mean of their layers
    const int l = layers.layers[layers.first[v]];
    const Vec3 expected = b + Vec3(l == 1 ? 1 : 0, 0, (l - 0.5) * spacing);
    EXPECT_LT((shown.positions[v] - expected).norm(), 1e-9) << v;
    ++checked[l];
  }
  EXPECT_GT(checked[0], 100);
  EXPECT_GT(checked[1], 100);
}

// Issue 13, defect 7: a holonomy change in smoothest mode did nothing and said nothing.
TEST(Scene, SettingAHolonomyInSmoothestModeContinuesAsADesignAndSaysSo) {
  Scene s;
  s.set_field_mode(FieldMode::smoothest);
  const FieldAnalysis before = s.field().analysis;
  ASSERT_EQ(before.holonomy.size(), 2u);
  const int target = (before.holonomy[0] + 1) % s.params().N;
  const std::string note = s.set_holonomy(0, target);
  EXPECT_EQ(note, "switched to the designed field (the smoothest field's singularities and holonomies) to set loop 0's holonomy");
  EXPECT_EQ(s.last_note(), note);
  EXPECT_EQ(s.params().field_mode, FieldMode::prescribed);
  EXPECT_EQ(s.params().singularities, before.singularities);
  EXPECT_EQ(s.field().analysis.holonomy[0], target);
  EXPECT_EQ(s.field().analysis.holonomy[1], before.holonomy[1]);
  EXPECT_EQ(s.set_holonomy(0, before.holonomy[0]), "");  // already designed: nothing to say
  ASSERT_TRUE(s.undo());
  ASSERT_TRUE(s.undo());  // one step back to the smoothest field
  EXPECT_EQ(s.params().field_mode, FieldMode::smoothest);
}

// Found by fuzzing (tests/fuzz/seeds/scene/found_faces_1e23.json): a whole-number key given a
// number beyond int's range was converted by nlohmann's get<int>(): undefined behaviour for a
// float such as 1.2e23, a silent wrap for a big integer. Each is now refused in one line.
TEST(Scene, WholeNumbersOutOfRangeAreRefusedInOneLine) {
  const auto message = [](const std::string& json) { return message_of([&] { scene_from_json(json); }); };
  std::ifstream found(std::string(BCS_TEST_DATA_DIR) + "/../fuzz/seeds/scene/found_faces_1e23.json");
  const std::string fuzzed((std::istreambuf_iterator<char>(found)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(fuzzed.empty());
  EXPECT_EQ(message(fuzzed), "scene: mesh.faces must be a whole number from -2147483648 to 2147483647");
  const std::string mesh = R"("mesh":{"kind":"primitive","name":"torus","faces":1200})";
  EXPECT_EQ(message(R"({"schema":1,"mesh":{"kind":"primitive","name":"torus","faces":1099511627776},"N":2})"),
            "scene: mesh.faces must be a whole number from -2147483648 to 2147483647");
  EXPECT_EQ(message(R"({"schema":1,)" + mesh + R"(,"N":2.5})"), "scene: scene.N must be a whole number from -2147483648 to 2147483647");
  EXPECT_EQ(message(R"({"schema":1,)" + mesh + R"(,"N":2,"field":{"mode":"prescribed","singularities":[[4294967296,1]]}})"),
            "scene: field.singularities vertex must be a whole number from -2147483648 to 2147483647");
  // A float with no fraction is still a whole number.
  EXPECT_EQ(scene_from_json(R"({"schema":1,)" + mesh + R"(,"N":3.0,"field":{"mode":"prescribed","singularities":[]}})").N, 3);
}

// Found by fuzzing (tests/fuzz/seeds/scene/found_mode_line_break.json): an unknown mode is
// quoted in the refusal, and a line break in it made the message two lines. Quoted values are
// now one line, at most 40 characters.
TEST(Scene, AQuotedUnknownValueStaysOneLine) {
  std::string message;
  try {
    scene_from_json(R"({"schema":1,"mesh":{"kind":"primitive","name":"torus","faces":1200},"N":2,)"
                    R"("field":{"mode":"presc\r\nribed )" + std::string(200, 'x') + R"(","singularities":[]}})");
  } catch (const Error& e) {
    message = e.what();
  }
  EXPECT_EQ(message.find_first_of("\r\n"), std::string::npos) << message;
  EXPECT_EQ(message, "scene: field.mode must be prescribed or smoothest, got 'presc  ribed " + std::string(27, 'x') + "...'");
}

// Found by fuzzing (tests/fuzz/seeds/scene/found_file_name_line_break.json): a file's name is
// the user's text, and a scene naming a file without its bytes put the raw name, line breaks
// and all, in the refusal. Names now reach messages on one line, cut short: in the scene's
// refusals and in the mesh readers' (which open a scene's file under its name).
TEST(Scene, AFileNameStaysOneLineInEveryRefusal) {
  std::ifstream found(std::string(BCS_TEST_DATA_DIR) + "/../fuzz/seeds/scene/found_file_name_line_break.json");
  const std::string fuzzed((std::istreambuf_iterator<char>(found)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(fuzzed.empty());
  EXPECT_EQ(message_of([&] { scene_from_json(fuzzed); }),
            R"(scene: the mesh file 'gAuNDcx\\\\ ibgLTAuNDQ4yNbQ5NDMKdiAtNi41...' is not in the scene (open the file again))");

  const std::string name = "bad\r\nname " + std::string(300, 'x') + ".obj";
  const std::string shown = "bad  name " + std::string(190, 'x') + "...";
  Scene s;
  EXPECT_EQ(message_of([&] { s.set_mesh({MeshSourceKind::file, name, 0, std::make_shared<const std::string>("v 0 0\n")}); }),
            shown + ":1: vertex has 2 coordinates, needs x y z");
  EXPECT_EQ(message_of([&] { s.set_mesh({MeshSourceKind::file, "a\nb", 0, std::make_shared<const std::string>("")}); }),
            "a b: unknown mesh format '(no extension)': use .obj, .off, .ply, .gltf or .glb");
  EXPECT_EQ(s.params().mesh.kind, MeshSourceKind::primitive);
}
