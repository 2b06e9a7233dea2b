#pragma once
// The Bryant (x-y-z) angles yaw, roll, pitch and their frame-change matrix (thesis eq. 2.1,
// docs/model.md section 1): A_B = R3(pitch) R2(roll) R1(yaw), passive rotations, mapping
// components in the original frame to the rotated one. One formula, for any scalar (double
// here, the AD scalar in dynamics/vec3.hpp) and any 3x3 matrix type with operator()(r, c).
#include <Eigen/Dense>
#include <cmath>

namespace dsdsa::model {

/// |cos(roll)| below this: the Bryant angles are singular (docs/model.md section 1). One band
/// for the load-time checks (model/initial_state_check) and the equations (dynamics/kinematics).
inline constexpr double kBryantSingularCos = 1e-6;

/// Writes A_B(a, b, c) into `A` (a = yaw about x, b = roll about the new y, c = pitch
/// about the new z).
template <class S, class Mat>
void fillBryantMatrix(const S& a, const S& b, const S& c, Mat& A) {
  using std::cos;
  using std::sin;
  const S ca = cos(a), sa = sin(a), cb = cos(b), sb = sin(b), cc = cos(c), sc = sin(c);
  A(0, 0) = cb * cc;
  A(0, 1) = ca * sc + sa * sb * cc;
  A(0, 2) = sa * sc - ca * sb * cc;
  A(1, 0) = -cb * sc;
  A(1, 1) = ca * cc - sa * sb * sc;
  A(1, 2) = sa * cc + ca * sb * sc;
  A(2, 0) = sb;
  A(2, 1) = -sa * cb;
  A(2, 2) = ca * cb;
}

/// A_B(yaw, roll, pitch) in double precision.
inline Eigen::Matrix3d bryantMatrix(double yaw, double roll, double pitch) {
  Eigen::Matrix3d A;
  fillBryantMatrix(yaw, roll, pitch, A);
  return A;
}

/// The angles (yaw, roll, pitch) of a frame-change matrix, roll in [-90, 90] deg (the
/// inverse of bryantMatrix away from the singularity |roll| = 90 deg).
Eigen::Vector3d bryantAngles(const Eigen::Matrix3d& A);

}  // namespace dsdsa::model
