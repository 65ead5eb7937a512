#include "core/field/smoothest_field.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <optional>

#include "core/common/error.h"
#include "core/mesh/geometry.h"

namespace bcs {

namespace {
using C = std::complex<double>;
constexpr double kShift = 1e-8;
}  // namespace

struct SmoothestFieldSolver::Impl {
  Eigen::SparseMatrix<C> A;
  std::optional<SteppedLDLT<C>> solver;
  Eigen::VectorXd area;
  // Krylov basis of T = A^-1 M, M-orthonormal; columns 0..size-1 span it, column `size` is the
  // next vector to expand. H = V^H M T V on the first `size` columns (Hermitian: T is
  // self-adjoint in the M inner product).
  Eigen::MatrixXcd V, H;
  int size = 0;
  Eigen::VectorXcd ritz = Eigen::VectorXcd::Ones(1);  // the top Ritz vector is V.leftCols(ritz.size()) * ritz
  double m_norm(const Eigen::VectorXcd& v) const { return std::sqrt(v.cwiseAbs2().dot(area)); }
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
  // Plain inverse iteration converges like lambda1/lambda2, close to 1 on surfaces with
  // near-degenerate optima (tori, symmetric shapes), and block subspace iteration like
  // lambda1/lambda(b+1) for b solves a step. Lanczos converges with the square root of the
  // relative gap instead (Kaniel-Paige): 25 single solves on the 40k-face torus, where block
  // iteration took 16 steps of 4 and stopped at 2e-4 above the smallest eigenvalue.
  const int width = std::min(kBasis, nf) + 1;
  m.V.resize(nf, width);
  m.H = Eigen::MatrixXcd::Zero(width, width);
  for (int f = 0; f < nf; ++f) m.V(f, 0) = std::polar(1.0, 0.37 * f);
  m.V.col(0) /= m.m_norm(m.V.col(0));
}

SmoothestFieldSolver::~SmoothestFieldSolver() = default;

bool SmoothestFieldSolver::prepare(double budget_ms) { return impl_->solver->done() || impl_->solver->step(budget_ms); }
double SmoothestFieldSolver::prepare_progress() const { return impl_->solver->progress(); }

bool SmoothestFieldSolver::iterate() {
  if (done_) return true;
  Impl& m = *impl_;
  if (!m.solver->done()) m.solver->factorise();
  const int j = m.size, n = j + 1;
  Eigen::VectorXcd w = m.solver->solve(Eigen::VectorXcd(m.area.asDiagonal() * m.V.col(j)));  // T v_j
  // Orthogonalise in the M inner product. First against the last two vectors, the three-term
  // recurrence, which takes out almost all of w; then one pass against the whole basis, for
  // the rounding that Lanczos otherwise lets grow along the converged Ritz vectors; and a
  // second pass where that one removed much (DGKS criterion: after a restart the kept Ritz
  // vectors are coupled to the new one, and one classical pass does not leave w orthogonal).
  const int lo = std::max(j - 1, 0);
  Eigen::VectorXcd h = Eigen::VectorXcd::Zero(n);
  for (int i = j; i >= lo; --i) {
    const C c = m.V.col(i).dot(m.area.asDiagonal() * w);
    w -= c * m.V.col(i);
    h[i] += c;
  }
  const auto basis = m.V.leftCols(n);
  for (int pass = 0; pass < 2; ++pass) {
    const double before = m.m_norm(w);
    const Eigen::VectorXcd c = basis.adjoint() * (m.area.asDiagonal() * w);
    w.noalias() -= basis * c;
    h += c;
    if (m.m_norm(w) > 0.7 * before) break;
  }
  const double beta = m.m_norm(w);
  m.H.col(j).head(n) = h;
  m.H.row(j).head(n) = h.adjoint();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> es(m.H.topLeftCorner(n, n));
  const double theta = es.eigenvalues()[n - 1];  // the largest of T: 1 / the smallest of A
  m.ritz = es.eigenvectors().col(n - 1);
  lambda_ = 1 / theta - kShift;
  residual_ = beta * std::abs(m.ritz[n - 1]) / theta;  // ||T y - theta y||_M / theta, ||y||_M = 1
  ++iterations_;
  // A basis of every face (a tiny mesh) is exact.
  done_ = residual_ <= kTolerance || iterations_ >= kMaxIterations || n == m.V.rows();
  if (done_) return true;
  m.V.col(n) = w / beta;
  m.size = n;
  if (n == m.V.cols() - 1) {
    // Thick restart: keep the top kKeep Ritz vectors and the next vector. H becomes diagonal
    // on the kept ones; their couplings to the next vector (beta times the Ritz vectors' last
    // coefficients) come out of the next step's orthogonalisation.
    const int keep = std::min(kKeep, n);
    const Eigen::MatrixXcd kept = m.V.leftCols(n) * es.eigenvectors().rightCols(keep);
    m.V.col(keep) = m.V.col(n);
    m.V.leftCols(keep) = kept;
    m.H.setZero();
    for (int i = 0; i < keep; ++i) m.H(i, i) = es.eigenvalues()[n - keep + i];
    m.size = keep;
    m.ritz = Eigen::VectorXcd::Unit(keep, keep - 1);
  }
  return false;
}

std::vector<std::complex<double>> SmoothestFieldSolver::power_vector() const {
  const Impl& m = *impl_;
  const Eigen::VectorXcd y = m.V.leftCols(m.ritz.size()) * m.ritz;
  return {y.data(), y.data() + y.size()};
}

RosyField SmoothestFieldSolver::field() const {
  const std::vector<C> y = power_vector();
  RosyField field{N_, std::vector<double>(y.size())};
  for (size_t f = 0; f < y.size(); ++f) field.angle[f] = std::arg(y[f]) / N_;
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
