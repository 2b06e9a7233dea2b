#pragma once
// The state of a spacecraft: the true anomaly, the generalized coordinates and their
// derivatives with respect to it (docs/model.md section 1). Plain data.
#include <Eigen/Dense>

namespace dsdsa::model {

struct State {
  double theta = 0.0;  ///< true anomaly [rad], not wrapped
  Eigen::VectorXd q;   ///< [yaw roll pitch | free alphas | modal u] (rad, m)
  Eigen::VectorXd qd;  ///< dq/dtheta
};

}  // namespace dsdsa::model
