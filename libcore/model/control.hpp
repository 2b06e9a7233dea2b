#pragma once
// Attitude control of the central body, as plain data (the [control] table of the spacecraft
// file; docs/model.md section 3.7). The laws themselves are in analysis/control_law.hpp; the
// torque acts on the central body through dynamics::addGeneralizedForces.
#include <Eigen/Dense>
#include <limits>
#include <string>

namespace dsdsa::model {

enum class ControlLaw { Pd, Lqr, ComputedTorque };

/// "pd", "lqr", "computed-torque" (the file's spelling).
std::string controlLawName(ControlLaw law);

struct ControlSpec {
  ControlLaw law = ControlLaw::Pd;
  /// Designed closed-loop natural frequency w [cycles per orbit: w = c n rad/s] and damping
  /// ratio zeta of the attitude error (pd, computed-torque).
  double natural_frequency_cycles_per_orbit = 0.0;
  double damping_ratio = 0.0;
  /// Saturation of each body-axis component of the torque [N m]; infinity: none.
  double max_torque_nm = std::numeric_limits<double>::infinity();
  /// Reference attitude: yaw, roll, pitch [rad] in the chart of central_body.reference.
  Eigen::Vector3d reference_rad = Eigen::Vector3d::Zero();
  /// lqr weights of the cost integral over the true anomaly (docs/model.md section 3.7):
  /// per rad^2 on the libration angles, per (rad/rad)^2 on their rates, per (N m)^2 on the
  /// torque, and per m^2 (and (m/rad)^2) on the modal coordinates and rates and per rad^2 on
  /// the free slews and their rates.
  double q_angle = 1.0, q_rate = 1.0, r_torque = 1.0, q_modal = 0.0;
  /// lqr: the gain K (3 x 2n, N m per unit of the state x = [q; q']) and the state x_ref
  /// about which it was designed: tau = -K (x - x_ref). Filled by analysis::designLqr (the
  /// reader calls it); empty until then.
  Eigen::MatrixXd lqr_gain;
  Eigen::VectorXd lqr_reference_state;
};

/// Throws InputError naming the key ("control.damping_ratio") for a value out of range;
/// `dof` is the spacecraft's number of coordinates (the size of a designed lqr gain).
void validateControl(const ControlSpec& c, int dof);

}  // namespace dsdsa::model
