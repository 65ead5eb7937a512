#include "core/field/prescribed_field.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <queue>
#include <set>
#include <string>

#include "core/common/error.h"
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
  FaceFrames frames;
  std::vector<double> transport, defects;
  std::vector<double> loop_transport;               // sum of transport along each loop
  Eigen::SparseMatrix<double> Av, Ag;               // constraint rows (vertex 0 dropped) x edges
  std::optional<SteppedLDLT<double>> laplacian;     // Av Av^T
  bool ready = false;                                // laplacian factorised and the Schur complement built
  Eigen::MatrixXd Z;                                 // L^-1 C, C = Av Ag^T
  Eigen::MatrixXd CtAg;                              // C^T (dense, for the Schur right-hand side)
  Eigen::LDLT<Eigen::MatrixXd> schur;                // G - C^T L^-1 C
  std::vector<int> tree_order, tree_crossing;        // dual BFS: faces in order, entering halfedge

  explicit Impl(const SurfaceMesh& m) : mesh(m) {}
};

PrescribedFieldSolver::PrescribedFieldSolver(const SurfaceMesh& mesh, std::vector<DualLoop> generators, Factorise when)
    : impl_(std::make_unique<Impl>(mesh)) {
  Impl& I = *impl_;
  for (int h = 0; h < mesh.num_halfedges(); ++h)
    if (mesh.twin(h) < 0) throw MeshError("mesh has boundary edges: fields with prescribed singularities need a closed surface; add --fill-holes");
  I.loops = std::move(generators);
  I.frames = face_frames(mesh);
  I.transport = edge_transport(mesh, I.frames);
  I.defects = bcs::angle_defects(mesh);
  const int nv = mesh.num_vertices(), ne = mesh.num_edges(), ng = static_cast<int>(I.loops.size());

  auto sign = [&](int h) { return mesh.edge_halfedge(mesh.edge(h)) == h ? 1.0 : -1.0; };
  std::vector<Eigen::Triplet<double>> tv, tg;
  for (int v = 1; v < nv; ++v)
    for (int h : mesh.outgoing_halfedges(v)) {
      const int c = SurfaceMesh::prev(h);
      tv.emplace_back(v - 1, mesh.edge(c), sign(c));
    }
  I.loop_transport.assign(ng, 0.0);
  for (int i = 0; i < ng; ++i)
    for (int c : I.loops[i].halfedges) {
      tg.emplace_back(i, mesh.edge(c), sign(c));
      I.loop_transport[i] += crossing_transport(mesh, I.transport, c);
    }
  I.Av.resize(nv - 1, ne);
  I.Av.setFromTriplets(tv.begin(), tv.end());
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
  I.laplacian.emplace(I.Av * I.Av.transpose());  // connected: positive definite with vertex 0 dropped
  if (when == Factorise::now) prepare(std::numeric_limits<double>::infinity());
}

bool PrescribedFieldSolver::prepare(double budget_ms) {
  Impl& I = *impl_;
  if (I.ready) return true;
  if (!I.laplacian->step(budget_ms)) return false;
  if (!I.loops.empty()) {
    const Eigen::MatrixXd C = Eigen::MatrixXd(I.Av * I.Ag.transpose());
    I.Z = I.laplacian->solve(C);
    I.CtAg = C.transpose();
    const Eigen::MatrixXd G = Eigen::MatrixXd(I.Ag * I.Ag.transpose());
    I.schur.compute(G - I.CtAg * I.Z);
  }
  I.ready = true;
  return true;
}

double PrescribedFieldSolver::prepare_progress() const { return impl_->ready ? 1.0 : impl_->laplacian->progress(); }

PrescribedFieldSolver::~PrescribedFieldSolver() = default;

int PrescribedFieldSolver::num_generators() const { return static_cast<int>(impl_->loops.size()); }
const std::vector<DualLoop>& PrescribedFieldSolver::generators() const { return impl_->loops; }
const FaceFrames& PrescribedFieldSolver::frames() const { return impl_->frames; }
const std::vector<double>& PrescribedFieldSolver::transport() const { return impl_->transport; }
const std::vector<double>& PrescribedFieldSolver::angle_defects() const { return impl_->defects; }

