#include "cli/cover_report_json.h"

namespace bcs::cli {

nlohmann::json cover_report_json(const CoverReport& r) {
  using nlohmann::json;
  json j;
  j["schema"] = 1;
  j["N"] = r.N;
  j["chi_base"] = r.chi_base;
  j["chi_cover"] = r.chi_cover;
  j["cover_faces"] = r.faces;
  j["cover_vertices"] = r.vertices;
  j["cover_edges"] = r.edges;
  j["components"] = r.components;
  j["genus"] = r.genus ? json(*r.genus) : json(nullptr);
  j["components_genus"] = r.components_genus;
  j["handles"] = r.handles;
  j["handles_formula"] = r.handles_formula ? json(*r.handles_formula) : json(nullptr);
  j["ramification"] = json::array();
  for (const auto& c : r.ramification)
    j["ramification"].push_back({{"base_vertex", c.base_vertex},
                                 {"k", c.k},
                                 {"preimages", c.preimages},
                                 {"expected_preimages", c.expected_preimages},
                                 {"e", c.e},
                                 {"cover_vertices", c.cover_vertices},
                                 {"lifted_index", c.lifted_index},
                                 {"expected_lifted_index", c.expected_lifted_index}});
  j["riemann_hurwitz"] = {{"lhs", r.riemann_hurwitz_lhs}, {"rhs", r.riemann_hurwitz_rhs}, {"holds", r.riemann_hurwitz_holds}};
  j["checks"] = {{"closed", r.closed},
                 {"orientable", r.orientable},
                 {"manifold", r.manifold},
                 {"covering_map", r.covering_map},
                 {"lifted_indices", r.lifted_indices}};
  j["ok"] = r.ok();
  j["failures"] = r.failures;
  return j;
}

}  // namespace bcs::cli
