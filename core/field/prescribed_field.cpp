#include "core/field/prescribed_field.h"

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <queue>
#include <set>
#include <string>

#include "core/common/error.h"
#include "core/common/stopwatch.h"
#include "core/field/laplacian_assembly.h"
#include "core/field/transport.h"
#include "core/mesh/geometry.h"

namespace bcs {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

std::string surface_name(int chi) {
  if (chi == 2) return "a sphere";
  if (chi == 0) return "a torus";
  if (chi % 2 == 0 && chi < 0) return "a genus-" + std::to_string((2 - chi) / 2) + " surface";
  return "a surface with chi = " + std::to_string(chi);
}

}  // namespace

void check_singularity_request(int N, int num_vertices, int chi, const std::vector<Singularity>& sing) {
  check_rosy_n(N);
  std::set<int> seen;
  long long sum = 0;
  for (const auto& s : sing) {
    if (s.vertex < 0 || s.vertex >= num_vertices)
      throw FieldError("singularity at vertex " + std::to_string(s.vertex) + ": the mesh has vertices 0.." +
                       std::to_string(num_vertices - 1));
    if (!seen.insert(s.vertex).second)
      throw FieldError("vertex " + std::to_string(s.vertex) + " is given twice: merge into one singularity (sum the k)");
    sum += s.k;
  }
  const long long need = static_cast<long long>(N) * chi;
  if (sum != need) {
    const long long diff = need - sum;  // what must be added
    const int d = static_cast<int>(diff);
    throw FieldError("indices sum to " + index_string(static_cast<int>(sum), N) + " but " + surface_name(chi) +
                     " needs " + std::to_string(chi) + ": add a singularity of index " + index_string(d, N) +
                     " or remove one of " + (d < 0 ? "+" : "") + index_string(-d, N));
  }
}

struct PrescribedFieldSolver::Impl {
  const SurfaceMesh& mesh;
  std::vector<DualLoop> loops;
  std::shared_ptr<const BaseGeometry> geometry;      // frames, transport, corner angles, defects
  std::vector<double> loop_transport;               // sum of transport along each loop
  Eigen::SparseMatrix<double> Av, Ag;               // constraint rows (vertex 0 dropped) x edges
  Eigen::VectorXd inv_weight;                        // 1 / w_e; empty: every w_e = 1
  std::vector<double> edge_weight;                   // until the Laplacian is built
  std::optional<SteppedLDLT<double>> laplacian;     // Av W^-1 Av^T
  bool ready = false;                                // laplacian factorised and the Schur complement built
  std::optional<SteppedLDLT<double>::SteppedSolve> schur_solve;  // Z, in prepare() steps
  Eigen::MatrixXd Z;                                 // L^-1 C, C = Av Ag^T
  Eigen::MatrixXd CtAg;                              // C^T (dense, for the Schur right-hand side)
  Eigen::LDLT<Eigen::MatrixXd> schur;                // G - C^T L^-1 C
  std::vector<int> tree_order, tree_crossing;        // dual BFS: faces in order, entering halfedge

  explicit Impl(const SurfaceMesh& m) : mesh(m) {}
  // Av W^-1 Av^T for edge weights w (empty: all 1); sets inv_weight. Positive definite for a
  // connected mesh, vertex 0 being dropped.
  Eigen::SparseMatrix<double> weighted_laplacian(const std::vector<double>& edge_weight) {
    if (edge_weight.empty()) {
      inv_weight.resize(0);
    } else {
      if (static_cast<Eigen::Index>(edge_weight.size()) != Av.cols()) throw InternalError("PrescribedFieldSolver: one weight per edge");
      inv_weight = Eigen::Map<const Eigen::VectorXd>(edge_weight.data(), Av.cols()).cwiseInverse();
    }
    return weighted_outer_product(Av, inv_weight);  // Av W^-1 Av^T
  }
};

