// Load-time checks of a spacecraft with its initial state (model/initial_state_check.hpp)
// and the plausibility limits of the description (model/limits.hpp).
#include <gtest/gtest.h>

#include "dsdsa_error.hpp"
#include "kind_descriptions.hpp"
#include "model/initial_state_check.hpp"
#include "model/limits.hpp"
#include "model/units.hpp"

namespace dsdsa {
namespace {

using model::kDeg;
using testing_model::beam;
using testing_model::plate;
using testing_model::withAppendage;

model::State atRest(const model::Spacecraft& sc) {
  return model::State{0.0, Eigen::VectorXd::Zero(sc.dof()), Eigen::VectorXd::Zero(sc.dof())};
}

std::string errorOf(const model::Spacecraft& sc, const model::State& s) {
  try {
    model::validateInitialState(sc, s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string descriptionError(const model::SpacecraftDescription& d) {
  try {
    const model::Spacecraft sc(d);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(InitialState, RollAtTheBryantSingularityIsBadInput) {
  const model::Spacecraft sc(withAppendage(beam()));
  model::State s = atRest(sc);
  EXPECT_EQ(errorOf(sc, s), "");
  s.q[1] = 90 * kDeg;
  EXPECT_NE(errorOf(sc, s).find("initial.roll_deg: 90 deg is at the Bryant-angle singularity"),
            std::string::npos);
  s.q[1] = -90 * kDeg;
  EXPECT_NE(errorOf(sc, s).find("initial.roll_deg"), std::string::npos);
  s.q[1] = 89.9 * kDeg;  // near, not in the band: a run can start
  EXPECT_EQ(errorOf(sc, s), "");
}

TEST(InitialState, NonFiniteOrAbsurdValuesAreBadInput) {
  const model::Spacecraft sc(withAppendage(beam()));
  model::State s = atRest(sc);
  s.q[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(errorOf(sc, s).find("initial.pitch_deg: nan deg is not allowed"), std::string::npos);
  s.q[2] = 1e308;
  EXPECT_NE(errorOf(sc, s).find("initial.pitch_deg"), std::string::npos);
  s = atRest(sc);
  s.q[3] = 4.0;  // u1_x1 beyond the 3 m beam
  EXPECT_NE(errorOf(sc, s).find("initial.u1_x1_m: 4 m is not allowed"), std::string::npos);
  s = atRest(sc);
  s.qd[0] = std::numeric_limits<double>::infinity();
  EXPECT_NE(errorOf(sc, s).find("initial.yaw_rate_deg_per_deg: inf is not allowed"),
            std::string::npos);
}

TEST(InitialState, FreeSlewAboutTheBeamsOwnAxisCarriesNoInertia) {
  model::Appendage a = beam();
  a.slew[2].mode = model::AxisMode::Free;
  const model::Spacecraft sc(withAppendage(a));  // the equations exist at any state
  EXPECT_NE(errorOf(sc, atRest(sc))
                .find("appendage[1].slew_z: a free slew about the beam's own "
                      "axis z_i carries no inertia"),
            std::string::npos);
  // A plate has its width across z_i.
  model::Appendage p = plate();
  p.slew[2].mode = model::AxisMode::Free;
  const model::Spacecraft sp(withAppendage(p));
  EXPECT_EQ(errorOf(sp, atRest(sp)), "");
}

// About x_i the slew turns about Rz(-a3) Ry(-a2) x_i: along the beam when alpha_2 = 90 deg.
TEST(InitialState, FreeSlewAboutXAlongTheBeamCarriesNoInertia) {
  model::Appendage a = beam();
  a.slew[0].mode = model::AxisMode::Free;
  a.slew[1].profile = model::Profile::constant(90 * kDeg);
  const model::Spacecraft sc(withAppendage(a));
  EXPECT_NE(errorOf(sc, atRest(sc)).find("appendage[1].slew_x"), std::string::npos);
  a.slew[1].profile = model::Profile::constant(60 * kDeg);
  const model::Spacecraft ok(withAppendage(a));
  EXPECT_EQ(errorOf(ok, atRest(ok)), "");
  // Prescribed through 90 deg during the run, or short of it.
  a.slew[1].mode = model::AxisMode::Prescribed;
  a.slew[1].profile = model::Profile::sinusoidal(0, 120 * kDeg, 0, 600);
  const model::Spacecraft through(withAppendage(a));
  EXPECT_NE(errorOf(through, atRest(through))
                .find("appendage[1].slew_x: a free slew about x_i "
                      "while slew_y passes through +-90 deg"),
            std::string::npos);
  a.slew[1].profile = model::Profile::sinusoidal(-80 * kDeg, 80 * kDeg, 0, 600);
  const model::Spacecraft short_of(withAppendage(a));
  EXPECT_EQ(errorOf(short_of, atRest(short_of)), "");
}

TEST(ModelLimits, DeployedLengthAtLeastTheDocumentedFractionOfTheFullLength) {
  model::Appendage a = beam();
  a.length = model::Profile::constantRate(1e-6, 3.0, 0, 600);  // from a micrometre
  EXPECT_NE(descriptionError(withAppendage(a))
                .find("appendage[1].deployment: deployed length 1e-06 m is too short (must be "
                      ">= 1% of length_m, 0.03 m)"),
            std::string::npos);
  // The thesis' shortest start: 1 m of 10 m, and 3 m of 33 m.
  model::Appendage p = plate();
  p.length = model::Profile::constantRate(1.0, 10.0, 0, 900);
  EXPECT_EQ(descriptionError(withAppendage(p)), "");
  a.length_m = 33.0;
  a.length = model::Profile::constantRate(3.0, 33.0, 0, 2700);
  EXPECT_EQ(descriptionError(withAppendage(a)), "");
  a.length = model::Profile::constant(model::kMinDeployedFraction * 33.0);
  EXPECT_EQ(descriptionError(withAppendage(a)), "");
}

TEST(ModelLimits, AbsurdLengthsAndAnglesAreBadInput) {
  model::Appendage a = beam();
  a.length_m = 1e-308;
  a.length = model::Profile::constant(1e-308);
  EXPECT_NE(
      descriptionError(withAppendage(a)).find("appendage[1].length_m: 1e-308 m is not allowed"),
      std::string::npos);
  a = beam();
  a.hinge_body_m.x() = 1e300;
  EXPECT_NE(descriptionError(withAppendage(a)).find("appendage[1].hinge_m"), std::string::npos);
  a = beam();
  a.slew[1].mode = model::AxisMode::Held;
  a.slew[1].profile = model::Profile::constant(1e308);
  EXPECT_NE(descriptionError(withAppendage(a)).find("appendage[1].slew_y"), std::string::npos);
  model::SpacecraftDescription d = withAppendage(beam());
  d.orbit.initial_true_anomaly_rad = 1e308 * kDeg;
  EXPECT_NE(descriptionError(d).find("orbit.true_anomaly_deg"), std::string::npos);
}

}  // namespace
}  // namespace dsdsa
