#pragma once
// Small appendage descriptions for the tests of model/ (one of each kind), built here so the
// model tests depend on no other folder's fixtures.
#include "model/spacecraft.hpp"

namespace dsdsa::testing_model {

/// A beam along z_i = +x0 from a hinge at (1, 0, 0): 20 kg, 3 m, modes_x / modes_y modes.
inline model::Appendage beam(int modes_x = 1, int modes_y = 0) {
  model::Appendage a;
  a.name = "beam";
  a.kind = model::AppendageKind::Beam;
  a.mass_kg = 20.0;
  a.length_m = 3.0;
  a.ei_x_nm2 = a.ei_y_nm2 = 0.25;
  a.modes_x = modes_x;
  a.modes_y = modes_y;
  a.hinge_body_m = {1.0, 0.0, 0.0};
  a.nominal_orientation << 0, 0, 1, 1, 0, 0, 0, 1, 0;  // x_i = +y0, y_i = +z0, z_i = +x0
  a.length = model::Profile::constant(a.length_m);
  return a;
}

/// A plate of 10 m by 2.4 m (or a diamond of diagonal 10 m, full width 2.4 m), 60 kg.
inline model::Appendage plate(std::vector<model::PlateMode> modes = {{1, 0}},
                              model::Planform planform = model::Planform::Rectangle) {
  model::Appendage a = beam(0, 0);
  a.name = "plate";
  a.kind = model::AppendageKind::Plate;
  a.mass_kg = 60.0;
  a.length_m = 10.0;
  a.width_m = 2.4;
  a.d_nm = 2738.0;
  a.ei_x_nm2 = a.ei_y_nm2 = 0.0;
  a.planform = planform;
  a.plate_modes = std::move(modes);
  a.length = model::Profile::constant(a.length_m);
  return a;
}

/// A body of 1000 kg with one appendage.
inline model::SpacecraftDescription withAppendage(const model::Appendage& a) {
  model::SpacecraftDescription d;
  d.body.mass_kg = 1000.0;
  d.body.J_body_kgm2 = {100.0, 500.0, 600.0};
  d.orbit.eccentricity = 0.0;
  d.orbit.period_s = 5400.0;
  d.appendages = {a};
  return d;
}

}  // namespace dsdsa::testing_model
