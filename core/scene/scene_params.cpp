#include "core/scene/scene_params.h"

#include <nlohmann/json.hpp>

#include "core/common/error.h"
#include "core/common/quoted.h"
#include "core/scene/animation_json.h"
#include "core/scene/base64.h"
#include "core/scene/json_value.h"
#include "core/scene/preset_scene.h"

namespace bcs {

using nlohmann::json;

RealizationParams realization_params(const SceneParams& p) {
  return {p.realization, p.explode, p.layer_transforms, p.connection_threshold, p.tubes, p.deformation, p.animation};
}

namespace {

json transform_json(const LayerTransform& t) { return {{"t", t.translate}, {"r", t.rotate_deg}, {"s", t.scale}}; }

json transforms_json(const std::vector<LayerTransform>& ts) {
  json out = json::array();
  for (const auto& t : ts) out.push_back(transform_json(t));
  return out;
}

json points_json(const std::vector<Vec3>& points) {
  json out = json::array();
  for (const Vec3& v : points) out.push_back({v.x(), v.y(), v.z()});
  return out;
}

json tubes_json(const TubeParams& t) {
  json j = {{"groups", t.groups}, {"routing_rounds", t.routing_rounds}};
  if (t.layout) {
    json paths = json::array();
    for (const TubePath& p : t.layout->tubes) paths.push_back({{"leave", p.leave}, {"arrive", p.arrive}, {"via", points_json(p.via)}});
    j["layout"] = {{"layers", transforms_json(t.layout->layers)}, {"stations", transforms_json(t.layout->stations)}, {"tubes", paths}};
  }
  return j;
}

json deformation_json(const DeformationParams& d) {
  json motions = json::array();
  for (const HandleMotion& m : d.motions) motions.push_back({{"t", m.translate}, {"r", m.rotate_deg}});
  return {{"handles", d.handles}, {"motions", motions}};
}

json realization_json(const SceneParams& p) {
  json j = {{"mode", enum_name(kRealizationModeNames, p.realization)},
            {"explode", p.explode},
            {"transforms", transforms_json(p.layer_transforms)},
            {"threshold", p.connection_threshold}};
  if (!p.tubes.groups.empty() || p.tubes.layout || p.tubes.routing_rounds != TubeParams{}.routing_rounds)
    j["tubes"] = tubes_json(p.tubes);
  if (!p.deformation.handles.empty()) j["deformation"] = deformation_json(p.deformation);
  if (p.animation.kind != InflationKind::none) j["animation"] = animation_json(p.animation);
  return j;
}

}  // namespace

std::string scene_to_json(const SceneParams& p, bool include_mesh_data) {
  json j;
  j["schema"] = 1;
  json m = {{"kind", enum_name(kMeshSourceKindNames, p.mesh.kind)}, {"name", p.mesh.name}};
  if (p.mesh.kind == MeshSourceKind::primitive) m["faces"] = p.mesh.faces;
  if (p.mesh.kind == MeshSourceKind::file && include_mesh_data && p.mesh.data)
    m["data_base64"] = base64_encode(*p.mesh.data);
  if (p.mesh.repairs != RepairOptions{}) {
    json r = json::array();
    for (RepairKind k : enabled_repairs(p.mesh.repairs)) r.push_back(enum_name(kRepairKindNames, k));
    m["repairs"] = r;
  }
  j["mesh"] = m;
  j["N"] = p.N;
  json sing = json::array();
  for (const auto& s : p.singularities) sing.push_back({s.vertex, s.k});
  json hol = json::array();
  for (const auto& h : p.holonomy) hol.push_back(h ? json(*h) : json(nullptr));
  j["field"] = {{"mode", enum_name(kFieldModeNames, p.field_mode)}, {"singularities", sing}, {"holonomy", hol}};
  if (p.design) {
    json d = json::array();
    for (const auto& s : p.design->singularities) d.push_back({s.vertex, s.k});
    j["field"]["design"] = {{"N", p.design->N}, {"singularities", d}};
  }
  j["seed_face"] = p.seed_face;
  json edits = json::array();
  for (const auto& e : p.cut_edits)
    edits.push_back({enum_name(kCutGraphEditKindNames, e.kind), e.edge, e.face});
  j["cut_edits"] = edits;
  j["realization"] = realization_json(p);
  if (!p.view_json.empty()) j["view"] = json::parse(p.view_json, nullptr, false);
  return j.dump();
}

namespace {

template <class T>
T get(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key)) throw Error("scene: " + where + " has no \"" + key + "\"");
  return json_value<T>(j.at(key), "scene: " + where + "." + key);
}

