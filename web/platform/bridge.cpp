// The C++ side of the JS bridge (web/README.md documents the JS API in public/js/bridge.js).
// Commands are one entry point, `call(name, argsJson) -> resultJson` (bridge_result.h: every
// C++ exception becomes {"ok":false,"error":"..."} plus a message on the page, never a
// crash). Input forwarding has its own entry points: it runs on every pointer move.
#include <emscripten/bind.h>

#include <algorithm>
#include <exception>
#include <functional>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "core/common/error.h"
#include "web/platform/app.h"
#include "web/platform/bridge_result.h"
#include "web/platform/builtin_meshes.h"
#include "web/platform/error_text.h"
#include "web/platform/fault_injection.h"
#include "web/platform/scene_commands.h"
#include "web/platform/ui_items.h"

namespace bcs::web {

namespace {
using nlohmann::json;
using Command = std::function<json(App&, const json&)>;

// {layer, face, point} of a pick, or null.
json pick_json(const std::optional<PickResult>& r) {
  if (!r) return json(nullptr);
  return json{{"layer", r->hit.layer}, {"face", r->hit.face}, {"point", {r->point.x, r->point.y, r->point.z}}};
}

glm::vec3 vec3_arg(const json& a, const char* key) {
  const auto& v = a.at(key);
  if (!v.is_array() || v.size() != 3) throw Error(std::string("'") + key + "' must be an array of 3 numbers");
  return {v[0].get<float>(), v[1].get<float>(), v[2].get<float>()};
}

// A command {"on": bool} that sets one ViewOptions flag.
Command toggle(bool ViewOptions::*flag) {
  return [flag](App& a, const json& args) {
    a.options().*flag = args.at("on").get<bool>();
    a.request_frames(2);
    return json(a.options().*flag);
  };
}

const std::map<std::string, Command>& commands() {
  static const std::map<std::string, Command> table = {
      {"state", [](App& a, const json&) { return a.state(); }},
      {"meshes", [](App&, const json&) { return json(builtin_mesh_names()); }},
      {"uiItems", [](App&, const json&) { return ui_items(); }},
      {"uiControls", [](App&, const json&) { return ui_controls(); }},
      {"textEntry", [](App& a, const json&) { return json{{"mode", a.text_entry()}}; }},
      {"setMesh",
       [](App& a, const json& args) {
         const std::string name = args.at("name").get<std::string>();
         a.scene().set_visible(false);  // the stand-in surface, not the scene
         a.set_mesh(name, args.value("faces", default_face_count(name)));
         return a.state();
       }},
      {"setWireframe", toggle(&ViewOptions::wireframe)},
      {"setPanelsVisible", toggle(&ViewOptions::show_panels)},
      {"setSilhouette", toggle(&ViewOptions::silhouette)},
      {"setSurfaceMode",
       [](App& a, const json& args) {
         const std::string mode = args.at("mode").get<std::string>();
         ViewOptions& o = a.options();
         const std::optional<SurfaceMode> m = find_enum(kSurfaceModeNames, mode);
         if (!m) throw Error("surface mode '" + mode + "' is unknown: use " + enum_choices(kSurfaceModeNames));
         o.mode = *m;
         if (args.contains("peels")) {
           const int peels = args["peels"].get<int>();
           if (peels < 1 || peels > 16) throw Error("peels must be between 1 and 16, got " + std::to_string(peels));
           o.peels = peels;
         }
         if (args.contains("opacity")) o.opacity = std::clamp(args["opacity"].get<float>(), 0.0f, 1.0f);
         a.request_frames(2);
         return json{{"mode", mode}, {"peels", o.peels}, {"opacity", o.opacity}};
       }},
      {"setLayers",
       [](App& a, const json& args) {
         std::vector<LayerSpec> specs;
         for (const auto& l : args.at("layers")) {
           LayerSpec spec;
           if (l.contains("translate")) spec.translate = vec3_arg(l, "translate");
           spec.scale = l.value("scale", 1.0f);
           if (!(spec.scale > 0)) throw Error("layer scale must be positive");
           if (l.contains("color")) spec.colour = vec3_arg(l, "color");
           spec.opacity = l.value("opacity", 1.0f);
           specs.push_back(spec);
         }
         a.scene().set_visible(false);
         a.set_layers(std::move(specs));
         return json(a.state()["layers"]);
       }},
      {"pick",
       [](App& a, const json& args) {
         return pick_json(a.pick(args.at("x").get<float>(), args.at("y").get<float>(), args.value("focus", false)));
       }},
      {"hitTest",
       [](App& a, const json& args) { return pick_json(a.surface_hit(args.at("x").get<float>(), args.at("y").get<float>())); }},
      {"setBackground",
       [](App& a, const json& args) {
         a.options().background = vec3_arg(args, "color");
         a.request_frames(2);
         return json(true);
       }},
      {"setSurfaceColor",
       [](App& a, const json& args) {
         a.options().surface_colour = vec3_arg(args, "color");
         a.request_frames(2);
         return json(true);
       }},
      {"setCamera",
       [](App& a, const json& args) {
         OrbitCamera& c = a.camera();
         if (args.contains("yaw")) c.yaw = glm::radians(args["yaw"].get<float>());
         if (args.contains("pitch")) c.pitch = glm::radians(args["pitch"].get<float>());
         if (args.contains("distance")) {
           const float d = args["distance"].get<float>();
           if (!(d > 0)) throw Error("camera distance must be positive");
           c.distance = d;
         }
         if (args.contains("target")) c.target = vec3_arg(args, "target");
         orbit(c, 0, 0);  // normalise yaw, clamp pitch
         a.request_frames(2);
         return a.state()["camera"];
       }},
      {"resetCamera",
       [](App& a, const json&) {
         a.reset_camera();
         return a.state()["camera"];
       }},
      {"project",
       [](App& a, const json& args) {
         const glm::vec3 p = a.project(vec3_arg(args, "point"));
         return json{{"x", p.x}, {"y", p.y}, {"depth", p.z}};
       }},
      {"setLic",
       [](App& a, const json& args) {
         const json facts = a.lic().apply(args, a.scene_n());
         a.request_frames(2);
         return facts;
       }},
      // Diagnostics: a real abort or trap inside the module (web/platform/fault_injection.h).
      {"injectFault",
       [](App& a, const json& args) {
         inject_fault(args.at("kind").get<std::string>(), args.value("when", std::string("now")));
         a.request_frames(1);
         return json(true);
       }},
      // The page's webglcontextlost / webglcontextrestored handlers (public/js/bridge.js).
      {"graphicsLost", [](App& a, const json&) { a.graphics_lost(); return json(true); }},
      {"graphicsRestored", [](App& a, const json&) { a.graphics_restored(); return json(true); }},
      {"requestFrames",
       [](App& a, const json& args) {
         a.request_frames(std::max(1, args.value("n", 1)));
         return json(true);
       }},
  };
  return table;
}

std::string call(const std::string& name, const std::string& args_text) {
  return bridge_result([&](App& a) {
    const json args = args_text.empty() ? json::object() : json::parse(args_text);
    if (const auto it = commands().find(name); it != commands().end()) return it->second(a, args);
    if (auto v = scene_command(a, name, args)) return *v;
    throw Error("the bridge has no command '" + name + "'");
  });
}

// For a move `button` is the DOM's pressed-buttons mask (0: hovering). public/js/input.js
// passes the phase and kind by name (the enums bound below).
void pointer(PointerPhase phase, int id, PointerKind kind, float x, float y, int button, bool shift) {
  App* a = app();
  if (!a) return;
  try {
    InputRouter& in = a->input();
    if (scene_pointer(*a, phase, kind, x, y, button)) return a->request_frames(3);
    switch (phase) {
      case PointerPhase::down: in.pointer_down(id, kind, x, y, button, shift); break;
      case PointerPhase::move: in.pointer_move(id, kind, x, y); break;
      case PointerPhase::up: in.pointer_up(id, kind, x, y, button); break;
      case PointerPhase::cancel: in.pointer_cancel(id); break;
      case PointerPhase::leave: in.mouse_leave(); break;
    }
    a->request_frames(3);
  } catch (const std::exception& e) {
    a->report_error(error_text(e));
  }
}

void wheel(float x, float y, float dy) {
  if (App* a = app()) {
    a->input().wheel(x, y, dy);
    a->request_frames(3);
  }
}

// mods: 1 ctrl, 2 shift, 4 alt, 8 meta. Returns whether the app used the key.
bool key(const std::string& key, bool down, int mods, unsigned codepoint) {
  App* a = app();
  if (!a) return false;
  if (down && scene_key(*a, key, mods)) return a->request_frames(3), true;
  const bool used = a->input().key(key, down, mods & 1, mods & 2, mods & 4, mods & 8, codepoint);
  a->request_frames(3);
  return used;
}
// The page's soft-keyboard input (public/js/text_entry.js): what was typed, as characters.
void type_text(const std::string& utf8) {
  if (App* a = app()) a->type_text(utf8);
}
void flush_input() {
  if (App* a = app()) a->flush_input();
}

// One JS object per enum, from its name table: Module.PointerPhase.down, ...
template <class E, std::size_t n>
void bind_enum(const char* js_name, const EnumName<E> (&table)[n]) {
  emscripten::enum_<E> e(js_name);
  for (const auto& entry : table) e.value(entry.name, entry.value);
}
}  // namespace

}  // namespace bcs::web

EMSCRIPTEN_BINDINGS(bcs_bridge) {
  bcs::web::bind_enum("PointerPhase", bcs::web::kPointerPhaseNames);
  bcs::web::bind_enum("PointerKind", bcs::web::kPointerKindNames);
  emscripten::function("call", &bcs::web::call);
  emscripten::function("pointer", &bcs::web::pointer);
  emscripten::function("wheel", &bcs::web::wheel);
  emscripten::function("key", &bcs::web::key);
  emscripten::function("typeText", &bcs::web::type_text);
  emscripten::function("flushInput", &bcs::web::flush_input);
}
