#pragma once
// What the Topology panel (and state()) says about a verified cover, from its CoverReport
// alone: the Riemann-Hurwitz equation with the report's numbers filled in, the components'
// genera, and whether each check holds. No UI here; every number is the report's.
#include <string>

#include "core/cover/verify_cover.h"

namespace bcs {

// The equation the filled-in line instantiates (docs/math.md, Riemann-Hurwitz).
inline constexpr const char* kRiemannHurwitzFormula = "chi(B) = N chi(S) - sum (N - gcd(k, N))";

// "lhs = N*chi(S) - count*(N-gcd) - ...": the terms N - gcd(k, N) of the singular vertices
// grouped by gcd (ascending; a group of one without its count), " - 0" when there are none.
// For the torus with a +-1/2 pair: "-2 = 2*0 - 2*(2-1)".
std::string riemann_hurwitz_text(const CoverReport& r);
// The components' genera joined by `separator` ("2" for a connected genus-2 cover).
std::string components_genus_text(const CoverReport& r, const char* separator = ", ");
// Every base vertex has the gcd(k, N) preimages it should.
bool preimages_as_expected(const CoverReport& r);
// Every check of the report holds (closed, manifold, orientable, covering map,
// Riemann-Hurwitz, preimages, lifted indices).
bool all_checks_hold(const CoverReport& r);

}  // namespace bcs