PrescribedFieldSolver::PrescribedFieldSolver(const SurfaceMesh& mesh, std::vector<DualLoop> generators, Factorise when,
                                             const std::vector<double>& edge_weight,
                                             std::shared_ptr<const BaseGeometry> geometry)
    : impl_(std::make_unique<Impl>(mesh)) {
  Impl& I = *impl_;
  for (int h = 0; h < mesh.num_halfedges(); ++h)
    if (mesh.twin(h) < 0) throw MeshError("mesh has boundary edges: fields with prescribed singularities need a closed surface; add --fill-holes");
  I.loops = std::move(generators);
  I.geometry = geometry ? std::move(geometry) : measure_base_geometry(mesh);
  const int ne = mesh.num_edges(), ng = static_cast<int>(I.loops.size());

  auto sign = [&](int h) { return mesh.edge_halfedge(mesh.edge(h)) == h ? 1.0 : -1.0; };
  std::vector<Eigen::Triplet<double>> tg;
  I.loop_transport.assign(ng, 0.0);
  for (int i = 0; i < ng; ++i)
    for (int c : I.loops[i].halfedges) {
      tg.emplace_back(i, mesh.edge(c), sign(c));
      I.loop_transport[i] += crossing_transport(mesh, I.geometry->transport, c);
    }
  I.Av = vertex_constraint_rows(mesh);
  I.Ag.resize(ng, ne);
  I.Ag.setFromTriplets(tg.begin(), tg.end());
  // Dual spanning tree (BFS from face 0) for integrating rotations into angles.
  std::vector<char> seen(mesh.num_faces(), 0);
  I.tree_order.reserve(mesh.num_faces());
  I.tree_crossing.assign(mesh.num_faces(), -1);
  std::queue<int> q;
  q.push(0);
  seen[0] = 1;
  while (!q.empty()) {
    const int f = q.front();
    q.pop();
    I.tree_order.push_back(f);
    for (int c = 0; c < 3; ++c) {
      const int h = SurfaceMesh::halfedge(f, c), g = SurfaceMesh::face_of(mesh.twin(h));
      if (seen[g]) continue;
      seen[g] = 1;
      I.tree_crossing[g] = h;
      q.push(g);
    }
  }
  if (static_cast<int>(I.tree_order.size()) != mesh.num_faces())
    throw MeshError("mesh is not connected: fields need one connected surface; add --largest-component");
  // The Laplacian itself (a product over the edges: 100 M instructions at 200k faces) is
  // prepare()'s first unit.
  I.edge_weight = edge_weight;
  if (when == Factorise::now) prepare(std::numeric_limits<double>::infinity());
}

bool PrescribedFieldSolver::assembled() const { return impl_->laplacian.has_value(); }

bool PrescribedFieldSolver::prepare(double budget_ms) {
  Impl& I = *impl_;
  if (I.ready) return true;
  const auto t0 = std::chrono::steady_clock::now();
  if (!I.laplacian) {
    I.laplacian.emplace(I.weighted_laplacian(I.edge_weight));
    std::vector<double>().swap(I.edge_weight);
    // The factorisation's first unit (the ordering) is long and cannot be cut short: it
    // starts in the next call.
    if (budget_ms < std::numeric_limits<double>::infinity()) return false;
  }
  if (!I.laplacian->done() && !I.laplacian->step(budget_ms - ms_since(t0))) return false;
  if (!I.loops.empty()) {
    // Z = L^-1 C: a solve on 2g columns, itself in pieces (150 M instructions at 200k faces).
    const auto weighted_Ag = [&] {
      return I.inv_weight.size() ? Eigen::SparseMatrix<double>(I.Ag * I.inv_weight.asDiagonal()) : I.Ag;
    };
    if (!I.schur_solve) {
      if (ms_since(t0) >= budget_ms) return false;
      const Eigen::MatrixXd C = Eigen::MatrixXd(I.Av * weighted_Ag().transpose());
      I.CtAg = C.transpose();
      I.schur_solve.emplace(I.laplacian->start_solve(C));
    }
    if (!I.schur_solve->step(budget_ms - ms_since(t0))) return false;
    I.Z = I.schur_solve->result();
    I.schur_solve.reset();
    const Eigen::MatrixXd G = Eigen::MatrixXd(I.Ag * weighted_Ag().transpose());
    I.schur.compute(G - I.CtAg * I.Z);
  }
  I.ready = true;
  return true;
}