SingularitySet singularities_from_json(const json& list, const std::string& where) {
  if (!list.is_array()) throw Error("scene: " + where + " must be an array of [vertex, k] pairs");
  SingularitySet out;
  for (const auto& s : list) {
    if (!s.is_array() || s.size() != 2 || !s[0].is_number_integer() || !s[1].is_number_integer())
      throw Error("scene: " + where + " entries must be [vertex, k] pairs of integers");
    out.push_back({json_value<int>(s[0], "scene: " + where + " vertex"), json_value<int>(s[1], "scene: " + where + " k")});
  }
  return normalized(out);
}

}  // namespace

namespace {

LayerTransform transform_from(const json& t, const std::string& where) {
  LayerTransform lt;
  lt.translate = get<std::array<double, 3>>(t, "t", where);
  lt.rotate_deg = get<std::array<double, 3>>(t, "r", where);
  lt.scale = get<double>(t, "s", where);
  return lt;
}

std::vector<LayerTransform> transforms_from(const json& j, const char* key, const std::string& where) {
  std::vector<LayerTransform> out;
  const json list = get<json>(j, key, where);
  if (!list.is_array()) throw Error("scene: " + where + "." + key + " must be an array of transforms");
  for (const auto& t : list) out.push_back(transform_from(t, where + "." + key));
  return out;
}

std::vector<Vec3> points_from(const json& j, const std::string& where) {
  std::vector<Vec3> out;
  for (const auto& a : get<std::vector<std::array<double, 3>>>(j, "via", where)) out.emplace_back(a[0], a[1], a[2]);
  return out;
}

TubeParams tubes_from(const json& j) {
  const std::string where = "realization.tubes";
  TubeParams t;
  if (j.contains("groups")) t.groups = get<std::vector<std::vector<int>>>(j, "groups", where);
  if (j.contains("routing_rounds")) t.routing_rounds = get<int>(j, "routing_rounds", where);
  if (t.routing_rounds < 0) throw Error("scene: " + where + ".routing_rounds must be 0 or more");
  if (j.contains("layout")) {
    const json l = get<json>(j, "layout", where);
    TubeLayout layout;
    layout.layers = transforms_from(l, "layers", where + ".layout");
    layout.stations = transforms_from(l, "stations", where + ".layout");
    for (const auto& p : get<json>(l, "tubes", where + ".layout"))
      layout.tubes.push_back({get<double>(p, "leave", where + ".layout.tubes"), get<double>(p, "arrive", where + ".layout.tubes"),
                              points_from(p, where + ".layout.tubes")});
    t.layout = std::move(layout);
  }
  return t;
}

DeformationParams deformation_from(const json& j) {
  const std::string where = "realization.deformation";
  DeformationParams d;
  d.handles = get<std::vector<std::vector<int>>>(j, "handles", where);
  for (const auto& m : get<json>(j, "motions", where))
    d.motions.push_back({get<std::array<double, 3>>(m, "t", where + ".motions"), get<std::array<double, 3>>(m, "r", where + ".motions")});
  if (d.motions.size() != d.handles.size())
    throw Error("scene: " + where + " has " + std::to_string(d.motions.size()) + " motions for " +
                std::to_string(d.handles.size()) + " handles (give one per handle)");
  return d;
}

// The layer layout and the realization; files written before the realization key have the
// layout (mode, explode, transforms) as "layers".
void read_realization(const json& j, SceneParams& p) {
  const char* key = j.contains("realization") ? "realization" : "layers";
  if (!j.contains(key)) return;
  const std::string where = key;
  const json l = get<json>(j, key, "scene");
  if (l.contains("mode")) p.realization = parse_enum(kRealizationModeNames, get<std::string>(l, "mode", where), "scene: " + where + ".mode");
  if (l.contains("explode")) p.explode = get<double>(l, "explode", where);
  if (l.contains("transforms")) p.layer_transforms = transforms_from(l, "transforms", where);
  if (l.contains("threshold")) p.connection_threshold = get<double>(l, "threshold", where);
  if (l.contains("tubes")) p.tubes = tubes_from(get<json>(l, "tubes", where));
  if (l.contains("deformation")) p.deformation = deformation_from(get<json>(l, "deformation", where));
  if (l.contains("animation")) p.animation = animation_from_json(l.at("animation"), where + ".animation");
}

}  // namespace

