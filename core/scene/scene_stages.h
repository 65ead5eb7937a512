#pragma once
// The stages a scene computes (mesh -> field -> cover), each in steps small enough for an
// interactive caller to show progress between them (scene.h runs them, the CLI builds a cover
// with build_verified_cover). No step keeps state outside the structs here.
#include <memory>
#include <string>
#include <vector>

#include "core/cover/branched_cover.h"
#include "core/cover/cover_memory.h"
#include "core/cover/cut_graph.h"
#include "core/cover/edit_cut_graph.h"
#include "core/cover/safe_base.h"
#include "core/cover/verify_cover.h"
#include "core/field/field_analysis.h"
#include "core/field/matching.h"
#include "core/field/prescribed_field.h"
#include "core/mesh/homology.h"
#include "core/mesh/triangle_soup.h"
#include "core/scene/scene_params.h"

namespace bcs {

struct MeshStage {
  TriangleSoup soup;
  SurfaceMesh base;
  std::vector<DualLoop> generators;
  std::unique_ptr<PrescribedFieldSolver> solver;  // factorised once per mesh
};

struct FieldStage {
  SurfaceMesh mesh;                  // the base the field lives on (refined if needed)
  std::vector<DualLoop> generators;  // on `mesh`
  RosyField field;
  FieldAnalysis analysis;            // measured from `field`
  int faces_added = 0;
};

struct CoverStage {
  SafeBase safe;       // the base the cover maps onto (singular edges split)
  CutGraph cut;
  BranchedCover cover;
  CoverReport report;  // verified: build throws unless every check holds
  double safe_ms = 0, build_ms = 0, verify_ms = 0;
};

// Mesh in steps: read the file (`sample_bytes` for kind "sample" without data; throws Error
// with the reader's line), validate it into a closed manifold (the validator's line), find
// the homology generators, then factorise the field solver for about budget_ms per call
// (true once ready).
std::shared_ptr<MeshStage> read_soup_stage(const MeshSource& src, const std::string* sample_bytes);
void validate_mesh_stage(MeshStage& m);
void generators_mesh_stage(MeshStage& m);
bool factorise_mesh_stage(MeshStage& m, double budget_ms);

// Field of "prescribed" mode in one step (a back-substitution on the factorised solver).
std::shared_ptr<FieldStage> designed_field_stage(const MeshStage& m, const SceneParams& p);
// Field of "smoothest" mode from its converged solver.
std::shared_ptr<FieldStage> smoothest_field_stage(const MeshStage& m, const RosyField& field);

// Cover in four steps on one CoverBuild: safe base (with the memory check: CoverError above
// `memory_limit_mb`) and matching; cut graph (then `cut_edits` in order; CoverError for one
// that does not fit) and stitching; verification (CoverError unless every check holds).
struct CoverBuild {
  CoverStage stage;
  EdgeMatching matching;
  std::unique_ptr<CoverCheck> check;  // between the two halves of the verification
};
void cover_safe_base_step(CoverBuild& b, const SurfaceMesh& base, const RosyField& field, const std::vector<int>& k,
                          std::int64_t memory_limit_mb);
void cover_stitch_step(CoverBuild& b, int seed_face, const std::vector<CutGraphEdit>& cut_edits);
// Verification in two halves (the structure, then the lifted indices); the second throws.
void cover_verify_structure_step(CoverBuild& b);
void cover_verify_lifted_step(CoverBuild& b);

// The steps at once, as the CLI builds a cover.
CoverStage build_verified_cover(const SurfaceMesh& base, const RosyField& field, const std::vector<int>& k,
                                int seed_face = -1, std::int64_t memory_limit_mb = kDefaultCoverMemoryLimitMB,
                                const std::vector<CutGraphEdit>& cut_edits = {});

}  // namespace bcs
