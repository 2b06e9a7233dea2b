#include "analysis/lqr.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "dsdsa_error.hpp"
#include "number_text.hpp"

// SLICOT (Fortran 77, Debian libslicot-dev): SB02OD, the continuous or discrete algebraic
// Riccati equation by the generalized Schur method. Fortran passes everything by reference;
// gfortran appends the lengths of the CHARACTER arguments; LOGICAL is a 4-byte integer.
extern "C" void sb02od_(const char* dico, const char* jobb, const char* fact, const char* uplo,
                        const char* jobl, const char* sort, const int* n, const int* m,
                        const int* p, const double* a, const int* lda, const double* b,
                        const int* ldb, const double* q, const int* ldq, const double* r,
                        const int* ldr, const double* l, const int* ldl, double* rcond, double* x,
                        const int* ldx, double* alfar, double* alfai, double* beta, double* s,
                        const int* lds, double* t, const int* ldt, double* u, const int* ldu,
                        const double* tol, int* iwork, double* dwork, const int* ldwork, int* bwork,
                        int* info, size_t, size_t, size_t, size_t, size_t, size_t);

namespace dsdsa::analysis {
namespace {

/// A closed-loop eigenvalue with real part above -kStabilityMargin x the largest |eigenvalue|
/// is not stable (round-off of an imaginary-axis pair).
constexpr double kStabilityMargin = 1e-8;

std::string riccatiFailure(int info, int n) {
  switch (info) {
    case 1:
      return "the Hamiltonian pencil is singular (no solution)";
    case 2:
      return "the QZ algorithm failed";
    case 3:
      return "the eigenvalues could not be reordered";
    case 4:
      return "the eigenvalues changed after reordering (ill-conditioned)";
    case 5:
      return "the pencil does not have " + std::to_string(n) +
             " stable eigenvalues (a mode on the imaginary axis that the weights do not see, e.g. "
             "undamped vibration or libration weighted zero, or one the body torque cannot move)";
    case 6:
      return "the stable subspace is singular (no stabilizing solution)";
    default:
      return "INFO = " + std::to_string(info);
  }
}

}  // namespace

RiccatiSolution solveContinuousRiccati(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                       const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R) {
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(B.cols());
  const int nn = 2 * n + m, ld_n = std::max(1, n), ld_m = std::max(1, m);
  Eigen::MatrixXd a = A, b = B, q = Q, r = R, l = Eigen::MatrixXd::Zero(n, m);
  RiccatiSolution out;
  out.X.resize(n, n);
  std::vector<double> alfar(2 * n), alfai(2 * n), beta(2 * n);
  std::vector<double> s(static_cast<size_t>(nn) * nn), t(static_cast<size_t>(nn) * nn),
      u(static_cast<size_t>(2 * n) * 2 * n);
  const int ldwork = std::max({7 * nn + 16, 16 * n, 2 * n + m, 3 * m}) * 4;
  std::vector<double> dwork(static_cast<size_t>(ldwork));
  std::vector<int> iwork(static_cast<size_t>(std::max({1, m, 2 * n}))), bwork(2 * n);
  const int ld2n = std::max(1, 2 * n);
  const double tol = 0.0;  // default: EPS
  int info = 0;
  sb02od_("C", "B", "N", "U", "Z", "S", &n, &m, &n, a.data(), &ld_n, b.data(), &ld_n, q.data(),
          &ld_n, r.data(), &ld_m, l.data(), &ld_n, &out.rcond, out.X.data(), &ld_n, alfar.data(),
          alfai.data(), beta.data(), s.data(), &nn, t.data(), &nn, u.data(), &ld2n, &tol,
          iwork.data(), dwork.data(), &ldwork, bwork.data(), &info, 1, 1, 1, 1, 1, 1);
  if (info != 0)
    throw InputError("control: lqr: SLICOT SB02OD found no stabilizing Riccati solution: " +
                     riccatiFailure(info, n));
  // SB02OD returns the upper triangle's solution in full; make it exactly symmetric.
  out.X = 0.5 * (out.X + out.X.transpose()).eval();
  out.closed_loop_eigenvalues.resize(n);
  double largest = 0.0, rightmost = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    out.closed_loop_eigenvalues[i] = std::complex<double>(alfar[i], alfai[i]) / beta[i];
    largest = std::max(largest, std::abs(out.closed_loop_eigenvalues[i]));
    rightmost = std::max(rightmost, out.closed_loop_eigenvalues[i].real());
  }
  // An imaginary-axis pair the weights do not see comes back with a round-off real part:
  // the solution is then not stabilizing (SB02OD's INFO = 5 in exact arithmetic).
  if (!(rightmost < -kStabilityMargin * largest))
    throw InputError("control: lqr: SLICOT SB02OD found no stabilizing Riccati solution: " +
                     riccatiFailure(5, n) + "; closed-loop eigenvalue with real part " +
                     numberText(rightmost));
  return out;
}

model::State lqrReferenceState(const model::ControlSpec& c, const model::State& initial) {
  model::State s = initial;
  s.q.head<3>() = c.reference_rad;
  s.qd.setZero();
  return s;
}

LqrDesign designLqr(const model::Spacecraft& sc, const model::State& initial) {
  if (!sc.description().control || sc.description().control->law != model::ControlLaw::Lqr)
    throw InputError("control: designLqr needs a [control] table with law = \"lqr\"");
  const model::ControlSpec& c = *sc.description().control;
  model::SpacecraftDescription open_d = sc.description();
  open_d.control.reset();
  const model::Spacecraft open(open_d);
  LqrDesign d;
  const model::State x0 = lqrReferenceState(c, initial);
  d.model = stateSpace(open, x0);
  const int n = sc.dof();
  d.Q = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  for (int i = 0; i < n; ++i) {
    const bool angle = sc.layout().isAngle(i);
    d.Q(i, i) = angle ? c.q_angle : c.q_modal;
    d.Q(n + i, n + i) = angle ? c.q_rate : c.q_modal;
  }
  d.R = c.r_torque * Eigen::Matrix3d::Identity();
  d.riccati = solveContinuousRiccati(d.model.A, d.model.B, d.Q, d.R);
  d.K = d.R.llt().solve(d.model.B.transpose() * d.riccati.X);
  d.reference.resize(2 * n);
  d.reference << x0.q, x0.qd;
  return d;
}

void fillLqrGain(model::SpacecraftDescription& d, const model::State& initial) {
  const LqrDesign design = designLqr(model::Spacecraft(d), initial);
  d.control->lqr_gain = design.K;
  d.control->lqr_reference_state = design.reference;
}

}  // namespace dsdsa::analysis
