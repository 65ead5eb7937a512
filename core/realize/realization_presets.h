#pragma once
// The scenes of the paper's figures 10-12 as data, for scenes and lessons to load: a built-in
// primitive (name and face count), N, singularities by position (each goes to the primitive's
// vertex nearest the point), and optionally how they are grouped into components of the
// essential cut graph (figure 12 groups the same four two ways). Generator holonomies are the
// trivial ones for the tube realization (tube_holonomy: 0, unless a generator passes between
// the members of a pair). Singularities sit on the side of the surface facing +x, a
// group's members side by side and the groups spread along one direction, so the default
// tube layout turns that side towards the stations and stacks the stations without crossings.
//  - sphere-4 .. sphere-10 (figure 10): N = 2 with 4, 6, 8, 10 singularities: genus 1 .. 4;
//  - torus-N-pair, torus-N-two-pairs for N = 2, 3, 4 (figure 11): genus N and 2N - 1;
//  - torus-cut-a, torus-cut-b (figure 12): N = 2, four singularities paired across or along: genus 3.
#include <string>
#include <vector>

#include "core/field/rosy_field.h"
#include "core/field/singularities.h"
#include "core/mesh/surface_mesh.h"

namespace bcs {

struct PresetSingularity {
  Vec3 near{0, 0, 0};  // the singularity goes to the primitive's vertex nearest this point
  int k = 1;           // index k / N
};

struct RealizationPreset {
  std::string name, figure;  // e.g. "sphere-6", "10"
  std::string primitive;     // a make_primitive name
  int faces = 0;             // its target face count
  int N = 2;
  std::vector<PresetSingularity> singularities;
  std::vector<std::vector<int>> groups;  // indices into singularities; empty = rearrange_cut_graph's own
  int genus = 0;                         // of the cover (Riemann-Hurwitz), for checks and captions
};

const std::vector<RealizationPreset>& realization_presets();
// Throws Error listing the names for an unknown one.
const RealizationPreset& realization_preset(const std::string& name);

// The preset's singularities and groups on `mesh` (made from its primitive): nearest vertices.
// Throws Error when two land on the same vertex (the mesh is too coarse).
std::vector<Singularity> preset_singularities(const RealizationPreset& p, const SurfaceMesh& mesh);
std::vector<std::vector<int>> preset_groups(const RealizationPreset& p, const SurfaceMesh& mesh);

// The preset's field mesh and designed field, as a scene would build it from the primitive,
// the singularities and the holonomies given here, and the groups as vertex ids of that mesh
// (ids survive the field's refinement).
struct PresetField {
  SurfaceMesh mesh;
  RosyField field;
  std::vector<int> k;
  std::vector<int> holonomy;  // per homology generator of the primitive's mesh
  std::vector<std::vector<int>> groups;
};
PresetField preset_field(const RealizationPreset& p);

}  // namespace bcs
