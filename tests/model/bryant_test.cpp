// The Bryant angles (thesis eq. 2.1, docs/model.md section 1): the frame-change matrix is a
// proper rotation and the product of its three elementary rotations, and bryantAngles is
// its inverse away from the singularity roll = +-90 deg.
#include "model/bryant.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dsdsa {
namespace {

/// Passive (frame-change) elementary rotation about axis k: components in the original
/// frame -> components in the frame turned by `angle` about that axis.
Eigen::Matrix3d passive(int axis, double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::Unit(axis)).toRotationMatrix().transpose();
}

// (yaw, roll, pitch) spread over the chart, roll within (-90, 90) deg.
const double kAngles[][3] = {{0.0, 0.0, 0.0},   {0.3, -0.2, 1.1}, {-2.5, 1.3, 0.4},
                             {3.0, -1.4, -2.9}, {1.0, 0.7, -0.6}, {-0.1, 1.5, 3.1}};

TEST(ModelBryant, MatrixIsAProperRotation) {
  for (const auto& a : kAngles) {
    const Eigen::Matrix3d A = model::bryantMatrix(a[0], a[1], a[2]);
    EXPECT_LT((A * A.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-14);
    EXPECT_NEAR(A.determinant(), 1.0, 1e-14);
  }
}

TEST(ModelBryant, MatrixIsTheProductOfElementaryRotations) {
  // x-y-z sequence: yaw about X, roll about the new y, pitch about the final z, as frame
  // changes A = R3(pitch) R2(roll) R1(yaw).
  for (const auto& a : kAngles) {
    const Eigen::Matrix3d A = model::bryantMatrix(a[0], a[1], a[2]);
    const Eigen::Matrix3d product = passive(2, a[2]) * passive(1, a[1]) * passive(0, a[0]);
    EXPECT_LT((A - product).norm(), 1e-14) << "angles " << a[0] << " " << a[1] << " " << a[2];
  }
  // Right-handed: a positive pitch turns the body's x0 from X toward Y, so X has the body
  // components (cos, -sin, 0).
  const Eigen::Matrix3d A = model::bryantMatrix(0.0, 0.0, 0.1);
  EXPECT_NEAR(A(1, 0), -std::sin(0.1), 1e-16);
  EXPECT_NEAR(A(0, 0), std::cos(0.1), 1e-16);
}

TEST(ModelBryant, AnglesInvertTheMatrix) {
  for (const auto& a : kAngles) {
    const Eigen::Vector3d back = model::bryantAngles(model::bryantMatrix(a[0], a[1], a[2]));
    EXPECT_NEAR(back[0], a[0], 1e-12);
    EXPECT_NEAR(back[1], a[1], 1e-12);
    EXPECT_NEAR(back[2], a[2], 1e-12);
  }
  // Roll outside (-90, 90) deg is the same frame as another triple with roll inside: the
  // angles found give the same matrix.
  const Eigen::Matrix3d A = model::bryantMatrix(0.4, 2.0, -0.3);
  const Eigen::Vector3d b = model::bryantAngles(A);
  EXPECT_LE(std::abs(b[1]), M_PI / 2);
  EXPECT_LT((model::bryantMatrix(b[0], b[1], b[2]) - A).norm(), 1e-14);
}

TEST(ModelBryant, AnglesAtTheSingularityStillGiveTheFrame) {
  // At roll = 90 deg yaw and pitch turn about the same axis: only their sum (here yaw +
  // pitch, with roll +90 deg) is defined, and the angles found must rebuild the matrix.
  for (double roll : {M_PI / 2, -M_PI / 2}) {
    const Eigen::Matrix3d A = model::bryantMatrix(0.3, roll, 0.5);
    const Eigen::Vector3d b = model::bryantAngles(A);
    EXPECT_TRUE(b.allFinite());
    EXPECT_NEAR(b[1], roll, 1e-7);
    EXPECT_LT((model::bryantMatrix(b[0], b[1], b[2]) - A).norm(), 1e-7);
  }
}

}  // namespace
}  // namespace dsdsa
