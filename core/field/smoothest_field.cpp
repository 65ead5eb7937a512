#include "core/field/smoothest_field.h"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <complex>

#include "core/common/error.h"
#include "core/common/stopwatch.h"
#include "core/field/laplacian_assembly.h"
#include "core/linalg/thin_block.h"
#include "core/mesh/geometry.h"

namespace bcs {

namespace {
using C = std::complex<double>;
constexpr double kShift = 1e-8;
constexpr int kBlock = 4;

using Small = ThinSmall;
static_assert(kBlock == kThinWidth);

// The Cholesky QR of W (W = Q R, Q^H M Q = I) in two halves, so each is a pass or two over
// W: R with R^H R = W^H M W, false where W is too ill-conditioned for it (a pivot below 1e-6
// of the largest); then W <- W R^-1.
bool cholesky_factor(const Eigen::MatrixXcd& W, const Eigen::VectorXd& area, Small& R) {
  const Small G = weighted_gram(W, area);
  const Eigen::LLT<Small> llt(0.5 * (G + G.adjoint()));
  if (llt.info() != Eigen::Success) return false;
  const Eigen::Matrix<double, kBlock, 1> d = llt.matrixLLT().diagonal().real();
  if (!(d.minCoeff() > 1e-6 * d.maxCoeff())) return false;
  R = llt.matrixU();
  return true;
}

void divide_by(Eigen::MatrixXcd& W, const Small& R) {
  times_small(W, R.triangularView<Eigen::Upper>().solve(Small::Identity()), true);
}
}  // namespace

struct SmoothestFieldSolver::Impl {
  // The set-up (prepare() units): the mesh and its transport until the matrix is built.
  const SurfaceMesh* mesh = nullptr;
  const std::vector<double>* transport = nullptr;
  std::vector<C> rho;  // exp(i N transport) per edge
  size_t rotations_done = 0;
  Eigen::Index start_rows = 0;  // rows of the start block X made
  Eigen::SparseMatrix<C> A;
  std::optional<SteppedLDLT<C>> solver;
  Eigen::VectorXd area, sqrt_area;
  Eigen::MatrixXcd X;
  // The iteration in progress, one unit after another: the block solve W = A^-1 M X (in
  // pieces), then the Rayleigh-Ritz passes: the Gram matrices of W and R1, Q = W R1^-1 and R2,
  // Q R2^-1 and the small eigenproblem's rotation. What a unit leaves for the next:
  enum class Unit { solve, first_factor, second_factor, rotate };
  Unit next = Unit::solve;
  std::optional<SteppedLDLT<C>::SteppedSolve> solving;
  Eigen::MatrixXcd W, Q, small;
  Small R1, R2;
  // How long each Rayleigh-Ritz unit took last time: one that would not fit in what is left
  // of a call's budget waits for the next call (unmeasured: it starts a call).
  static constexpr double kUnmeasured = std::numeric_limits<double>::infinity();
  double unit_ms[4] = {0, kUnmeasured, kUnmeasured, kUnmeasured};
};

SmoothestFieldSolver::SmoothestFieldSolver(const SurfaceMesh& mesh, const std::vector<double>& transport, int N,
                                           Factorise when)
    : impl_(std::make_unique<Impl>()), N_(N) {
  check_rosy_n(N);
  if (static_cast<int>(transport.size()) != mesh.num_edges())
    throw InternalError("SmoothestFieldSolver: one transport angle per edge");
  const int nf = mesh.num_faces();
  Impl& m = *impl_;
  m.mesh = &mesh;
  m.transport = &transport;
  m.area.resize(nf);
  double total = 0;
  for (int f = 0; f < nf; ++f) total += m.area[f] = face_area(mesh, f);
  m.area *= nf / total;  // mean 1: keeps the shift well scaled
  m.sqrt_area = m.area.cwiseSqrt();
  m.rho.resize(mesh.num_edges());
  // Plain inverse iteration converges like lambda1/lambda2, close to 1 on surfaces with
  // near-degenerate optima (tori, symmetric shapes). Subspace iteration on a block of vectors
  // with a Rayleigh-Ritz step converges like lambda1/lambda(b+1) instead.
  m.X.resize(nf, kBlock);
  if (when == Factorise::now) prepare(std::numeric_limits<double>::infinity());
}

SmoothestFieldSolver::~SmoothestFieldSolver() = default;

bool SmoothestFieldSolver::prepare(double budget_ms) {
  Impl& m = *impl_;
  const auto t0 = std::chrono::steady_clock::now();
  // The set-up's units (the sines and cosines are most of it: 1.1 M at 200k faces), in blocks
  // of rows with the clock read between them: the rotations, the matrix, the start block.
  constexpr int kRowsPerBlock = 4096;
  // A call that set up anything leaves the factorisation to the next: its first unit (the
  // ordering) is long and cannot be cut short.
  bool worked = false;
  const auto out_of_time = [&] {
    worked = true;
    return ms_since(t0) >= budget_ms;
  };
  while (m.rotations_done < m.rho.size()) {
    const size_t end = std::min(m.rho.size(), m.rotations_done + kRowsPerBlock);
    for (size_t e = m.rotations_done; e < end; ++e) m.rho[e] = std::polar(1.0, N_ * (*m.transport)[e]);  // carries z_f into g's frame
    m.rotations_done = end;
    if (out_of_time()) return false;
  }
  const bool in_steps = budget_ms < std::numeric_limits<double>::infinity();
  if (m.mesh && worked && in_steps) return false;  // the matrix starts a call of its own
  if (m.mesh) {  // the matrix: a unit that ends its call (fresh pages are much of its cost)
    m.A = connection_laplacian(*m.mesh, m.rho, kShift * m.area);
    std::vector<C>().swap(m.rho);
    m.mesh = nullptr;
    m.transport = nullptr;
    if (in_steps) return false;
  }
  if (!m.solver) {  // the factorisation's copy of it
    m.solver.emplace(m.A);
    if (out_of_time()) return false;
  }
  const Eigen::Index nf = m.X.rows();
  while (m.start_rows < nf) {
    const Eigen::Index end = std::min<Eigen::Index>(nf, m.start_rows + kRowsPerBlock);
    for (int j = 0; j < kBlock; ++j)
      for (Eigen::Index f = m.start_rows; f < end; ++f) m.X(f, j) = std::polar(1.0, 0.37 * static_cast<int>(f) * (j + 1) + 0.11 * j);
    m.start_rows = end;
    if (out_of_time()) return false;
  }
  if (worked && in_steps) return m.solver->done();
  return m.solver->done() || m.solver->step(budget_ms - ms_since(t0));
}

bool SmoothestFieldSolver::set_up() const { return impl_->solver && impl_->start_rows == impl_->X.rows(); }

double SmoothestFieldSolver::setup_progress() const {
  // Weighted by their sines and cosines: a rotation per edge, four per face for the start block.
  const Impl& m = *impl_;
  const double edges = static_cast<double>(m.rho.size() ? m.rho.size() : 1), rows = static_cast<double>(std::max<Eigen::Index>(m.X.rows(), 1));
  if (set_up()) return 1.0;
  if (m.mesh) return 0.25 * static_cast<double>(m.rotations_done) / edges;
  if (!m.solver) return 0.3;
  return 0.35 + 0.65 * static_cast<double>(m.start_rows) / rows;
}

double SmoothestFieldSolver::prepare_progress() const { return impl_->solver ? impl_->solver->progress() : 0.0; }

bool SmoothestFieldSolver::iterate() { return iterate_for(std::numeric_limits<double>::infinity()); }

double SmoothestFieldSolver::solve_progress() const {
  const Impl& m = *impl_;
  if (m.next != Impl::Unit::solve) return 1.0;
  return m.solving ? m.solving->progress() : 0.0;
}

bool SmoothestFieldSolver::solved() const { return impl_->next != Impl::Unit::solve; }

bool SmoothestFieldSolver::iterate_for(double budget_ms) {
  if (done_) return true;
  const auto t0 = std::chrono::steady_clock::now();
  Impl& m = *impl_;
  if ((!set_up() || !m.solver->done()) && !prepare(budget_ms)) return false;
  // W = A^-1 M X; Rayleigh-Ritz on its span. Q = W R^-1 (M-orthonormal, Cholesky QR twice:
  // once is not orthonormal to rounding when W is ill-conditioned, as in the first
  // iterations) and, since A W = M X, Q^H A Q = R^-H (W^H M X) R^-1: no product with A.
  using Unit = Impl::Unit;
  const auto householder = [&] {  // Householder QR of M^1/2 W, then Q^H A Q from A
    const Eigen::Index nf = m.W.rows();
    Eigen::MatrixXcd Y = m.sqrt_area.asDiagonal() * m.W;
    Eigen::HouseholderQR<Eigen::MatrixXcd> qr(Y);
    Y = qr.householderQ() * Eigen::MatrixXcd::Identity(nf, kBlock);
    m.Q = m.sqrt_area.cwiseInverse().asDiagonal() * Y;
    m.small = m.Q.adjoint() * (m.A * m.Q);
  };
  bool ritz = false;  // Q and small ready: the last unit rotates Q to the Ritz vectors
  bool first = true;
  do {
    const Unit unit = m.next;
    double& unit_ms = m.unit_ms[static_cast<int>(unit)];
    if (!first && unit != Unit::solve && ms_since(t0) + unit_ms > budget_ms) break;
    first = false;
    const auto t1 = std::chrono::steady_clock::now();
    switch (unit) {
      case Unit::solve:
        if (!m.solving) m.solving.emplace(m.solver->start_solve(m.area.asDiagonal() * m.X));
        if (m.solving->step(budget_ms - ms_since(t0))) {
          m.solving->result(m.W);  // into the last iteration's storage
          m.solving.reset();
          m.next = Unit::first_factor;
        }
        break;
      case Unit::first_factor:
        m.small = weighted_gram(m.W, m.area, m.X);  // W^H M X
        m.Q = m.W;  // a copy into Q's storage
        if (cholesky_factor(m.Q, m.area, m.R1)) m.next = Unit::second_factor;
        else householder(), ritz = true;
        break;
      case Unit::second_factor:
        divide_by(m.Q, m.R1);
        if (cholesky_factor(m.Q, m.area, m.R2)) m.next = Unit::rotate;
        else householder(), ritz = true;
        break;
      case Unit::rotate: {
        divide_by(m.Q, m.R2);
        const Small R = m.R2 * m.R1;  // W = Q R
        const auto U = R.triangularView<Eigen::Upper>();
        m.small = U.adjoint().solve(U.solve<Eigen::OnTheRight>(m.small));
        ritz = true;
        break;
      }
    }
    if (ritz) {  // the Ritz vectors: the next iterate
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> es(0.5 * (m.small + m.small.adjoint()));
      times_small(m.Q, es.eigenvectors());
      m.X.swap(m.Q);  // Q keeps the old X's storage for the next iteration
      m.next = Unit::solve;
      lambda_ = es.eigenvalues()[0] - kShift;
      ++iterations_;
      done_ = (prev_ >= 0 && std::abs(prev_ - lambda_) <= 1e-4 * std::abs(lambda_)) || iterations_ >= kMaxIterations;
      prev_ = lambda_;
    }
    unit_ms = ms_since(t1);
  } while (!ritz && ms_since(t0) < budget_ms);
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
