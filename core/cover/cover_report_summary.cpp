#include "core/cover/cover_report_summary.h"

#include <map>
#include <sstream>

namespace bcs {

std::string riemann_hurwitz_text(const CoverReport& r) {
  std::map<int, int> groups;  // gcd -> how many singular vertices have it
  for (const auto& rc : r.ramification)
    if (rc.expected_preimages != r.N) ++groups[rc.expected_preimages];
  std::ostringstream s;
  s << r.riemann_hurwitz_lhs << " = " << r.N << "*" << r.chi_base;
  for (const auto& [g, count] : groups) {
    s << " - ";
    if (count > 1) s << count << "*";
    s << "(" << r.N << "-" << g << ")";
  }
  if (groups.empty()) s << " - 0";
  return s.str();
}

std::string components_genus_text(const CoverReport& r, const char* separator) {
  std::string out;
  for (size_t i = 0; i < r.components_genus.size(); ++i) out += (i ? separator : "") + std::to_string(r.components_genus[i]);
  return out;
}

bool preimages_as_expected(const CoverReport& r) {
  for (const auto& rc : r.ramification)
    if (rc.preimages != rc.expected_preimages) return false;
  return true;
}

bool all_checks_hold(const CoverReport& r) {
  return r.closed && r.manifold && r.orientable && r.covering_map && r.riemann_hurwitz_holds && preimages_as_expected(r) &&
         r.lifted_indices;
}

}  // namespace bcs
