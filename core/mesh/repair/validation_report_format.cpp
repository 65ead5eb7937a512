#include "core/mesh/repair/validation_report_format.h"

#include <sstream>

#include "core/common/plural.h"
#include "core/mesh/repair/require_closed_manifold.h"

namespace bcs {

std::string report_text(const ValidationReport& r) {
  std::ostringstream o;
  o << "mesh " << (r.name.empty() ? "(unnamed)" : r.name) << "\n";
  o << "  V " << r.V << "  E " << r.E << "  F " << r.F << "  chi " << r.chi << "\n";
  o << "  components " << r.components;
  if (r.unused_vertices) o << " (plus " << count_noun(r.unused_vertices, "unused vertex", "unused vertices") << ")";
  o << "\n";
  o << "  boundary loops " << r.boundary_loops();
  if (r.boundary_loops()) {
    o << " (edges:";
    for (size_t i = 0; i < r.boundary_loop_lengths.size() && i < 10; ++i) o << " " << r.boundary_loop_lengths[i];
    if (r.boundary_loop_lengths.size() > 10) o << " ...";
    o << ")";
  }
  o << "\n";
  o << "  orientable " << (r.orientable ? "yes" : "no") << ", consistently oriented "
    << (r.consistently_oriented ? "yes" : "no") << "\n";
  o << "  genus ";
  if (r.genus) o << *r.genus << "\n";
  else o << "undefined (needs a closed, connected, orientable manifold)\n";
  if (r.components > 1) {
    o << "  per component (faces, chi, boundary loops, genus):";
    for (size_t i = 0; i < r.component_reports.size() && i < 8; ++i) {
      const auto& c = r.component_reports[i];
      o << " [" << c.faces << ", " << c.chi << ", " << c.boundary_loops << ", "
        << (c.genus ? std::to_string(*c.genus) : std::string("-")) << "]";
    }
    if (r.component_reports.size() > 8) o << " ...";
    o << "\n";
  }
  // Problems, each with what to do about it: those that rule out fields and covers (the
  // gate's lines), then duplicates, which only a repair tool cares about.
  std::vector<std::string> problems = closed_manifold_problems(r);
  if (r.duplicate_faces)
    problems.push_back(count_noun(r.duplicate_faces, "duplicate face", "duplicate faces") + " (the vertices of an earlier face)");
  if (problems.empty()) o << "  ok: a closed, connected, orientable manifold\n";
  for (const auto& p : problems) o << "  problem: " << p << "\n";
  return o.str();
}

nlohmann::json report_json(const ValidationReport& r) {
  nlohmann::json j;
  j["schema"] = 1;
  j["name"] = r.name;
  j["V"] = r.V;
  j["E"] = r.E;
  j["F"] = r.F;
  j["chi"] = r.chi;
  j["components"] = r.components;
  j["boundary_loops"] = r.boundary_loops();
  j["boundary_loop_lengths"] = r.boundary_loop_lengths;
  j["boundary_edges"] = r.boundary_edges;
  j["closed"] = r.closed();
  j["manifold"] = r.manifold();
  j["nonmanifold_edges"] = r.nonmanifold_edges;
  j["nonmanifold_vertices"] = r.nonmanifold_vertices;
  j["orientable"] = r.orientable;
  j["consistently_oriented"] = r.consistently_oriented;
  j["degenerate_faces"] = r.degenerate_faces;
  j["duplicate_faces"] = r.duplicate_faces;
  j["invalid_faces"] = r.invalid_faces;
  j["unused_vertices"] = r.unused_vertices;
  j["nonfinite_vertices"] = r.nonfinite_vertices;
  j["genus"] = r.genus ? nlohmann::json(*r.genus) : nlohmann::json(nullptr);
  nlohmann::json comps = nlohmann::json::array();
  for (const auto& c : r.component_reports)
    comps.push_back({{"faces", c.faces},
                     {"vertices", c.vertices},
                     {"edges", c.edges},
                     {"chi", c.chi},
                     {"boundary_loops", c.boundary_loops},
                     {"manifold", c.manifold},
                     {"orientable", c.orientable},
                     {"consistently_oriented", c.consistently_oriented},
                     {"genus", c.genus ? nlohmann::json(*c.genus) : nlohmann::json(nullptr)}});
  j["components_detail"] = comps;
  return j;
}

}  // namespace bcs