SceneParams scene_from_json(const std::string& text) {
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw Error("scene: not a JSON object (the scene file or link is damaged)");
  if (get<int>(j, "schema", "scene") != 1) throw Error("scene: unknown schema version (this app reads schema 1)");
  SceneParams p;
  if (j.contains("preset")) {
    p = preset_scene_params(get<std::string>(j, "preset", "scene"));
    read_realization(j, p);
    if (j.contains("view")) p.view_json = j.at("view").dump();
    return p;
  }
  const json m = get<json>(j, "mesh", "scene");
  p.mesh.kind = parse_enum(kMeshSourceKindNames, get<std::string>(m, "kind", "mesh"), "scene: mesh.kind");
  p.mesh.name = get<std::string>(m, "name", "mesh");
  if (p.mesh.kind == MeshSourceKind::primitive) {
    p.mesh.faces = get<int>(m, "faces", "mesh");
  } else if (p.mesh.kind == MeshSourceKind::file) {
    if (!m.contains("data_base64")) throw Error("scene: the mesh file " + bcs::quoted(p.mesh.name) + " is not in the scene (open the file again)");
    p.mesh.data = std::make_shared<const std::string>(base64_decode(get<std::string>(m, "data_base64", "mesh")));
  }
  if (m.contains("repairs")) {
    const json r = m.at("repairs");
    if (!r.is_array()) throw Error("scene: mesh.repairs must be an array of repair names");
    for (const auto& k : r) {
      if (!k.is_string()) throw Error("scene: mesh.repairs entries must be repair names");
      repair_enabled(p.mesh.repairs, parse_enum(kRepairKindNames, k.get<std::string>(), "scene: mesh.repairs entry")) = true;
    }
  }
  p.N = get<int>(j, "N", "scene");
  check_rosy_n(p.N);
  const json f = get<json>(j, "field", "scene");
  p.field_mode = parse_enum(kFieldModeNames, get<std::string>(f, "mode", "field"), "scene: field.mode");
  p.singularities = singularities_from_json(get<json>(f, "singularities", "field"), "field.singularities");
  if (f.contains("design")) {
    const json d = get<json>(f, "design", "field");
    FieldDesign design;
    design.N = get<int>(d, "N", "field.design");
    check_rosy_n(design.N);
    design.singularities = singularities_from_json(get<json>(d, "singularities", "field.design"), "field.design.singularities");
    p.design = std::move(design);
  }
  if (f.contains("holonomy"))
    for (const auto& h : f.at("holonomy")) {
      if (h.is_null()) p.holonomy.push_back(std::nullopt);
      else if (h.is_number_integer()) p.holonomy.push_back(json_value<int>(h, "scene: field.holonomy"));
      else throw Error("scene: field.holonomy entries must be integers or null");
    }
  if (j.contains("seed_face")) p.seed_face = get<int>(j, "seed_face", "scene");
  if (j.contains("cut_edits")) {
    const json edits = j.at("cut_edits");
    if (!edits.is_array()) throw Error("scene: cut_edits must be an array of [kind, edge, face]");
    for (const auto& e : edits) {
      if (!e.is_array() || e.size() != 3 || !e[0].is_string() || !e[1].is_number_integer() || !e[2].is_number_integer())
        throw Error("scene: cut_edits entries must be [\"edge_by_two\" or \"two_by_third\", edge, face]");
      p.cut_edits.push_back({parse_enum(kCutGraphEditKindNames, e[0].get<std::string>(), "scene: cut_edits kind"),
                             json_value<int>(e[1], "scene: cut_edits edge"), json_value<int>(e[2], "scene: cut_edits face")});
    }
  }
  read_realization(j, p);
  if (j.contains("view")) p.view_json = j.at("view").dump();
  return p;
}

}  // namespace bcs