void PrescribedFieldSolver::reweight(const std::vector<double>& edge_weight) {
  Impl& I = *impl_;
  I.schur_solve.reset();
  I.ready = false;
  if (!I.laplacian) {  // not built yet: built with these weights
    I.edge_weight = edge_weight;
    prepare(std::numeric_limits<double>::infinity());
    return;
  }
  I.laplacian->refactorise(I.weighted_laplacian(edge_weight));
  I.ready = false;
  prepare(std::numeric_limits<double>::infinity());
}

double PrescribedFieldSolver::prepare_progress() const {
  // The generators' solve (Z) counted as the last 3 %.
  const Impl& I = *impl_;
  if (I.ready) return 1.0;
  if (!I.laplacian) return 0.0;
  if (!I.laplacian->done()) return 0.97 * I.laplacian->progress();
  return 0.97 + 0.03 * (I.schur_solve ? I.schur_solve->progress() : 0.0);
}

PrescribedFieldSolver::~PrescribedFieldSolver() = default;

int PrescribedFieldSolver::num_generators() const { return static_cast<int>(impl_->loops.size()); }
const std::vector<DualLoop>& PrescribedFieldSolver::generators() const { return impl_->loops; }
const FaceFrames& PrescribedFieldSolver::frames() const { return impl_->geometry->frames; }
const std::vector<double>& PrescribedFieldSolver::transport() const { return impl_->geometry->transport; }
const std::vector<double>& PrescribedFieldSolver::angle_defects() const { return impl_->geometry->defects; }
const std::shared_ptr<const BaseGeometry>& PrescribedFieldSolver::geometry() const { return impl_->geometry; }

namespace {

// The generator sums s (in sectors) of the solution: the smoothest choice rounds the
// real-valued holonomy `sigma` of the vertex-only solution, a prescribed holonomy takes the
// nearest representative of its class; then a short local search in the Schur metric
// (independent rounding is not the closest lattice point; steps of 1 for free generators, N
// for fixed ones). `energy_of` is the Schur energy of a choice.
std::vector<int> choose_generator_sums(int N, const Eigen::VectorXd& sigma, const std::vector<std::optional<int>>& holonomy,
                                       const std::function<double(const std::vector<int>&)>& energy_of) {
  const int ng = static_cast<int>(sigma.size());
  auto fixed = [&](int i) { return i < static_cast<int>(holonomy.size()) && holonomy[i].has_value(); };
  std::vector<int> s(ng, 0);
  for (int i = 0; i < ng; ++i) {
    if (fixed(i)) {
      const int h = ((*holonomy[i]) % N + N) % N;
      s[i] = h + N * static_cast<int>(std::lround((sigma[i] - h) / N));
    } else {
      s[i] = static_cast<int>(std::lround(sigma[i]));
    }
  }
  double best = energy_of(s);
  for (bool improved = true; improved;) {
    improved = false;
    for (int i = 0; i < ng; ++i)
      for (int dir : {-1, 1}) {
        std::vector<int> t = s;
        t[i] += dir * (fixed(i) ? N : 1);
        const double e = energy_of(t);
        if (e < best - 1e-12) {
          best = e;
          s = t;
          improved = true;
        }
      }
  }
  return s;
}

}  // namespace

