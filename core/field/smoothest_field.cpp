#include "core/field/smoothest_field.h"

#include <Eigen/Dense>
#include <cmath>
#include <optional>
#include <complex>

#include "core/common/error.h"
#include "core/mesh/geometry.h"

namespace bcs {

namespace {
using C = std::complex<double>;
constexpr double kShift = 1e-8;
constexpr int kBlock = 4;
}  // namespace

struct SmoothestFieldSolver::Impl {
  Eigen::SparseMatrix<C> A;
  std::optional<SteppedLDLT<C>> solver;
  Eigen::VectorXd area, sqrt_area;
  Eigen::MatrixXcd X;
};

SmoothestFieldSolver::SmoothestFieldSolver(const SurfaceMesh& mesh, const std::vector<double>& transport, int N,
                                           Factorise when)
    : impl_(std::make_unique<Impl>()), N_(N) {
  check_rosy_n(N);
  const int nf = mesh.num_faces();
  Impl& m = *impl_;
  m.area.resize(nf);
  double total = 0;
  for (int f = 0; f < nf; ++f) total += m.area[f] = face_area(mesh, f);
  m.area *= nf / total;  // mean 1: keeps the shift well scaled

  std::vector<Eigen::Triplet<C>> t;
  t.reserve(4 * mesh.num_edges());
  std::vector<double> diag(nf, 0.0);
  for (int e = 0; e < mesh.num_edges(); ++e) {
    const int h = mesh.edge_halfedge(e), tw = mesh.twin(h);
    if (tw < 0) continue;
    const int f = SurfaceMesh::face_of(h), g = SurfaceMesh::face_of(tw);
    const C rho = std::polar(1.0, N * transport[e]);  // carries z_f into g's frame
    diag[f] += 1;
    diag[g] += 1;
    t.emplace_back(g, f, -rho);
    t.emplace_back(f, g, -std::conj(rho));
  }
  for (int f = 0; f < nf; ++f) t.emplace_back(f, f, C(diag[f] + kShift * m.area[f], 0));
  m.A.resize(nf, nf);
  m.A.setFromTriplets(t.begin(), t.end());
  m.solver.emplace(m.A);
  if (when == Factorise::now) m.solver->factorise();
  m.sqrt_area = m.area.cwiseSqrt();
  // Plain inverse iteration converges like lambda1/lambda2, close to 1 on surfaces with
  // near-degenerate optima (tori, symmetric shapes). Subspace iteration on a block of vectors
  // with a Rayleigh-Ritz step converges like lambda1/lambda(b+1) instead.
  m.X.resize(nf, kBlock);
  for (int j = 0; j < kBlock; ++j)
    for (int f = 0; f < nf; ++f) m.X(f, j) = std::polar(1.0, 0.37 * f * (j + 1) + 0.11 * j);
}

SmoothestFieldSolver::~SmoothestFieldSolver() = default;

bool SmoothestFieldSolver::prepare(double budget_ms) { return impl_->solver->done() || impl_->solver->step(budget_ms); }
double SmoothestFieldSolver::prepare_progress() const { return impl_->solver->progress(); }

bool SmoothestFieldSolver::iterate() {
  if (done_) return true;
  Impl& m = *impl_;
  if (!m.solver->done()) m.solver->factorise();
  const Eigen::Index nf = m.X.rows();
  m.X = m.solver->solve(Eigen::MatrixXcd(m.area.asDiagonal() * m.X));
  // M-orthonormalise (QR of M^1/2 X), then Rayleigh-Ritz in the block.
  Eigen::MatrixXcd Y = m.sqrt_area.asDiagonal() * m.X;
  Eigen::HouseholderQR<Eigen::MatrixXcd> qr(Y);
  Y = qr.householderQ() * Eigen::MatrixXcd::Identity(nf, kBlock);
  m.X = m.sqrt_area.cwiseInverse().asDiagonal() * Y;
  const Eigen::MatrixXcd AX = m.A * m.X;
  const Eigen::MatrixXcd small = m.X.adjoint() * AX;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> es(0.5 * (small + small.adjoint()));
  m.X = m.X * es.eigenvectors();
  lambda_ = es.eigenvalues()[0] - kShift;
  ++iterations_;
  done_ = (prev_ >= 0 && std::abs(prev_ - lambda_) <= 1e-4 * std::abs(lambda_)) || iterations_ >= kMaxIterations;
  prev_ = lambda_;
  return done_;
}

RosyField SmoothestFieldSolver::field() const {
  const Eigen::Index nf = impl_->X.rows();
  RosyField field{N_, std::vector<double>(nf)};
  for (Eigen::Index f = 0; f < nf; ++f) field.angle[f] = std::arg(impl_->X(f, 0)) / N_;
  return field;
}

RosyField smoothest_field(const SurfaceMesh& mesh, const FaceFrames& frames, const std::vector<double>& transport,
                          int N, SmoothestFieldStats* stats) {
  (void)frames;
  SmoothestFieldSolver solver(mesh, transport, N);
  while (!solver.iterate()) {
  }
  if (stats) *stats = solver.stats();
  return solver.field();
}

}  // namespace bcs
