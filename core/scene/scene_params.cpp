#include "core/scene/scene_params.h"

#include <nlohmann/json.hpp>

#include "core/common/error.h"
#include "core/scene/base64.h"

namespace bcs {

using nlohmann::json;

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
  json tr = json::array();
  for (const auto& t : p.layer_transforms) tr.push_back({{"t", t.translate}, {"r", t.rotate_deg}, {"s", t.scale}});
  j["realization"] = {{"mode", enum_name(kRealizationModeNames, p.realization)}, {"explode", p.explode}, {"transforms", tr}};
  if (!p.view_json.empty()) j["view"] = json::parse(p.view_json, nullptr, false);
  return j.dump();
}

namespace {

template <class T>
T get(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key)) throw Error("scene: " + where + " has no \"" + key + "\"");
  try {
    return j.at(key).get<T>();
  } catch (const json::exception&) {
    throw Error("scene: " + where + "." + key + " has the wrong type");
  }
}

SingularitySet singularities_from_json(const json& list, const std::string& where) {
  if (!list.is_array()) throw Error("scene: " + where + " must be an array of [vertex, k] pairs");
  SingularitySet out;
  for (const auto& s : list) {
    if (!s.is_array() || s.size() != 2 || !s[0].is_number_integer() || !s[1].is_number_integer())
      throw Error("scene: " + where + " entries must be [vertex, k] pairs of integers");
    out.push_back({s[0].get<int>(), s[1].get<int>()});
  }
  return normalized(out);
}

}  // namespace

SceneParams scene_from_json(const std::string& text) {
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw Error("scene: not a JSON object (the scene file or link is damaged)");
  if (get<int>(j, "schema", "scene") != 1) throw Error("scene: unknown schema version (this app reads schema 1)");
  SceneParams p;
  const json m = get<json>(j, "mesh", "scene");
  p.mesh.kind = parse_enum(kMeshSourceKindNames, get<std::string>(m, "kind", "mesh"), "scene: mesh.kind");
  p.mesh.name = get<std::string>(m, "name", "mesh");
  if (p.mesh.kind == MeshSourceKind::primitive) {
    p.mesh.faces = get<int>(m, "faces", "mesh");
  } else if (p.mesh.kind == MeshSourceKind::file) {
    if (!m.contains("data_base64")) throw Error("scene: the mesh file \"" + p.mesh.name + "\" is not in the scene (open the file again)");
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
      else if (h.is_number_integer()) p.holonomy.push_back(h.get<int>());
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
                             e[1].get<int>(), e[2].get<int>()});
    }
  }
  // The layer layout; files written before the realization key have the same object as "layers".
  const char* layout_key = j.contains("realization") ? "realization" : "layers";
  if (j.contains(layout_key)) {
    const std::string where = layout_key;
    const json l = get<json>(j, layout_key, "scene");
    if (l.contains("mode"))
      p.realization = parse_scene_realization_mode(get<std::string>(l, "mode", where), "scene: " + where + ".mode");
    if (l.contains("explode")) p.explode = get<double>(l, "explode", where);
    if (l.contains("transforms"))
      for (const auto& t : l.at("transforms")) {
        LayerTransform lt;
        lt.translate = get<std::array<double, 3>>(t, "t", "layer transform");
        lt.rotate_deg = get<std::array<double, 3>>(t, "r", "layer transform");
        lt.scale = get<double>(t, "s", "layer transform");
        p.layer_transforms.push_back(lt);
      }
  }
  if (j.contains("view")) p.view_json = j.at("view").dump();
  return p;
}

}  // namespace bcs
