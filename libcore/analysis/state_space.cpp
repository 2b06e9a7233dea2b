#include "analysis/state_space.hpp"

#include "dynamics/equations.hpp"
#include "dynamics/orbit_time.hpp"
#include "dynamics/vec3.hpp"

namespace dsdsa::analysis {

Eigen::MatrixXd bodyTorqueInfluence(const model::Spacecraft& sc, const Eigen::VectorXd& q) {
  // omega_body = A_s W_B(roll, pitch) [yaw' roll' pitch'] + orbital part (dynamics/kinematics).
  Eigen::Matrix3d W;
  for (int k = 0; k < 3; ++k) {
    double r[3] = {0, 0, 0};
    r[k] = 1;
    const dynamics::V3<double> w = dynamics::bryantRate(q[1], q[2], r[0], r[1], r[2]);
    W.col(k) << w.x, w.y, w.z;
  }
  W = sc.body().reference_orientation * W;
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(sc.dof(), 3);
  S.topRows(3) = W.transpose();
  return S;
}

StateSpace stateSpace(const model::Spacecraft& sc, const model::State& s, ControlInputs inputs,
                      double h) {
  const int n = sc.dof();
  StateSpace ss;
  const model::CoordinateLayout& lay = sc.layout();
  for (int rate = 0; rate < 2; ++rate)
    for (int i = 0; i < n; ++i)
      ss.states.push_back(lay.names[static_cast<size_t>(i)] + (rate ? "_rate" : "") +
                          (lay.isAngle(i) || lay.isTwist(i) ? "_rad" : "_m") +
                          (rate ? "_per_rad" : ""));

  ss.A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  ss.A.topRightCorner(n, n).setIdentity();
  for (int j = 0; j < 2 * n; ++j) {
    model::State plus = s, minus = s;
    (j < n ? plus.q : plus.qd)[j % n] += h;
    (j < n ? minus.q : minus.qd)[j % n] -= h;
    ss.A.block(n, j, n, 1) =
        (dynamics::accelerations(sc, plus) - dynamics::accelerations(sc, minus)) / (2 * h);
  }

  Eigen::MatrixXd S = bodyTorqueInfluence(sc, s.q);
  ss.inputs = {"torque_x_nm", "torque_y_nm", "torque_z_nm"};
  if (inputs == ControlInputs::BodyAndHingeTorques)
    for (int i = 3; i < n; ++i)
      if (lay.isAngle(i)) {
        S.conservativeResize(Eigen::NoChange, S.cols() + 1);
        S.col(S.cols() - 1) = Eigen::VectorXd::Unit(n, i);
        ss.inputs.push_back("hinge_" + lay.names[static_cast<size_t>(i)] + "_nm");
      }
  const double mm = sc.meanMotion();
  const double nu = dynamics::orbitalRateRatio(sc.orbit().eccentricity, s.theta);
  const Eigen::MatrixXd M = dynamics::equationsOfMotion(sc, s).M;
  ss.B = Eigen::MatrixXd::Zero(2 * n, S.cols());
  ss.B.bottomRows(n) = M.llt().solve(S) / (mm * mm * nu);
  return ss;
}

}  // namespace dsdsa::analysis
