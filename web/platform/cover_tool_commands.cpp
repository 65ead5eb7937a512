#include "web/platform/cover_tool_commands.h"

#include <functional>
#include <map>
#include <numbers>

#include "core/common/error.h"
#include "web/scene/handle_gizmo.h"
#include "web/scene/scene_state.h"

namespace bcs::web {

namespace {
using nlohmann::json;
using Command = std::function<json(App&, SceneView&, const json&)>;

// Where a world point shows: CSS pixels and depth (project()), and the point itself.
json screen_json(App& a, const glm::vec3& w) {
  const glm::vec3 s = a.project(w);
  return {{"x", s.x}, {"y", s.y}, {"depth", s.z}, {"world", {w.x, w.y, w.z}}};
}

json part_json(const CoverPart& p) {
  return {{"part", enum_name(kRealizedPartNames, p.part)}, {"coverFace", p.cover_face}, {"layer", p.layer},
          {"component", p.component}};
}

int cover_face_arg(const SceneView& sv, const json& args) {
  const int f = args.at("face").get<int>();
  if (!cover_face_part(sv.scene().realization(), f))
    throw Error("cover face " + std::to_string(f) + " does not exist on the realized cover (it has " +
                std::to_string(sv.scene().realization().cover->cover.mesh.num_faces()) + ")");
  return f;
}

const std::map<std::string, Command>& table() {
  static const std::map<std::string, Command> t = {
      {"stationScreen", [](App& a, SceneView& sv, const json& args) {
         const int c = args.at("component").get<int>();
         const std::optional<glm::vec3> w = sv.station_world(c);
         if (!w) throw Error("docking station " + std::to_string(c) + " does not exist (stations are drawn in tubes mode)");
         return screen_json(a, *w);
       }},
      {"coverFaceScreen", [](App& a, SceneView& sv, const json& args) {
         return screen_json(a, sv.cover_face_world(cover_face_arg(sv, args)));
       }},
      {"partAt", [](App& a, SceneView& sv, const json& args) {
         const auto hit = a.surface_hit(args.at("x").get<float>(), args.at("y").get<float>());
         const auto part = hit ? sv.part_at(hit->hit.layer, hit->hit.face) : std::nullopt;
         return part ? part_json(*part) : json(nullptr);
       }},
      {"partFaces", [](App&, SceneView& sv, const json& args) {
         const RealizedPart part = parse_enum(kRealizedPartNames, args.at("part").get<std::string>(), "part");
         return json(part_faces(sv.scene().realization(), part, args.value("layer", -1), args.value("component", -1)));
       }},
      {"gizmoScreen", [](App& a, SceneView& sv, const json&) {
         // The active handle's arrows and rings on screen (x, y, z), or null when none is shown.
         const auto g = handle_gizmo(sv);
         if (!g) return json(nullptr);
         json tips = json::array(), rings = json::array();
         for (int axis = 0; axis < 3; ++axis) {
           tips.push_back(screen_json(a, g->tip(axis)));
           json ring = json::array();  // 16 points at growing angles (a positive turn)
           for (int i = 0; i < 16; ++i) ring.push_back(screen_json(a, g->ring_point(axis, 2 * std::numbers::pi_v<float> * i / 16)));
           rings.push_back(std::move(ring));
         }
         return json{{"handle", g->handle}, {"length", g->length}, {"centre", screen_json(a, g->centre)}, {"tips", tips}, {"rings", rings}};
       }},
      {"selectHandleFaces", [](App& a, SceneView& sv, const json& args) {
         const auto faces = args.at("faces").get<std::vector<int>>();
         for (int f : faces) cover_face_arg(sv, json{{"face", f}});
         if (!args.value("add", false)) sv.selection().clear();
         sv.selection().add(faces);
         a.request_frames(2);
         return scene_state_json(sv);
       }},
      {"clearHandleSelection", [](App& a, SceneView& sv, const json&) {
         sv.selection().clear();
         a.request_frames(2);
         return scene_state_json(sv);
       }},
      {"makeHandle", [](App& a, SceneView& sv, const json& args) {
         // The selection becomes one more deformation handle (staged: it refactorises).
         if (sv.selection().faces().empty()) throw Error("select handle triangles first (the select handles tool)");
         std::vector<std::vector<int>> handles = sv.scene().params().deformation.handles;
         handles.push_back(sv.selection().faces());
         const auto edit = [handles](Scene& s) { s.set_deformation_handles(handles); };
         const auto done = [svp = &sv] { svp->selection().clear(); };
         if (args.value("staged", false)) {
           if (!sv.jobs().start(edit, done)) throw Error(sv.jobs().last_error());
         } else {
           if (!sv.jobs().run(edit, false)) throw Error(sv.jobs().last_error());
           done();
           sv.sync_gpu();
         }
         a.request_frames(3);
         return scene_state_json(sv);
       }},
  };
  return t;
}
}  // namespace

std::optional<json> cover_tool_command(App& app, const std::string& name, const json& args) {
  const auto it = table().find(name);
  if (it == table().end()) return std::nullopt;
  return it->second(app, app.scene(), args);
}

}  // namespace bcs::web
