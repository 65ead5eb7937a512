#pragma once
// Everything the tool reports about a field, measured from the field alone (fresh frames,
// transport and principal matching): singularities, Poincare-Hopf, generator holonomies,
// the largest rotation relative to pi/N, and the connection energy.
#include <vector>

#include "core/field/matching.h"
#include "core/field/singularities.h"
#include "core/mesh/homology.h"

namespace bcs {

struct FieldAnalysis {
  int N = 1;
  std::vector<int> k;                  // per vertex
  std::vector<Singularity> singularities;
  long long sum_k = 0;
  bool poincare_hopf = false;          // sum_k == N chi (vertex_index_k throws otherwise)
  std::vector<int> holonomy;           // per generator, 0..N-1
  double max_rotation_over_bound = 0;  // representable when < 1 (with the margin)
  bool representable = false;
  double energy = 0;                   // sum over edges of the squared principal rotation
  EdgeMatching matching;
};

FieldAnalysis analyze_field(const SurfaceMesh& mesh, const RosyField& field, const std::vector<DualLoop>& generators);
// The same with the mesh's transport and angle defects already at hand (no recomputation).
FieldAnalysis analyze_field(const SurfaceMesh& mesh, const std::vector<double>& transport,
                            const std::vector<double>& angle_defects, const RosyField& field,
                            const std::vector<DualLoop>& generators);

}  // namespace bcs
