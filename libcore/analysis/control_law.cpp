#include "analysis/control_law.hpp"

#include <algorithm>
#include <cmath>

#include "dsdsa_error.hpp"
#include "dynamics/vec3.hpp"

namespace dsdsa::analysis {
namespace {

/// d nu / d theta, nu = (1 + e cos theta)^2 / (1 - e^2)^(3/2) (docs/model.md section 6.1).
double orbitalRateRatioSlope(double e, double theta) {
  return -2.0 * e * std::sin(theta) * (1.0 + e * std::cos(theta)) / std::pow(1.0 - e * e, 1.5);
}

/// The angles' accelerations per rad^2 of true anomaly for which the error obeys
/// e_tt + 2 zeta w e_t + w^2 e = 0 in time: with e_t = n nu e' and
/// e_tt = n^2 nu (nu e'' + nu' e'), e'' = (e_tt / (n^2 nu) - nu' e') / nu.
Eigen::Vector3d desiredAngleAccelerations(const model::Spacecraft& sc, const model::ControlSpec& c,
                                          const model::State& s, double nu) {
  const double mm = sc.meanMotion();
  const double w = controlFrequency_rad_per_s(sc, c);
  const Eigen::Vector3d e = s.q.head<3>() - c.reference_rad;
  const Eigen::Vector3d e_t = mm * nu * s.qd.head<3>();
  const Eigen::Vector3d e_tt = -2.0 * c.damping_ratio * w * e_t - w * w * e;
  const double nu_p = orbitalRateRatioSlope(sc.orbit().eccentricity, s.theta);
  return (e_tt / (mm * mm * nu) - nu_p * s.qd.head<3>()) / nu;
}

/// Computed torque: with b the angles and r the other coordinates, the rows of
/// M q'' = f + [W^T tau; 0] / (n^2 nu) give r'' = M_rr^-1 (f_r - M_rb b'') and
/// W^T tau = n^2 nu (M_bb b'' + M_br r'' - f_b) for the desired b''.
Eigen::Vector3d computedTorque(const model::Spacecraft& sc, const model::ControlSpec& c,
                               const model::State& s, const Eigen::MatrixXd& M,
                               const Eigen::VectorXd& f, double nu, const Eigen::Matrix3d& W) {
  const int n = sc.dof(), r = n - 3;
  const Eigen::Vector3d bdd = desiredAngleAccelerations(sc, c, s, nu);
  Eigen::Vector3d rhs = M.topLeftCorner<3, 3>() * bdd - f.head<3>();
  if (r > 0) {
    const Eigen::VectorXd rdd =
        M.bottomRightCorner(r, r).llt().solve(f.tail(r) - M.bottomLeftCorner(r, 3) * bdd);
    rhs += M.topRightCorner(3, r) * rdd;
  }
  const double mm = sc.meanMotion();
  return W.transpose().partialPivLu().solve(mm * mm * nu * rhs);
}

/// PD on the Bryant-angle errors with the gains of the designed frequency and damping on the
/// current inertia about each angle.
Eigen::Vector3d pdTorque(const model::Spacecraft& sc, const model::ControlSpec& c,
                         const model::State& s, const Eigen::MatrixXd& M, double nu,
                         const Eigen::Matrix3d& W) {
  const double w = controlFrequency_rad_per_s(sc, c);
  const Eigen::Vector3d J = M.diagonal().head<3>() / nu;  // [kg m^2]
  const Eigen::Vector3d e = s.q.head<3>() - c.reference_rad;
  const Eigen::Vector3d e_t = sc.meanMotion() * nu * s.qd.head<3>();
  const Eigen::Vector3d Q = -J.cwiseProduct(w * w * e + 2.0 * c.damping_ratio * w * e_t);
  return W.transpose().partialPivLu().solve(Q);
}

Eigen::Vector3d lqrTorque(const model::Spacecraft& sc, const model::ControlSpec& c,
                          const model::State& s) {
  const int n = sc.dof();
  if (c.lqr_gain.rows() != 3 || c.lqr_gain.cols() != 2 * n)
    throw InputError(
        "control: the lqr gain is not designed for this spacecraft (call "
        "analysis::designLqr)");
  Eigen::VectorXd dx(2 * n);
  dx << s.q, s.qd;
  dx -= c.lqr_reference_state;
  return -c.lqr_gain * dx;
}

}  // namespace

double controlFrequency_rad_per_s(const model::Spacecraft& sc, const model::ControlSpec& c) {
  return c.natural_frequency_cycles_per_orbit * sc.meanMotion();
}

Eigen::Matrix3d bryantRateMatrix_body(const model::Spacecraft& sc, const Eigen::VectorXd& q) {
  Eigen::Matrix3d W;
  for (int k = 0; k < 3; ++k) {
    double r[3] = {0, 0, 0};
    r[k] = 1;
    const dynamics::V3<double> w = dynamics::bryantRate(q[1], q[2], r[0], r[1], r[2]);
    W.col(k) << w.x, w.y, w.z;
  }
  return sc.body().reference_orientation * W;
}

Eigen::Vector3d controlTorque_body(const model::Spacecraft& sc, const model::ControlSpec& c,
                                   const model::State& s, const Eigen::MatrixXd& M,
                                   const Eigen::VectorXd& f, double nu) {
  const Eigen::Matrix3d W = bryantRateMatrix_body(sc, s.q);
  Eigen::Vector3d tau = Eigen::Vector3d::Zero();
  switch (c.law) {
    case model::ControlLaw::Pd:
      tau = pdTorque(sc, c, s, M, nu, W);
      break;
    case model::ControlLaw::ComputedTorque:
      tau = computedTorque(sc, c, s, M, f, nu, W);
      break;
    case model::ControlLaw::Lqr:
      tau = lqrTorque(sc, c, s);
      break;
  }
  const double lim = c.max_torque_nm;
  return tau.cwiseMax(-lim).cwiseMin(lim);
}

}  // namespace dsdsa::analysis
