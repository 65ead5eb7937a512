#include "core/scene/scene_stages.h"

#include <span>

#include "core/common/error.h"
#include "core/common/quoted.h"
#include "core/field/designed_field.h"
#include "core/mesh/io/mesh_io.h"
#include "core/mesh/primitives.h"
#include "core/mesh/repair/require_closed_manifold.h"

namespace bcs {

std::shared_ptr<MeshStage> read_soup_stage(const MeshSource& src) {
  auto st = std::make_shared<MeshStage>();
  if (src.kind == MeshSourceKind::primitive) {
    st->soup = make_primitive(src.name, src.faces);
  } else {
    const std::string* bytes = src.data.get();
    if (!bytes)
      throw Error("the " + std::string(enum_name(kMeshSourceKindNames, src.kind)) + " mesh " + bcs::quoted(src.name) +
                  " was not provided to the scene");
    const auto* p = reinterpret_cast<const std::uint8_t*>(bytes->data());
    LoadOptions load;  // glTF is welded by the reader itself
    st->soup = read_mesh_from_memory(std::span<const std::uint8_t>(p, bytes->size()), mesh_format_from_path(src.name),
                                     src.name, load);
  }
  st->repairs = apply_repairs(st->soup, src.repairs);
  return st;
}

bool validate_mesh_stage(MeshStage& m) {
  if (!m.validation) m.validation = std::make_unique<SteppedValidation>(m.soup);
  if (!m.validation->done()) {
    m.validation->step();
    return false;
  }
  require_closed_manifold(m.validation->report());
  m.input = SurfaceMesh::from_soup(m.soup);  // a step of its own: as long as the longest check
  m.validation.reset();
  return true;
}

std::string validate_mesh_step_name(const MeshStage& m) {
  const std::string next = m.validation ? m.validation->next_check() : "edges";
  return "checking the mesh: " + (next.empty() ? std::string("building its halfedges") : next);
}

bool generators_mesh_stage(MeshStage& m) {
  if (!m.homology) m.homology = std::make_unique<SteppedHomology>(m.input);
  if (!m.homology->step()) return false;
  m.generators = m.homology->take().dual_loops;
  m.homology.reset();
  return true;
}

std::string generators_mesh_step_name(const MeshStage& m) {
  return "finding the homology generators: " + (m.homology ? m.homology->next_piece() : std::string("checks"));
}

bool factorise_mesh_stage(MeshStage& m, double budget_ms) {
  if (!m.geometry) {
    m.geometry = measure_base_geometry(m.input);
    return false;
  }
  if (!m.solver) {
    m.solver = std::make_unique<PrescribedFieldSolver>(m.input, m.generators, Factorise::in_steps,
                                                       std::vector<double>{}, m.geometry);
    return false;
  }
  return m.solver->prepare(budget_ms);
}

std::string factorise_mesh_step_name(const MeshStage& m) {
  if (!m.geometry) return "measuring the surface: frames, angles, transport";
  if (!m.solver) return "assembling the surface's Laplacian: constraints";
  if (!m.solver->assembled()) return "assembling the surface's Laplacian: the product";
  return "factorising the surface's Laplacian (" + std::to_string(static_cast<int>(100 * m.solver->prepare_progress())) + "%)";
}

std::shared_ptr<FieldStage> designed_field_stage(const MeshStage& m, const SceneParams& p) {
  auto st = std::make_shared<FieldStage>();
  std::vector<std::optional<int>> hol = p.holonomy;
  hol.resize(m.generators.size());
  DesignedField d = design_field(m.input, m.generators, *m.solver, p.N, p.singularities, hol);
  st->mesh = std::move(d.mesh);
  st->generators = std::move(d.generators);
  st->field = std::move(d.field);
  st->faces_added = d.faces_added;
  st->analysis = std::move(d.analysis);
  st->geometry = std::move(d.geometry);
  return st;
}

std::shared_ptr<FieldStage> smoothest_field_stage(const MeshStage& m, const RosyField& field) {
  auto st = std::make_shared<FieldStage>();
  st->field = field;
  st->mesh = m.input;
  st->generators = m.generators;
  st->analysis = analyze_field(st->mesh, m.solver->transport(), m.solver->angle_defects(), st->field, st->generators);
  st->geometry = m.solver->geometry();
  return st;
}

}  // namespace bcs
