#include "web/platform/scene_commands.h"

#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <cmath>
#include <functional>
#include <map>

#include <imgui.h>

#include "core/common/error.h"
#include "core/cover/edit_cut_graph.h"
#include "core/cover/layer_palette.h"
#include "core/mesh/io/mesh_io.h"
#include "core/scene/animation_json.h"
#include "core/scene/scene_params.h"
#include "web/platform/app.h"
#include "web/platform/bridge_result.h"
#include "web/platform/cover_pointer.h"
#include "web/platform/cover_tool_commands.h"
#include "web/platform/error_text.h"
#include "web/scene/scene_state.h"

namespace bcs::web {

namespace {
using nlohmann::json;
using SceneCommand = std::function<json(App&, SceneView&, const json&)>;

json state(const SceneView& sv) { return scene_state_json(sv); }

// Runs an edit; a failure throws its message for the bridge to report (once).
json edit(App& a, SceneView& sv, const std::function<void(Scene&)>& fn) {
  if (!sv.jobs().run(fn, false)) throw Error(sv.jobs().last_error());
  if (sv.visible()) sv.sync_gpu();  // the upload is part of the edit (timings)
  a.request_frames(3);
  return state(sv);
}

// With {"staged": true} in the arguments the edit runs as a job over the next frames instead
// (state().scene.job while it runs, lastJob when it ended); bad arguments still throw now.
json edit(App& a, SceneView& sv, const std::function<void(Scene&)>& fn, const json& args, std::function<void()> on_done = {}) {
  if (args.value("staged", false)) {
    if (!sv.jobs().start(fn, std::move(on_done))) throw Error(sv.jobs().last_error());
    a.request_frames(2);
    return state(sv);
  }
  json out = edit(a, sv, fn);
  if (!on_done) return out;
  on_done();
  return state(sv);
}

// A command {first, second}: one Scene edit on two vertex ids.
SceneCommand vertex_pair_edit(void (Scene::*method)(int, int), const char* first, const char* second) {
  return [=](App& a, SceneView& sv, const json& args) {
    const int x = args.at(first).get<int>(), y = args.at(second).get<int>();
    return edit(a, sv, [&](Scene& s) { (s.*method)(x, y); });
  };
}

// A view command's answer: the frames it needs drawn, then state().scene.
json shown(App& a, SceneView& sv, int frames = 2) {
  a.request_frames(frames);
  return state(sv);
}


std::array<double, 3> triple(const json& v, const char* what) {
  if (!v.is_array() || v.size() != 3) throw Error(std::string(what) + " must be an array of 3 numbers");
  return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
}

json camera_json(const OrbitCamera& c) {
  return {{"yaw", c.yaw}, {"pitch", c.pitch}, {"distance", c.distance}, {"target", {c.target.x, c.target.y, c.target.z}}};
}

const std::map<std::string, SceneCommand>& table() {
  static const std::map<std::string, SceneCommand> t = {
      {"showScene",
       [](App& a, SceneView& sv, const json& args) {
         sv.set_visible(args.value("on", true));
         sv.sync_gpu();
         a.reset_camera();
         return state(sv);
       }},
      {"sceneState", [](App&, SceneView& sv, const json&) { return state(sv); }},
      {"setN", [](App& a, SceneView& sv, const json& args) {
         const int N = args.at("N").get<int>();
         return edit(a, sv, [&](Scene& s) { s.set_n(N); }, args);
       }},
      {"smoothest", [](App& a, SceneView& sv, const json& args) { return edit(a, sv, [](Scene& s) { s.set_field_mode(FieldMode::smoothest); }, args); }},
      {"prescribed", [](App& a, SceneView& sv, const json&) { return edit(a, sv, [](Scene& s) { s.set_field_mode(FieldMode::prescribed); }); }},
      {"addPair", vertex_pair_edit(&Scene::add_pair, "plus", "minus")},
      {"moveSingularity", vertex_pair_edit(&Scene::move_singularity, "from", "to")},
      {"removePair", vertex_pair_edit(&Scene::remove_pair, "a", "b")},
      {"mergeSingularities", vertex_pair_edit(&Scene::merge_singularities, "a", "b")},
      {"splitSingularity", [](App& a, SceneView& sv, const json& args) {
         const int v = args.at("v").get<int>(), part = args.at("part").get<int>(), to = args.at("to").get<int>();
         return edit(a, sv, [&](Scene& s) { s.split_singularity(v, part, to); });
       }},
      {"setHolonomy", [](App& a, SceneView& sv, const json& args) {
         const int i = args.at("i").get<int>();
         const std::optional<int> k = args.contains("k") && !args["k"].is_null() ? std::optional<int>(args["k"].get<int>()) : std::nullopt;
         return edit(a, sv, [&](Scene& s) { s.set_holonomy(i, k); });
       }},
      {"setSeedFace", [](App& a, SceneView& sv, const json& args) {
         const int f = args.at("face").get<int>();
         return edit(a, sv, [&](Scene& s) { s.set_seed_face(f); });
       }},
      {"undo", [](App& a, SceneView& sv, const json& args) { return edit(a, sv, [](Scene& s) { s.undo(); }, args); }},
      {"redo", [](App& a, SceneView& sv, const json& args) { return edit(a, sv, [](Scene& s) { s.redo(); }, args); }},
      {"cancelJob", [](App& a, SceneView& sv, const json&) { sv.jobs().cancel(); return shown(a, sv); }},
      {"setScenePrimitive", [](App& a, SceneView& sv, const json& args) {
         const std::string name = args.at("name").get<std::string>();
         const int faces = args.value("faces", 1200);
         return edit(a, sv, [&](Scene& s) { s.set_mesh({MeshSourceKind::primitive, name, faces, nullptr, {}}); }, args,
                     [ap = &a] { ap->reset_camera(); });
       }},
      {"setArrangement", [](App& a, SceneView& sv, const json& args) {
         const std::string m = args.at("arrangement").get<std::string>();
         const std::optional<Arrangement> arrangement = find_enum(kArrangementNames, m);
         if (!arrangement) throw Error("arrangement '" + m + "' is unknown: use " + enum_choices(kArrangementNames));
         sv.layout().arrangement = *arrangement;
         a.reset_camera();
         return state(sv);
       }},
      {"setRealization", [](App& a, SceneView& sv, const json& args) {
         sv.sync_gpu();
         LayerLayout& layout = sv.layout().layers;
         if (args.contains("mode")) layout.realization = parse_enum(kRealizationModeNames, args["mode"].get<std::string>(), "realization mode");
         if (args.contains("explode")) layout.explode = std::clamp(args["explode"].get<double>(), 0.0, 4.0);
         if (!sv.commit_layout()) throw Error(sv.jobs().last_error());
         a.reset_camera();
         return state(sv);
       }},
      // The realization (docs/realization.md) and its animation: each an undo step; heavy
      // ones (tubes, the Laplacian factorisation, an inflation's chart) take {"staged": true}.
      {"setConnectionThreshold", [](App& a, SceneView& sv, const json& args) {
         const double radii = args.at("radii").get<double>();
         return edit(a, sv, [=](Scene& s) { s.set_connection_threshold(radii); }, args);
       }},
      {"moveStation", [](App& a, SceneView& sv, const json& args) {
         const int c = args.at("component").get<int>();
         const auto p = triple(args.at("position"), "position");
         return edit(a, sv, [=](Scene& s) { s.move_station(c, Vec3(p[0], p[1], p[2])); });
       }},
      {"rerouteTube", [](App& a, SceneView& sv, const json& args) {
         const int c = args.at("component").get<int>(), l = args.at("layer").get<int>();
         std::vector<Vec3> stroke;
         for (const json& q : args.at("stroke")) {
           const auto p = triple(q, "stroke point");
           stroke.emplace_back(p[0], p[1], p[2]);
         }
         return edit(a, sv, [&](Scene& s) { s.reroute_tube(c, l, stroke); });
       }},
      {"resetTubeLayout", [](App& a, SceneView& sv, const json&) { return edit(a, sv, [](Scene& s) { s.reset_tube_layout(); }); }},
      {"realizationParts", [](App&, SceneView& sv, const json&) {
         const RealizationStage& r = sv.scene().realization();
         json stations = json::array(), tubes = json::array();
         for (const LayerTransform& t : r.layout.stations) stations.push_back(t.translate);
         for (const TubePath& t : r.layout.tubes) {
           json via = json::array();
           for (const Vec3& v : t.via) via.push_back({v.x(), v.y(), v.z()});
           tubes.push_back({{"leave", t.leave}, {"arrive", t.arrive}, {"via", via}});
         }
         return json{{"stations", stations}, {"tubes", tubes}};
       }},
      {"useDefaultHandles", [](App& a, SceneView& sv, const json& args) {
         return edit(a, sv, [](Scene& s) { s.use_default_deformation_handles(); }, args);
       }},
      {"setDeformationHandles", [](App& a, SceneView& sv, const json& args) {
         const auto handles = args.at("handles").get<std::vector<std::vector<int>>>();
         return edit(a, sv, [=](Scene& s) { s.set_deformation_handles(handles); }, args);
       }},
      {"setHandleMotion", [](App& a, SceneView& sv, const json& args) {
         HandleMotion m;
         if (args.contains("translate")) m.translate = triple(args["translate"], "translate");
         if (args.contains("rotate")) m.rotate_deg = triple(args["rotate"], "rotate");
         const int h = args.at("handle").get<int>();
         return edit(a, sv, [=](Scene& s) { s.set_handle_motion(h, m); });
       }},
      {"setAnimation", [](App& a, SceneView& sv, const json& args) {
         json params = args;
         params.erase("staged");
         const InflationParams p = animation_from_json(params, "animation");
         return edit(a, sv, [=](Scene& s) { s.set_animation(p); }, args);
       }},
      {"setAnimationT", [](App& a, SceneView& sv, const json& args) {
         const double t = args.at("t").get<double>();
         return edit(a, sv, [=](Scene& s) { s.set_animation_t(t); });
       }},
      {"animateAt", [](App& a, SceneView& sv, const json& args) {
         const int face = args.at("face").get<int>();
         return edit(a, sv, [=](Scene& s) { s.set_animation_target_at(face); }, args);
       }},
      {"beginGesture", [](App& a, SceneView& sv, const json&) { sv.scene().begin_gesture(); return shown(a, sv); }},
      {"endGesture", [](App& a, SceneView& sv, const json&) { sv.scene().end_gesture(); return shown(a, sv); }},
      {"measureRealization", [](App& a, SceneView& sv, const json& args) {
         return edit(a, sv, [](Scene& s) { s.measure_realization(); }, args);
       }},
      {"setLayerTransform", [](App& a, SceneView& sv, const json& args) {
         sv.sync_gpu();
         const int l = args.at("layer").get<int>();
         if (l < 0 || l >= sv.scene().params().N)
           throw Error("layer " + std::to_string(l) + " does not exist (the cover has " + std::to_string(sv.scene().params().N) + ")");
         std::vector<LayerTransform>& transforms = sv.layout().layers.transforms;
         if (static_cast<int>(transforms.size()) <= l) transforms.resize(l + 1);
         LayerTransform& t = transforms[l];
         if (args.contains("translate")) t.translate = triple(args["translate"], "translate");
         if (args.contains("rotate")) t.rotate_deg = triple(args["rotate"], "rotate");
         if (args.contains("scale")) {
           t.scale = args["scale"].get<double>();
           if (!(t.scale > 0)) throw Error("layer scale must be positive");
         }
         sv.commit_layout();
         return shown(a, sv);
       }},
      {"resetLayerTransforms", [](App& a, SceneView& sv, const json&) {
         sv.sync_gpu();
         sv.layout().layers.transforms.clear();
         sv.layout().layers.explode = 0;
         sv.commit_layout();
         a.reset_camera();
         return state(sv);
       }},
      {"setConstructionStep", [](App& a, SceneView& sv, const json& args) {
         const int s = args.at("step").get<int>(), n = ConstructionView::num_steps();
         if (s < -1 || s >= n)
           throw Error("construction step " + std::to_string(s) + " does not exist: use -1 (the cover) or 0.." + std::to_string(n - 1));
         sv.construction().step = s;
         return shown(a, sv);
       }},
      {"setTool", [](App& a, SceneView& sv, const json& args) {
         const std::string t = args.at("tool").get<std::string>();
         const std::optional<SceneTool> tool = find_enum(kSceneToolNames, t);
         if (!tool) throw Error("tool '" + t + "' is unknown: use " + enum_choices(kSceneToolNames));
         sv.set_tool(*tool);
         return shown(a, sv);
       }},
      {"editCutGraph", [](App& a, SceneView& sv, const json& args) {
         const int face = args.at("face").get<int>(), e = args.at("edge").get<int>();
         if (!args.contains("kind")) return edit(a, sv, [&](Scene& s) { s.edit_cut_graph_at(face, e); });
         const CutGraphEdit ce{parse_enum(kCutGraphEditKindNames, args["kind"].get<std::string>(), "cut-graph edit kind"), e, face};
         return edit(a, sv, [&](Scene& s) { s.edit_cut_graph(ce); });
       }},
      {"clearCutEdits", [](App& a, SceneView& sv, const json&) { return edit(a, sv, [](Scene& s) { s.clear_cut_edits(); }); }},
      {"cutGraph", [](App&, SceneView& sv, const json&) {
         // The essential cut graph: per edge its ends, its two faces and the gap crossing from
         // the first face (of the edge's canonical halfedge) to the second.
         const VerifiedCover& cs = sv.scene().cover();
         const SurfaceMesh& m = cs.safe.mesh;
         json essential = json::array();
         for (int e : essential_cut_graph_edges(cs.cut)) {
           const int h = m.edge_halfedge(e);
           essential.push_back({{"edge", e}, {"vertices", {m.tail(h), m.head(h)}},
                                {"faces", {SurfaceMesh::face_of(h), SurfaceMesh::face_of(m.twin(h))}},
                                {"gap", cs.cut.crossing_layer_gap(m, h)}});
         }
         return json{{"essential", essential}, {"cutEdges", cut_graph_edges(m, cs.cut).size()},
                     {"edits", sv.scene().params().cut_edits.size()}};
       }},
      {"setSceneOverlay", [](App& a, SceneView& sv, const json& args) {
         // Any of cutGraph, essential, loops, glyphs, directions: booleans.
         OverlayOptions& o = sv.overlay;
         const std::map<std::string, bool*> flags = {{"cutGraph", &o.cut_graph}, {"essential", &o.essential},
                                                     {"loops", &o.generators}, {"glyphs", &o.glyphs},
                                                     {"directions", &o.directions}};
         for (const auto& [key, value] : args.items()) {  // all checked before any is changed
           if (!flags.count(key)) throw Error("overlay '" + key + "' is unknown: use cutGraph, essential, loops, glyphs or directions");
           if (!value.is_boolean()) throw Error("overlay " + key + " must be true or false");
         }
         for (const auto& [key, value] : args.items()) *flags.at(key) = value.get<bool>();
         return shown(a, sv);
       }},
      {"traceLoop", [](App& a, SceneView& sv, const json& args) {
         const json at = args.value("at", json(nullptr));
         if (!at.is_null() && !at.is_number()) throw Error("traceLoop takes {at}: a number from 0 to 1, or null for no loop");
         sv.loop_trace.set(sv.scene(), at.is_null() ? std::nullopt : std::optional<double>(at.get<double>()));
         return shown(a, sv);
       }},
      {"clearFiber", [](App& a, SceneView& sv, const json&) { sv.clear_fiber(); return shown(a, sv); }},
      {"fiberAt", [](App& a, SceneView& sv, const json& args) {
         const int v = args.value("vertex", -1), f = args.value("face", -1);
         if ((v < 0) == (f < 0)) throw Error("fiberAt takes {vertex} or {face}: one id of the cover base");
         if (!sv.pin_base_fiber(v, f))
           throw Error((v >= 0 ? "vertex " + std::to_string(v) : "face " + std::to_string(f)) + " does not exist on the cover base");
         return shown(a, sv);
       }},
      {"sceneJson", [](App& a, SceneView&, const json& args) {
         return json(scene_json_with_view(a, args.value("includeMesh", true)));
       }},
      {"loadSceneJson", [](App& a, SceneView& sv, const json& args) {
         apply_scene_json(a, args.at("json").get<std::string>(), nullptr);
         return state(sv);
       }},
      {"baseVertexWorld", [](App&, SceneView& sv, const json& args) {
         const int v = args.at("vertex").get<int>();
         if (v < 0 || v >= sv.scene().cover_base().num_vertices()) throw Error("vertex " + std::to_string(v) + " does not exist");
         const glm::vec3 w = sv.base_vertex_world(v);
         return json{w.x, w.y, w.z};
       }},
      {"baseFaceWorld", [](App&, SceneView& sv, const json& args) {
         const auto tri = sv.world_triangle(args.value("layer", 0), args.at("face").get<int>());
         if (!tri) throw Error("no such face");
         const glm::vec3 c = ((*tri)[0] + (*tri)[1] + (*tri)[2]) / 3.0f;
         return json{c.x, c.y, c.z};
       }},
      {"coverObj", [](App&, SceneView& sv, const json& args) {
         const CoverPositions positions = parse_enum(kCoverPositionsNames, args.value("positions", "as-shown"), "coverObj positions");
         return json(obj_string(sv.cover_soup(positions)));
       }},
      {"applyRepair", [](App& a, SceneView& sv, const json&) {
         if (!sv.jobs().apply_repair([ap = &a] { ap->reset_camera(); }))
           throw Error("there is no repair to run: the last mesh opened needed none");
         a.request_frames(2);
         return state(sv);
       }},
      {"setColourBy", [](App& a, SceneView& sv, const json& args) {
         sv.colour_by = parse_enum(kCoverColouringNames, args.at("by").get<std::string>(), "colour by");
         return shown(a, sv);
       }},
      {"timings", [](App&, SceneView& sv, const json&) {
         return json{{"editMs", sv.jobs().last_edit_ms()}, {"uploadMs", sv.surfaces().upload_ms()},
                     {"buildMs", sv.scene().cover().build_ms}, {"verifyMs", sv.scene().cover().verify_ms}};
       }},
  };
  return t;
}
}  // namespace

std::optional<json> scene_command(App& app, const std::string& name, const json& args) {
  const auto it = table().find(name);
  if (it == table().end()) return cover_tool_command(app, name, args);
  return it->second(app, app.scene(), args);
}

std::string scene_json_with_view(App& app, bool include_mesh_data) {
  SceneParams p = app.scene().scene().params();
  SceneView& sv = app.scene();
  p.realization = sv.layout().layers.realization;
  p.explode = sv.layout().layers.explode;
  p.layer_transforms = sv.layout().layers.transforms;
  const json view = {{"camera", camera_json(app.camera())}, {"arrangement", enum_name(kArrangementNames, sv.layout().arrangement)}};
  p.view_json = view.dump();
  return scene_to_json(p, include_mesh_data);
}

void apply_scene_json(App& app, const std::string& text, const std::string* sample_bytes) {
  SceneParams p = scene_from_json(text);  // throws with the bad key
  SceneView& sv = app.scene();
  if (p.mesh.kind == MeshSourceKind::sample && sample_bytes) p.mesh.data = std::make_shared<const std::string>(*sample_bytes);
  if (!sv.jobs().run([&](Scene& s) { s.apply(p); }, false)) throw Error(sv.jobs().last_error());
  sv.set_visible(true);
  sv.sync_gpu();
  app.reset_camera();
  if (!p.view_json.empty()) {
    const json v = json::parse(p.view_json, nullptr, false);
    if (v.is_object()) {
      if (v.contains("arrangement")) scene_command(app, "setArrangement", {{"arrangement", v["arrangement"]}});
      if (v.contains("camera") && v["camera"].is_object()) {
        const json& c = v["camera"];
        OrbitCamera& cam = app.camera();
        cam.yaw = c.value("yaw", cam.yaw);
        cam.pitch = c.value("pitch", cam.pitch);
        cam.distance = c.value("distance", cam.distance);
        if (c.contains("target") && c["target"].is_array() && c["target"].size() == 3)
          cam.target = {c["target"][0].get<float>(), c["target"][1].get<float>(), c["target"][2].get<float>()};
      }
    }
  }
  app.request_frames(3);
}

namespace {
// The id of the glyph nearest (x, y) within 10 CSS pixels, or -1.
int glyph_under(App& app, const std::vector<std::pair<int, glm::vec3>>& glyphs, float x, float y) {
  int best = -1;
  float best_d = 10;
  for (const auto& [id, world] : glyphs) {
    const glm::vec3 s = app.project(world);
    const float d = std::hypot(s.x - x, s.y - y);
    if (s.z <= 1 && d <= best_d) best = id, best_d = d;
  }
  return best;
}
}  // namespace

int singularity_under(App& app, float x, float y) { return glyph_under(app, app.scene().singularity_positions(), x, y); }
int ramification_under(App& app, float x, float y) { return glyph_under(app, app.scene().ramification_positions(), x, y); }

bool scene_pointer(App& app, PointerPhase phase, PointerKind kind, float x, float y, int button) {
  // A press on a singularity glyph drags it (one move_singularity on release); a press that
  // does not move more than a few pixels is a click on the glyph: its fiber. A mouse moving
  // with no button pressed (`button` is then the pressed-buttons mask) hovers.
  static glm::vec2 press{0.0f};
  static bool moved = false;
  SceneView& sv = app.scene();
  if (!sv.visible()) return false;
  if (phase == PointerPhase::leave) app.end_hover();
  else if (phase == PointerPhase::move && kind == PointerKind::mouse && button == 0 && !sv.drag().active()) app.request_hover(x, y);
  if (sv.construction().step >= 0) return false;
  if (phase == PointerPhase::down) {
    const bool glyph_press = button == 0 && !ImGui::GetIO().WantCaptureMouse && sv.overlay.glyphs && !sv.jobs().busy();
    const int v = glyph_press ? singularity_under(app, x, y) : -1;
    if (v < 0) return cover_pointer(app, phase, kind, x, y, button);  // the cover tools (cover_pointer.h)
    app.end_hover();
    sv.begin_drag(v);
    press = {x, y};
    moved = false;
    return true;
  }
  if (!sv.drag().active()) return cover_pointer(app, phase, kind, x, y, button);
  if (phase == PointerPhase::move) {
    moved = moved || glm::length(glm::vec2(x, y) - press) > 3;
    if (moved)
      if (const auto r = app.pick(x, y, false); r && r->hit.layer == 0) sv.drag_to(sv.nearest_vertex(r->hit.face, r->point));
    return true;
  }
  if (phase != PointerPhase::up || !moved) sv.drag_to(sv.drag().source());  // cancelled, or a click
  if (sv.end_drag()) sv.sync_gpu();
  if (phase == PointerPhase::up && !moved) app.pick(x, y, false);
  return true;
}

bool scene_key(App& app, const std::string& key, int mods) {
  SceneView& sv = app.scene();
  if (!sv.visible() || !(mods & (1 | 8))) return false;
  const bool shift = mods & 2;
  if ((key == "z" || key == "Z") && !shift) return sv.jobs().run([](Scene& s) { s.undo(); });
  if (key == "y" || key == "Y" || ((key == "z" || key == "Z") && shift)) return sv.jobs().run([](Scene& s) { s.redo(); });
  return false;
}

namespace {
// Embind entry points taking or giving bytes (a JS Uint8Array arrives as std::string bytes).
// kind "sample" or "file": the mesh's bytes; the field starts as the smoothest one. `staged`:
// read, factorise and solve over the next frames (state().scene.job); else at once.
std::string scene_load_mesh(const std::string& kind, const std::string& name, const std::string& bytes, bool staged) {
  return bridge_result([&](App& a) {
    const MeshSourceKind source = parse_enum(kMeshSourceKindNames, kind, "mesh kind");
    if (source == MeshSourceKind::primitive) throw Error("mesh kind must be sample or file, got 'primitive' (use setScenePrimitive)");
    SceneView& sv = a.scene();
    const MeshSource src{source, name, 0, std::make_shared<const std::string>(bytes), {}};
    return edit(a, sv, [&](Scene& s) { s.set_mesh(src); }, json{{"staged", staged}}, [ap = &a] {
      ap->scene().set_visible(true);
      ap->scene().sync_gpu();
      ap->reset_camera();
    });
  });
}

std::string scene_apply_json(const std::string& text, const std::string& sample_bytes) {
  return bridge_result([&](App& a) {
    apply_scene_json(a, text, sample_bytes.empty() ? nullptr : &sample_bytes);
    return state(a.scene());
  });
}

std::vector<std::uint8_t> g_export;  // kept alive until the next export (JS copies it at once)
emscripten::val scene_cover_glb() {
  g_export.clear();
  App* a = app();
  try {
    if (a) g_export = glb_bytes(a->scene().cover_soup(CoverPositions::shown),
                                cover_face_colours(a->scene().scene().realization().cover->cover));
  } catch (const std::exception& e) {
    a->report_error(error_text(e));
  }
  return emscripten::val(emscripten::typed_memory_view(g_export.size(), g_export.data()));
}
}  // namespace

}  // namespace bcs::web

EMSCRIPTEN_BINDINGS(bcs_scene) {
  emscripten::function("sceneLoadMesh", &bcs::web::scene_load_mesh);
  emscripten::function("sceneApplyJson", &bcs::web::scene_apply_json);
  emscripten::function("sceneCoverGlb", &bcs::web::scene_cover_glb);
}
