#pragma once
// Validation report for ANY triangle soup (open, non-manifold, inconsistent, with NaNs):
// what a person needs to know before asking for a field or a cover. The checks, in the order
// validate runs them (one function each in validate.cpp), with their conventions:
//  - vertices and faces: only proper faces (three in-range, distinct vertex ids) enter
//    connectivity; faces with an out-of-range id are `invalid_faces`, faces repeating an id
//    count among the `degenerate_faces` (with zero-area ones); unused vertices are counted
//    apart; E counts distinct vertex pairs of proper faces;
//  - duplicate faces: the same vertex set as an earlier face;
//  - components: faces joined through shared edges, and their vertices (a vertex shared by
//    several components, a pinch between them, counts in each);
//  - edges: non-manifold (more than two faces) and boundary (one face) edges; boundary loops
//    are the connected pieces of the boundary edges: exact for a manifold mesh, a lower bound
//    where loops touch at a pinch vertex;
//  - pinch vertices: a non-manifold vertex is one whose faces form more than one fan (faces
//    joined through edges at that vertex);
//  - orientation: orientability and consistency, judged over edges with exactly two faces;
//  - Euler characteristic and genus: chi = (used vertices) - E + (proper faces), so unused
//    vertices do not change it; the genus per component and of the whole soup.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh/triangle_soup.h"

namespace bcs {

struct ComponentReport {
  int faces = 0, vertices = 0, edges = 0, chi = 0;
  int boundary_loops = 0;
  bool manifold = true;   // no non-manifold edge or vertex in it
  bool orientable = true;
  bool consistently_oriented = true;
  // (2 - chi - boundary loops) / 2 for an orientable manifold component, else none.
  std::optional<int> genus;
};

struct ValidationReport {
  std::string name;
  int V = 0, E = 0, F = 0;
  int chi = 0;
  int components = 0;
  int unused_vertices = 0;
  int boundary_edges = 0;
  std::vector<int> boundary_loop_lengths;  // edges per loop, longest first
  int nonmanifold_edges = 0;               // edges with more than two faces
  int nonmanifold_vertices = 0;            // pinch vertices
  bool orientable = true;
  bool consistently_oriented = true;
  int degenerate_faces = 0;                // zero area (relative tolerance) or a repeated id
  int duplicate_faces = 0;                 // same vertex set as an earlier face
  int invalid_faces = 0;                   // an out-of-range (or negative) vertex id
  int nonfinite_vertices = 0;              // a NaN or Inf coordinate
  std::vector<ComponentReport> component_reports;  // largest (most faces) first
  // Only for a closed, connected, orientable manifold without invalid data.
  std::optional<int> genus;

  int boundary_loops() const { return static_cast<int>(boundary_loop_lengths.size()); }
  bool closed() const { return boundary_edges == 0; }
  bool manifold() const { return nonmanifold_edges == 0 && nonmanifold_vertices == 0; }
};

// A face is degenerate when its area is below kDegenerateRelativeArea * (longest edge)^2,
// or its longest edge below kDegenerateRelativeArea * (bounding-box diagonal).
inline constexpr double kDegenerateRelativeArea = 1e-12;

ValidationReport validate(const TriangleSoup& soup);
std::vector<bool> degenerate_face_mask(const TriangleSoup& soup);

// validate() one check at a time, so an interactive caller stays responsive on a large mesh
// (a 200k-face soup takes hundreds of milliseconds in wasm in all). `soup` must outlive it.
// step() runs the next check and returns true once the report is complete; report() is
// valid then (it throws InternalError before). The report does not depend on the steps.
class SteppedValidation {
 public:
  explicit SteppedValidation(const TriangleSoup& soup);
  ~SteppedValidation();
  bool step();
  bool done() const;
  std::string next_check() const;  // what step() runs next ("orientation"), "" when done
  double progress() const;         // 0 .. 1, by checks run
  const ValidationReport& report() const;

 private:
  struct Checks;
  std::unique_ptr<Checks> checks_;
  int next_ = 0;
};

}  // namespace bcs
