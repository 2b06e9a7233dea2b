// dynamics::checkInitialInertia: the mass matrix at the initial state is factored and the
// first coordinate without inertia of its own is named.
#include "dynamics/initial_inertia.hpp"

#include <gtest/gtest.h>

#include "dsdsa_error.hpp"

namespace dsdsa {
namespace {

/// A 1000 kg body with a rigid-or-flexible 3 m beam along +x0 (x_i = +y0, y_i = +z0).
model::SpacecraftDescription bodyWithBeam(model::AxisMode slew_z) {
  model::SpacecraftDescription d;
  d.body.mass_kg = 1000.0;
  d.body.J_body_kgm2 = {100.0, 500.0, 600.0};
  model::Appendage a;
  a.kind = model::AppendageKind::Beam;
  a.mass_kg = 20.0;
  a.length_m = 3.0;
  a.ei_x_nm2 = 0.25;
  a.modes_x = 1;
  a.hinge_body_m = {1.0, 0.0, 0.0};
  a.nominal_orientation << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  a.length = model::Profile::constant(3.0);
  a.slew[1].mode = model::AxisMode::Free;
  a.slew[2].mode = slew_z;
  d.appendages = {a};
  return d;
}

model::State atRest(const model::Spacecraft& sc) {
  return model::State{0.0, Eigen::VectorXd::Zero(sc.dof()), Eigen::VectorXd::Zero(sc.dof())};
}

TEST(InitialInertia, EveryCoordinateOfARegularModelCarriesInertia) {
  const model::Spacecraft sc(bodyWithBeam(model::AxisMode::Held));
  EXPECT_NO_THROW(dynamics::checkInitialInertia(sc, atRest(sc)));
}

// The beam's material lies on z_i: undeflected, a slew about z_i moves nothing.
TEST(InitialInertia, FreeSlewAboutTheBeamsOwnAxisIsNamed) {
  const model::Spacecraft sc(bodyWithBeam(model::AxisMode::Free));
  try {
    dynamics::checkInitialInertia(sc, atRest(sc));
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("initial.alpha1_z_deg: the coordinate 'alpha1_z' carries "
                                         "no inertia at the initial state"),
              std::string::npos)
        << e.what();
  }
  // Deflected, the beam has inertia m u^2 phi^2 about z_i: M is regular at that state.
  model::State s = atRest(sc);
  s.q[sc.layout().indexOf("u1_x1")] = 0.3;
  EXPECT_NO_THROW(dynamics::checkInitialInertia(sc, s));
}

}  // namespace
}  // namespace dsdsa
