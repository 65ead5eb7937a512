#pragma once
// The stages a scene computes before its cover (mesh -> field; the cover is
// core/cover/verified_cover.h), each in steps small enough for an interactive caller to show
// progress between them (scene.h runs them). No step keeps state outside the structs here.
#include <memory>
#include <string>
#include <vector>

#include "core/field/field_analysis.h"
#include "core/field/prescribed_field.h"
#include "core/mesh/homology.h"
#include "core/mesh/repair/repair.h"
#include "core/mesh/repair/validate.h"
#include "core/mesh/triangle_soup.h"
#include "core/scene/scene_params.h"

namespace bcs {

struct MeshStage {
  TriangleSoup soup;   // as read, with the source's repairs applied
  std::vector<RepairReport> repairs;  // what those repairs did
  std::unique_ptr<SteppedValidation> validation;  // of `soup`, until `input` is made
  SurfaceMesh input;   // the input mesh: the soup as a closed manifold
  std::unique_ptr<SteppedHomology> homology;  // of `input`, until `generators` are found
  std::vector<DualLoop> generators;
  std::shared_ptr<const BaseGeometry> geometry;   // of `input`, for the solver
  std::unique_ptr<PrescribedFieldSolver> solver;  // factorised once per mesh
};

struct FieldStage {
  SurfaceMesh mesh;                  // the field mesh: the input mesh, refined if the field needed it
  std::vector<DualLoop> generators;  // on `mesh`
  RosyField field;
  FieldAnalysis analysis;            // measured from `field`
  std::shared_ptr<const BaseGeometry> geometry;  // of `mesh`, shared with the cover steps
  int faces_added = 0;
};

// Mesh in steps: read the file (a sample's or file's bytes are in src.data; throws Error with
// the reader's line, or when a sample arrives without its bytes) and run src.repairs;
// validate it into a closed manifold, one check per call, then the gate (the validator's
// line) and the mesh (true once `input` is made); find the homology generators, a piece per
// call (true once found); then
// measure the base geometry, assemble the field solver and factorise it for about budget_ms
// per call, each a call of its own (true once ready).
std::shared_ptr<MeshStage> read_soup_stage(const MeshSource& src);
bool validate_mesh_stage(MeshStage& m);
std::string validate_mesh_step_name(const MeshStage& m);  // "checking the mesh: orientation"
bool generators_mesh_stage(MeshStage& m);  // one piece of SteppedHomology per call; true once found
std::string generators_mesh_step_name(const MeshStage& m);  // "finding the homology generators: the face tree"
bool factorise_mesh_stage(MeshStage& m, double budget_ms);
std::string factorise_mesh_step_name(const MeshStage& m);  // "factorising the surface's Laplacian (40%)"

// Field of "prescribed" mode in one step (a back-substitution on the factorised solver).
std::shared_ptr<FieldStage> designed_field_stage(const MeshStage& m, const SceneParams& p);
// Field of "smoothest" mode from its converged solver.
std::shared_ptr<FieldStage> smoothest_field_stage(const MeshStage& m, const RosyField& field);

}  // namespace bcs
