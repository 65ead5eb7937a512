#include "core/scene/animation_json.h"

#include <cmath>
#include <vector>

#include "core/common/error.h"
#include "core/scene/json_value.h"

namespace bcs {

using nlohmann::json;

namespace {

template <class T>
void put(json& j, const char* key, const std::optional<T>& v) {
  if (v) j[key] = *v;
}

// Reads `key` into `out` when present; a wrong type is an Error naming it.
template <class T>
void read(const json& j, const char* key, const std::string& where, T& out) {
  if (!j.contains(key)) return;
  out = json_value<T>(j.at(key), "scene: " + where + "." + key);
}

template <class T>
void read(const json& j, const char* key, const std::string& where, std::optional<T>& out) {
  if (!j.contains(key)) return;
  T v{};
  read(j, key, where, v);
  out = v;
}

const std::vector<std::string> kRamificationKeys = {"kind", "t", "vertex", "size", "transition", "radius", "centre", "axis", "spin_deg"};
const std::vector<std::string> kHandleKeys = {"kind", "t", "loop", "width", "transition", "outer_radius", "inner_radius", "centre",
                                              "axis", "spin_deg"};

void check_keys(const json& j, const std::vector<std::string>& keys, const std::string& where, const std::string& kind) {
  for (const auto& [key, value] : j.items()) {
    bool known = false;
    for (const std::string& k : keys) known = known || k == key;
    if (known) continue;
    std::string list;
    for (const std::string& k : keys) list += (list.empty() ? "" : ", ") + k;
    throw Error("scene: " + where + " has no \"" + key + "\" for a " + kind + " inflation (it takes " + list + ")");
  }
}

}  // namespace

json animation_json(const InflationParams& a) {
  json j = {{"kind", enum_name(kInflationKindNames, a.kind)}, {"t", a.t}};
  if (a.kind == InflationKind::ramification) {
    const RamificationInflationParams& r = a.ramification;
    j["vertex"] = r.vertex;
    put(j, "size", r.size);
    put(j, "transition", r.transition);
    put(j, "radius", r.radius);
    put(j, "centre", r.centre);
    put(j, "axis", r.axis);
    j["spin_deg"] = r.spin_deg;
  } else if (a.kind == InflationKind::handle) {
    const HandleInflationParams& h = a.handle;
    j["loop"] = h.loop;
    put(j, "width", h.width);
    put(j, "transition", h.transition);
    put(j, "outer_radius", h.outer_radius);
    put(j, "inner_radius", h.inner_radius);
    put(j, "centre", h.centre);
    put(j, "axis", h.axis);
    j["spin_deg"] = h.spin_deg;
  }
  return j;
}

InflationParams animation_from_json(const json& j, const std::string& where) {
  if (!j.is_object()) throw Error("scene: " + where + " must be an object with a \"kind\"");
  InflationParams a;
  std::string kind = "none";
  read(j, "kind", where, kind);
  a.kind = parse_enum(kInflationKindNames, kind, "scene: " + where + ".kind");
  read(j, "t", where, a.t);
  if (!(a.t >= 0 && a.t <= 1)) throw Error("scene: " + where + ".t must be a number from 0 to 1");
  if (a.kind == InflationKind::ramification) {
    check_keys(j, kRamificationKeys, where, kind);
    RamificationInflationParams& r = a.ramification;
    read(j, "vertex", where, r.vertex);
    read(j, "size", where, r.size);
    read(j, "transition", where, r.transition);
    read(j, "radius", where, r.radius);
    read(j, "centre", where, r.centre);
    read(j, "axis", where, r.axis);
    read(j, "spin_deg", where, r.spin_deg);
  } else if (a.kind == InflationKind::handle) {
    check_keys(j, kHandleKeys, where, kind);
    HandleInflationParams& h = a.handle;
    read(j, "loop", where, h.loop);
    read(j, "width", where, h.width);
    read(j, "transition", where, h.transition);
    read(j, "outer_radius", where, h.outer_radius);
    read(j, "inner_radius", where, h.inner_radius);
    read(j, "centre", where, h.centre);
    read(j, "axis", where, h.axis);
    read(j, "spin_deg", where, h.spin_deg);
  }
  return a;
}

}  // namespace bcs
