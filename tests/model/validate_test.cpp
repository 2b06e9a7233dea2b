// Every kind of bad input is rejected on construction with the quantity named and the
// allowed range (issue 3, test 8).
#include <gtest/gtest.h>

#include "model/spacecraft.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

void expectRejected(const model::SpacecraftDescription& d, const std::string& key,
                    const std::string& range) {
  try {
    const model::Spacecraft sc(d);
    ADD_FAILURE() << "accepted; expected an error naming " << key;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(key), std::string::npos) << msg;
    EXPECT_NE(msg.find(range), std::string::npos) << msg;
  }
}

TEST(ModelValidate, NonPositiveMassOrLength) {
  auto d = testing::sfu('A');
  d.body.mass_kg = 0;
  expectRejected(d, "central_body.mass_kg", "must be > 0");
  d = testing::sfu('A');
  d.appendages[1].mass_kg = -60;
  expectRejected(d, "appendage[2].mass_kg", "must be > 0");
  d = testing::sfu('A');
  d.appendages[0].length_m = 0;
  expectRejected(d, "appendage[1].length_m", "must be > 0");
  d = testing::sfu('A');
  d.appendages[0].width_m = 0;
  expectRejected(d, "appendage[1].width_m", "must be > 0");
}

TEST(ModelValidate, TriangleInequalityOfPrincipalMoments) {
  auto d = testing::rigidBody(100, 200, 400);
  expectRejected(d, "central_body.j3_kgm2", "triangle inequality");
  d = testing::rigidBody(100, 300, 400);  // equality: a flat body, allowed
  EXPECT_NO_THROW(model::Spacecraft{d});
}

TEST(ModelValidate, DeployedLengthBeyondFullLength) {
  auto d = testing::sfu('A');
  d.appendages[0].length = model::Profile::constantRate(1, 12, 0, 900);
  expectRejected(d, "appendage[1].deployment",
                 "beyond the full length (allowed <= length_m = 10 m)");
  d.appendages[0].length = model::Profile::constant(0);
  expectRejected(d, "appendage[1].deployment", "must be > 0");
}

TEST(ModelValidate, NonOrthonormalOrientation) {
  auto d = testing::sfu('A');
  d.appendages[0].nominal_orientation(0, 0) += 1e-3;
  expectRejected(d, "appendage[1].orientation", "not orthonormal");
  d = testing::sfu('A');
  d.body.reference_orientation = -Eigen::Matrix3d::Identity();
  expectRejected(d, "central_body.reference_orientation", "det = +1");
}

TEST(ModelValidate, UnknownMode) {
  auto d = testing::sfu('A');
  d.appendages[0].plate_modes = {{0, 0}};
  expectRejected(d, "appendage[1].plate_modes", "unknown mode");
  d = testing::shuttle();
  d.appendages[0].modes_x = -1;
  expectRejected(d, "appendage[1].modes_x", "unknown mode count");
  d = testing::shuttle();
  d.appendages[0].plate_modes = {{1, 0}};
  expectRejected(d, "appendage[1].plate_modes", "a beam takes modes_x and modes_y");
}

TEST(ModelValidate, ProfileEndingBeforeItStarts) {
  auto d = testing::sfu('A');
  d.appendages[0].slew[2].mode = model::AxisMode::Prescribed;
  d.appendages[0].slew[2].profile = model::Profile::sinusoidal(0, 1, 60, -30);
  expectRejected(d, "appendage[1].slew_z", "ends before it starts (allowed: > 0)");
  d.appendages[0].slew[2].profile = model::Profile::sinusoidal(0, 1, -60, 30);
  expectRejected(d, "appendage[1].slew_z", "before the run starts");
}

TEST(ModelValidate, OrbitAndMissingStiffness) {
  auto d = testing::shuttle();
  d.orbit.eccentricity = 1.0;
  expectRejected(d, "orbit.eccentricity", "must be in [0, 1)");
  d = testing::shuttle();
  d.appendages[0].ei_y_nm2 = 0;
  expectRejected(d, "appendage[1].ei_y_nm2", "must be > 0");
  d = testing::shuttle();
  d.appendages[0].slew[0].profile = model::Profile::sinusoidal(0, 1, 0, 60);  // held axis
  expectRejected(d, "appendage[1].slew_x", "only a prescribed axis");
}

}  // namespace
}  // namespace dsdsa
