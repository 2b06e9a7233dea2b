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
  expectRejected(d, "orbit.eccentricity", "must be in [0, 0.99]");
  d.orbit.eccentricity = 1.0 - 1e-16;  // a forward run in minutes went backwards in anomaly
  expectRejected(d, "orbit.eccentricity", "must be in [0, 0.99]");
  d.orbit.eccentricity = 0.99;
  EXPECT_NO_THROW(model::validate(d));
  d = testing::shuttle();
  d.appendages[0].ei_y_nm2 = 0;
  expectRejected(d, "appendage[1].ei_y_nm2", "must be > 0");
  d = testing::shuttle();
  d.appendages[0].slew[0].profile = model::Profile::sinusoidal(0, 1, 0, 60);  // held axis
  expectRejected(d, "appendage[1].slew_x", "only a prescribed axis");
}

}  // namespace
}  // namespace dsdsa

namespace dsdsa {
namespace {

// Prescribed motions and control laws far beyond what the model describes are refused at load
// (issue 31, item 12): a rotation at 1e12 deg/min and a pd law at 1e8 cycles per orbit ran on
// and on; a hinge travel of 100 km in 1e-6 min bent a 3 m beam by 1.6e10 m. At the limits
// themselves the files load.
TEST(ModelValidate, PrescribedRatesAndControlFrequencyWithinTheModel) {
  auto d = testing::shuttle();
  const double t = 60.0;  // [s]
  d.appendages[0].slew[1] = model::SlewAxis{model::AxisMode::Prescribed,
                                            model::Profile::rotation(0, 1e12 * testing::kDeg / 60.0, 0)};
  expectRejected(d, "appendage[1].slew_y.rate_deg_per_min", "must be <= 3600 deg/s");
  // A sinusoidal slew peaks at twice its mean rate: 90 deg in 0.0499 s, 3607 deg/s.
  d.appendages[0].slew[1].profile = model::Profile::sinusoidal(0, 90 * testing::kDeg, 0, 0.0499);
  expectRejected(d, "appendage[1].slew_y.duration_min", "a peak rate of 3607");
  d.appendages[0].slew[1].profile = model::Profile::sinusoidal(0, 90 * testing::kDeg, 0, 0.05);
  EXPECT_NO_THROW(model::validate(d));
  d = testing::shuttle();
  d.appendages[0].length = model::Profile::constantRate(3, 33, 0, 0.2);  // 150 m/s
  expectRejected(d, "appendage[1].deployment.duration_min", "must be <= 100 m/s");
  d.appendages[0].length = model::Profile::constantRate(3, 33, 0, t);
  EXPECT_NO_THROW(model::validate(d));
  d.appendages[0].translation =
      model::HingeTranslation{Eigen::Vector3d::UnitX(), model::Profile::constantRate(0, 1e3, 0, 1)};
  expectRejected(d, "appendage[1].translation.duration_min", "must be <= 100 m/s");
  d = testing::shuttle();
  model::ControlSpec c;
  c.law = model::ControlLaw::Pd;
  c.natural_frequency_cycles_per_orbit = 1e8;
  c.damping_ratio = 0.7;
  d.control = c;
  expectRejected(d, "control.natural_frequency_cycles_per_orbit", "must be <= 10 Hz, 54000 cycles");
  d.control->natural_frequency_cycles_per_orbit = 54000;
  EXPECT_NO_THROW(model::validate(d));
}

}  // namespace
}  // namespace dsdsa
