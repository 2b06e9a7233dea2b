// The arcs' Jacobians from the variational equations with an interpolated Jacobian of the
// acceleration (analysis/periodic_shooting.hpp, flowInterpolated).
//
// Along a periodic solution the state is smooth (harmonics of the orbit), but the
// variational equations carry every free oscillation, e.g. a beam mode tens of times faster
// than the orbit: integrated together, the error control on Phi takes ~20 times the state's
// steps, each with the 4n differenced evaluations of q'' of J. Here J(theta) = d q''/d x is
// evaluated only at Chebyshev-Lobatto points of the arc, on the state integrated alone,
// and Phi' = [0 I; J(theta)] Phi is integrated with J's Chebyshev series (Clenshaw): no
// evaluation of q'' per step. The series is accepted when its last two coefficients are
// below PeriodicOptions::jacobian_series_tol times J's largest entry, or at the central
// differences' rounding error of J (J is no more accurate than that; else the points are
// doubled, up to 257; beyond that the caller integrates the variational equations directly).
#include <algorithm>
#include <limits>
#include <boost/numeric/odeint.hpp>
#include <cmath>

#include "analysis/periodic_shooting.hpp"
#include "dsdsa_error.hpp"
#include "dynamics/equations.hpp"

namespace dsdsa::analysis::detail {

namespace {

namespace odeint = boost::numeric::odeint;
using Buffer = std::vector<double>;
struct Runaway {};

Eigen::VectorXd accel(const model::Spacecraft& sc, double theta, const Eigen::VectorXd& x,
                      long& rhs) {
  const int n = sc.dof();
  model::State s;
  s.theta = theta;
  s.q = x.head(n);
  s.qd = x.tail(n);
  ++rhs;
  return dynamics::accelerations(sc, s);
}

/// d q''/d x (n x 2n) by central differences (second order), as the direct route; `noise`
/// becomes at least the largest rounding error of an entry, eps |q''| / h.
Eigen::MatrixXd accelJacobian(const model::Spacecraft& sc, double theta, const Eigen::VectorXd& x,
                              double step, long& rhs, double& noise) {
  const int m = static_cast<int>(x.size());
  Eigen::MatrixXd A(m / 2, m);
  Eigen::VectorXd xp = x;
  for (int j = 0; j < m; ++j) {
    const double h = step * std::max(1.0, std::abs(x[j]));
    xp[j] = x[j] + h;
    const Eigen::VectorXd ap = accel(sc, theta, xp, rhs);
    xp[j] = x[j] - h;
    const Eigen::VectorXd am = accel(sc, theta, xp, rhs);
    xp[j] = x[j];
    A.col(j) = (ap - am) / (2.0 * h);
    const double size = std::max(ap.cwiseAbs().maxCoeff(), am.cwiseAbs().maxCoeff());
    noise = std::max(noise, std::numeric_limits<double>::epsilon() * size / h);
  }
  return A;
}

/// J(theta) over [a, b] as a Chebyshev series sum c_k T_k(t), t = (2 theta - a - b)/(b - a).
class JacobianSeries {
 public:
  /// From the values at the Lobatto points t_j = cos(pi j / (K - 1)), j = 0 .. K-1.
  JacobianSeries(double a, double b, const std::vector<Eigen::MatrixXd>& f) : a_(a), b_(b) {
    const int K = static_cast<int>(f.size());
    c_.assign(f.size(), Eigen::MatrixXd::Zero(f[0].rows(), f[0].cols()));
    for (int k = 0; k < K; ++k) {
      for (int j = 0; j < K; ++j) {
        const double w = (j == 0 || j == K - 1) ? 0.5 : 1.0;
        c_[k] += (w * std::cos(M_PI * j * k / (K - 1))) * f[j];
      }
      c_[k] *= (k == 0 || k == K - 1 ? 1.0 : 2.0) / (K - 1);
    }
    b1_ = b2_ = b0_ = c_[0];
  }
  /// max |entry| of the last two coefficients (the truncation error's size).
  double tail() const {
    const size_t K = c_.size();
    return std::max(c_[K - 1].cwiseAbs().maxCoeff(), c_[K - 2].cwiseAbs().maxCoeff());
  }
  const Eigen::MatrixXd& at(double theta) const {  // Clenshaw
    const double t = (2.0 * theta - a_ - b_) / (b_ - a_);
    b1_.setZero();
    b2_.setZero();
    for (size_t k = c_.size() - 1; k >= 1; --k) {
      b0_ = c_[k] + 2.0 * t * b1_ - b2_;
      b2_ = b1_;
      b1_ = b0_;
    }
    b0_ = c_[0] + t * b1_ - b2_;
    return b0_;
  }

