#pragma once
// Signed volume enclosed by a closed triangle soup (divergence theorem): positive when the
// faces are oriented with outward normals. Faces with out-of-range ids are skipped.
#include "core/mesh/triangle_soup.h"

namespace bcs {

double signed_volume(const TriangleSoup& soup);

}  // namespace bcs