PrescribedField PrescribedFieldSolver::solve(int N, const std::vector<Singularity>& sing,
                                             const std::vector<std::optional<int>>& holonomy,
                                             const std::vector<double>& target) const {
  const Impl& I = *impl_;
  if (!I.ready) throw InternalError("PrescribedFieldSolver::solve before prepare() finished the factorisation");
  const SurfaceMesh& mesh = I.mesh;
  check_singularity_request(N, mesh.num_vertices(), mesh.euler_characteristic(), sing);
  const int ng = num_generators();
  if (holonomy.size() > static_cast<size_t>(ng))
    throw FieldError("holonomy given for generator " + std::to_string(holonomy.size() - 1) + " but the surface has " +
                     std::to_string(ng) + " generators (0.." + std::to_string(ng - 1) + ")");
  if (!target.empty() && static_cast<int>(target.size()) != mesh.num_edges())
    throw InternalError("PrescribedFieldSolver::solve: one target rotation per edge");
  const double sector = kTwoPi / N;

  // With a target t the unknown is delta - t: the same system with b - A t on the right.
  const Eigen::VectorXd t = target.empty() ? Eigen::VectorXd::Zero(mesh.num_edges())
                                           : Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(target.data(), target.size()));
  std::vector<int> k(mesh.num_vertices(), 0);
  for (const auto& s : sing) k[s.vertex] = s.k;
  Eigen::VectorXd bv(mesh.num_vertices() - 1);
  for (int v = 1; v < mesh.num_vertices(); ++v) bv[v - 1] = sector * k[v] - I.geometry->defects[v];
  if (!target.empty()) bv -= I.Av * t;
  auto weighted = [&](Eigen::VectorXd x) {
    if (I.inv_weight.size()) x.array() *= I.inv_weight.array();
    return x;
  };

  const Eigen::VectorXd y0 = I.laplacian->solve(bv);  // the vertex-only (smoothest-holonomy) solution
  Eigen::VectorXd yg = Eigen::VectorXd::Zero(ng), yv = y0;
  std::vector<int> s(ng, 0);
  if (ng > 0) {
    const Eigen::VectorXd sigma =
        (I.Ag * (t + weighted(I.Av.transpose() * y0)) + Eigen::Map<const Eigen::VectorXd>(I.loop_transport.data(), ng)) / sector;
    const Eigen::VectorXd r = I.CtAg * y0 + I.Ag * t;
    auto rhs_of = [&](const std::vector<int>& sv) {
      Eigen::VectorXd rhs(ng);
      for (int i = 0; i < ng; ++i) rhs[i] = sector * sv[i] - I.loop_transport[i] - r[i];
      return rhs;
    };
    s = choose_generator_sums(N, sigma, holonomy, [&](const std::vector<int>& sv) {
      const Eigen::VectorXd rhs = rhs_of(sv);
      return rhs.dot(I.schur.solve(rhs));
    });
    yg = I.schur.solve(rhs_of(s));
    yv = y0 - I.Z * yg;
  }
  Eigen::VectorXd a = I.Av.transpose() * yv;
  if (ng > 0) a += I.Ag.transpose() * yg;
  const Eigen::VectorXd delta = t + weighted(std::move(a));

  PrescribedField out;
  out.rotation.assign(delta.data(), delta.data() + delta.size());
  out.energy = delta.squaredNorm();
  out.max_rotation_over_bound = delta.size() ? delta.cwiseAbs().maxCoeff() / (std::numbers::pi / N) : 0.0;
  out.holonomy.resize(ng);
  for (int i = 0; i < ng; ++i) out.holonomy[i] = ((s[i] % N) + N) % N;
  out.field = integrate(N, out.rotation);
  return out;
}

RosyField PrescribedFieldSolver::integrate(int N, const std::vector<double>& rotation) const {
  const Impl& I = *impl_;
  const SurfaceMesh& mesh = I.mesh;
  RosyField field{N, std::vector<double>(mesh.num_faces(), 0.0)};
  for (size_t i = 1; i < I.tree_order.size(); ++i) {
    const int g = I.tree_order[i], c = I.tree_crossing[g];
    const int e = mesh.edge(c);
    const double d = mesh.edge_halfedge(e) == c ? rotation[e] : -rotation[e];
    field.angle[g] = std::remainder(field.angle[SurfaceMesh::face_of(c)] + crossing_transport(mesh, I.geometry->transport, c) + d, kTwoPi);
  }
  return field;
}

}  // namespace bcs