PrescribedField PrescribedFieldSolver::solve(int N, const std::vector<Singularity>& sing,
                                             const std::vector<std::optional<int>>& holonomy) const {
  const Impl& I = *impl_;
  if (!I.ready) throw InternalError("PrescribedFieldSolver::solve before prepare() finished the factorisation");
  const SurfaceMesh& mesh = I.mesh;
  check_singularity_request(N, mesh.num_vertices(), mesh.euler_characteristic(), sing);
  const int ng = num_generators();
  if (holonomy.size() > static_cast<size_t>(ng))
    throw FieldError("holonomy given for generator " + std::to_string(holonomy.size() - 1) + " but the surface has " +
                     std::to_string(ng) + " generators (0.." + std::to_string(ng - 1) + ")");
  const double sector = kTwoPi / N;

  std::vector<int> k(mesh.num_vertices(), 0);
  for (const auto& s : sing) k[s.vertex] = s.k;
  Eigen::VectorXd bv(mesh.num_vertices() - 1);
  for (int v = 1; v < mesh.num_vertices(); ++v) bv[v - 1] = sector * k[v] - I.defects[v];

  const Eigen::VectorXd y0 = I.laplacian->solve(bv);  // the vertex-only (smoothest-holonomy) solution
  Eigen::VectorXd yg = Eigen::VectorXd::Zero(ng), yv = y0;
  std::vector<int> s(ng, 0);
  if (ng > 0) {
    // Real-valued holonomy of the vertex-only solution, in sectors: the smoothest choice
    // rounds it; a prescribed holonomy takes the nearest representative of its class.
    const Eigen::VectorXd delta0 = I.Av.transpose() * y0;
    const Eigen::VectorXd free_sum = I.Ag * delta0;
    const Eigen::VectorXd r = I.CtAg * y0;
    auto energy_of = [&](const std::vector<int>& sv) {
      Eigen::VectorXd rhs(ng);
      for (int i = 0; i < ng; ++i) rhs[i] = sector * sv[i] - I.loop_transport[i] - r[i];
      return rhs.dot(I.schur.solve(rhs));
    };
    for (int i = 0; i < ng; ++i) {
      const double sigma = (free_sum[i] + I.loop_transport[i]) / sector;
      if (i < static_cast<int>(holonomy.size()) && holonomy[i]) {
        const int h = ((*holonomy[i]) % N + N) % N;
        s[i] = h + N * static_cast<int>(std::lround((sigma - h) / N));
      } else {
        s[i] = static_cast<int>(std::lround(sigma));
      }
    }
    // Independent rounding is not the closest lattice point in the Schur metric: a short
    // local search (steps of 1 for free generators, N for fixed ones) fixes that.
    double best = energy_of(s);
    for (bool improved = true; improved;) {
      improved = false;
      for (int i = 0; i < ng; ++i) {
        const int step = (i < static_cast<int>(holonomy.size()) && holonomy[i]) ? N : 1;
        for (int dir : {-1, 1}) {
          std::vector<int> t = s;
          t[i] += dir * step;
          const double e = energy_of(t);
          if (e < best - 1e-12) {
            best = e;
            s = t;
            improved = true;
          }
        }
      }
    }
    Eigen::VectorXd rhs(ng);
    for (int i = 0; i < ng; ++i) rhs[i] = sector * s[i] - I.loop_transport[i] - r[i];
    yg = I.schur.solve(rhs);
    yv = y0 - I.Z * yg;
  }
  Eigen::VectorXd delta = I.Av.transpose() * yv;
  if (ng > 0) delta += I.Ag.transpose() * yg;

  PrescribedField out;
  out.rotation.assign(delta.data(), delta.data() + delta.size());
  out.energy = delta.squaredNorm();
  out.max_rotation_over_bound = delta.size() ? delta.cwiseAbs().maxCoeff() / (std::numbers::pi / N) : 0.0;
  out.holonomy.resize(ng);
  for (int i = 0; i < ng; ++i) out.holonomy[i] = ((s[i] % N) + N) % N;
  out.field.N = N;
  out.field.angle.assign(mesh.num_faces(), 0.0);
  for (size_t i = 1; i < I.tree_order.size(); ++i) {
    const int g = I.tree_order[i], c = I.tree_crossing[g];
    const int e = mesh.edge(c);
    const double d = mesh.edge_halfedge(e) == c ? delta[e] : -delta[e];
    out.field.angle[g] = std::remainder(out.field.angle[SurfaceMesh::face_of(c)] + crossing_transport(mesh, I.transport, c) + d, kTwoPi);
  }
  return out;
}

}  // namespace bcs
