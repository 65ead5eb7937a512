#pragma once
// The cover pipeline on a field: safe base (singular edges split) and matching, cut graph
// (and cut-graph edits) and stitching, verification in two halves. Run in steps on one
// CoverBuild by an interactive caller that shows progress between them (core/scene/scene.h),
// or at once with build_verified_cover (the CLI, tests, benchmarks). No step keeps state
// outside the structs here; the result is always verified.
#include <cstdint>
#include <memory>
#include <vector>

#include "core/cover/branched_cover.h"
#include "core/cover/cover_memory.h"
#include "core/cover/cut_graph.h"
#include "core/cover/edit_cut_graph.h"
#include "core/cover/safe_base.h"
#include "core/cover/verify_cover.h"
#include "core/field/base_geometry.h"
#include "core/field/matching.h"
#include "core/field/rosy_field.h"
#include "core/mesh/surface_mesh.h"

namespace bcs {

struct VerifiedCover {
  SafeBase safe;       // the base the cover maps onto (singular edges split)
  std::shared_ptr<const BaseGeometry> safe_geometry;  // of safe.mesh
  CutGraph cut;
  BranchedCover cover;
  CoverReport report;  // verified: build throws unless every check holds
  double safe_ms = 0, build_ms = 0, verify_ms = 0;
};

// Cover in four steps on one CoverBuild: safe base (with the memory check: CoverError above
// `memory_limit_mb`) and matching, with `geometry` (that of `base`, e.g. its field solver's:
// shared by the safe base when no edge is split, and by the verification; measured when not
// given); cut graph (then `cut_edits` in order; CoverError for one
// that does not fit) and stitching; verification (CoverError unless every check holds).
struct CoverBuild {
  VerifiedCover result;
  EdgeMatching matching;
  std::unique_ptr<CoverCheck> check;  // between the two halves of the verification
};
void cover_safe_base_step(CoverBuild& b, const SurfaceMesh& base, const RosyField& field, const std::vector<int>& k,
                          std::int64_t memory_limit_mb, std::shared_ptr<const BaseGeometry> geometry = nullptr);
void cover_stitch_step(CoverBuild& b, int seed_face, const std::vector<CutGraphEdit>& cut_edits);
// Verification in two halves (the structure, then the lifted indices); the second throws.
void cover_verify_structure_step(CoverBuild& b);
void cover_verify_lifted_step(CoverBuild& b);

// The steps at once, as the CLI builds a cover.
VerifiedCover build_verified_cover(const SurfaceMesh& base, const RosyField& field, const std::vector<int>& k,
                                   int seed_face = -1, std::int64_t memory_limit_mb = kDefaultCoverMemoryLimitMB,
                                   const std::vector<CutGraphEdit>& cut_edits = {},
                                   std::shared_ptr<const BaseGeometry> geometry = nullptr);

}  // namespace bcs