 private:
  double a_, b_;
  std::vector<Eigen::MatrixXd> c_;
  mutable Eigen::MatrixXd b0_, b1_, b2_;
};

/// The state alone at the K Lobatto points of [a, b] (ascending theta: j = K-1 .. 0, stored
/// at j); false when the integration failed.
bool statesAtNodes(const model::Spacecraft& sc, const Eigen::VectorXd& x0, double a, double b,
                   int K, const PeriodicOptions& opt, PeriodicWork& work,
                   std::vector<Eigen::VectorXd>& xs, std::vector<double>& thetas) {
  const int m = static_cast<int>(x0.size()), n = m / 2;
  thetas.resize(static_cast<size_t>(K));
  for (int j = 0; j < K; ++j)
    thetas[j] = j == 0       ? b
                : j == K - 1 ? a
                             : 0.5 * (a + b) + 0.5 * (b - a) * std::cos(M_PI * j / (K - 1));
  std::vector<double> times(thetas.rbegin(), thetas.rend());
  xs.assign(static_cast<size_t>(K), Eigen::VectorXd());
  Buffer y(x0.data(), x0.data() + m);
  long calls = 0;
  auto sys = [&](const Buffer& u, Buffer& du, double theta) {
    if (++calls > 13 * opt.max_steps) throw Runaway{};
    const Eigen::Map<const Eigen::VectorXd> x(u.data(), m);
    Eigen::Map<Eigen::VectorXd> dx(du.data(), m);
    dx.head(n) = x.tail(n);
    dx.tail(n) = accel(sc, theta, x, work.rhs);
  };
  int next = K - 1;
  auto keep = [&](const Buffer& u, double) {
    for (int i = 0; i < 3; ++i)
      if (!(std::abs(u[static_cast<size_t>(i)]) <= opt.max_angle_rad)) throw Runaway{};
    xs[static_cast<size_t>(next--)] = Eigen::Map<const Eigen::VectorXd>(u.data(), m);
  };
  auto stepper =
      odeint::make_controlled<odeint::runge_kutta_fehlberg78<Buffer>>(opt.atol, opt.rtol);
  try {
    work.steps += static_cast<long>(
        odeint::integrate_times(stepper, sys, y, times.begin(), times.end(), 0.05, keep));
  } catch (const Runaway&) {
    work.steps += calls / 13;
    return false;
  } catch (const EvaluationError&) {
    work.steps += calls / 13;
    return false;
  }
  return true;
}

}  // namespace

/// A series' tail within this many times eps |q''| / h is converged: the equations' own
/// rounding error is about cond(M) eps |q''|, not eps |q''| (measured on Test Config 1 after
/// the tape route of dynamics/: tails of 12.6 times eps |q''| / h at every K from 33 to 257).
constexpr double kNoiseFactor = 100.0;

OneOrbitMap flowInterpolated(const model::Spacecraft& sc, const Eigen::VectorXd& x0, double a,
                             double b, const PeriodicOptions& opt, PeriodicWork& work) {
  const int m = static_cast<int>(x0.size()), n = m / 2;
  OneOrbitMap out;
  std::vector<Eigen::VectorXd> xs;
  std::vector<double> thetas;
  for (int K = opt.jacobian_nodes; K <= 257; K = 2 * K - 1) {
    if (!statesAtNodes(sc, x0, a, b, K, opt, work, xs, thetas)) return out;
    std::vector<Eigen::MatrixXd> f(static_cast<size_t>(K));
    double scale = 0.0, noise = 0.0;
    try {
      for (int j = 0; j < K; ++j) {
        f[j] = accelJacobian(sc, thetas[j], xs[j], opt.jacobian_step, work.rhs, noise);
        scale = std::max(scale, f[j].cwiseAbs().maxCoeff());
      }
    } catch (const EvaluationError&) {
      return out;
    }
    const JacobianSeries J(a, b, f);
    // Converged below the tolerance, or to the differences' rounding noise (kNoiseFactor
    // times eps |q''| / h; measured on Test Config 1: a tail of ~3e-10 of J's largest entry
    // at every K from 33 to 257, the noise, where the tolerance is 1e-10).
    const double tail = J.tail();
    if (!(tail <= std::max(opt.jacobian_series_tol * scale, kNoiseFactor * noise))) continue;
    Buffer y(static_cast<size_t>(m * m), 0.0);
    for (int i = 0; i < m; ++i) y[static_cast<size_t>(i * m + i)] = 1.0;
    auto sys = [&](const Buffer& u, Buffer& du, double theta) {
      const Eigen::Map<const Eigen::MatrixXd> Phi(u.data(), m, m);
      Eigen::Map<Eigen::MatrixXd> dPhi(du.data(), m, m);
      dPhi.topRows(n) = Phi.bottomRows(n);
      dPhi.bottomRows(n).noalias() = J.at(theta) * Phi;
    };
    auto stepper =
        odeint::make_controlled<odeint::runge_kutta_fehlberg78<Buffer>>(opt.atol, opt.rtol);
    work.steps += static_cast<long>(odeint::integrate_adaptive(stepper, sys, y, a, b, 0.05));
    out.ok = true;
    out.x_end = xs.front();
    out.monodromy = Eigen::Map<const Eigen::MatrixXd>(y.data(), m, m);
    return out;
  }
  out.ok = true;  // the series did not converge: ok with no monodromy, the caller's cue
  return out;
}

}  // namespace dsdsa::analysis::detail
