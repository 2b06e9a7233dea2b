#pragma once
// Spacecraft of the thesis cases built in code, shared by the model, dynamics and analysis
// tests (docs/model.md section 5). Data files come with dsdsa-sim; these keep libcore's
// tests self-contained.
#include <cmath>

#include "model/spacecraft.hpp"

namespace dsdsa::testing {

inline constexpr double kDeg = M_PI / 180.0;

/// Active rotation matrices (as appendage-to-body or frame changes built from axes).
inline Eigen::Matrix3d rotX(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix();
}
inline Eigen::Matrix3d rotY(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix();
}
inline Eigen::Matrix3d rotZ(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

/// Appendage frame with z_i along `z` and y_i along `y` (body components).
inline Eigen::Matrix3d frameFromAxes(const Eigen::Vector3d& y, const Eigen::Vector3d& z) {
  Eigen::Matrix3d C;
  C.col(0) = y.cross(z);
  C.col(1) = y;
  C.col(2) = z;
  return C;
}

inline model::SpacecraftDescription rigidBody(double J1, double J2, double J3, double e = 0.0) {
  model::SpacecraftDescription d;
  d.body.mass_kg = 1000.0;
  d.body.J_body_kgm2 = {J1, J2, J3};
  d.orbit.eccentricity = e;
  d.orbit.period_s = 5400.0;
  return d;
}

/// Test Config 1 (Ch. 3): two identical rigid plates along x0 at +-L, width along y0,
/// each free to rotate about its long axis.
inline model::SpacecraftDescription testConfig1(double J01 = 500, double J02 = 600,
                                                double J03 = 700, double m = 20, double l = 3,
                                                double d = 0.5, double L = 1) {
  model::SpacecraftDescription s = rigidBody(J01, J02, J03);
  for (int side : {+1, -1}) {
    model::Appendage a;
    a.name = side > 0 ? "plate+" : "plate-";
    a.kind = model::AppendageKind::Plate;
    a.mass_kg = m;
    a.length_m = l;
    a.width_m = 2 * d;
    a.hinge_body_m = {side * L, 0, 0};
    a.nominal_orientation =
        frameFromAxes(Eigen::Vector3d::UnitY(), side * Eigen::Vector3d::UnitX());
    a.length = model::Profile::constant(l);
    a.slew[2].mode = model::AxisMode::Free;
    s.appendages.push_back(a);
  }
  return s;
}

/// The Space Flyer Unit (Section 6.3), paddles fully deployed. Orientation A: paddles
/// along x0 (local vertical), plates in the x0-y0 plane (orbit plane), vibration along z0.
/// Orientation B: paddles yawed 90 deg about x0, plates in the x0-z0 plane.
inline model::SpacecraftDescription sfu(char orientation = 'A', double length = 10.0) {
  model::SpacecraftDescription s;
  s.body.mass_kg = 4000;
  s.body.J_body_kgm2 = {4250, 9290, 11150};
  s.body.length_m = 5;
  s.orbit.period_s = 90 * 60;
  const Eigen::Vector3d width =
      orientation == 'A' ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
  for (int side : {+1, -1}) {
    model::Appendage a;
    a.name = side > 0 ? "upper" : "lower";
    a.kind = model::AppendageKind::Plate;
    a.mass_kg = 60;
    a.length_m = 10;
    a.width_m = 2.4;
    a.d_nm = 6572.0 / 2.4;
    a.hinge_body_m = {side * 2.5, 0, 0};
    a.nominal_orientation = frameFromAxes(width, side * Eigen::Vector3d::UnitX());
    a.plate_modes = {{1, 0}};
    a.length = model::Profile::constant(length);
    a.geometric_stiffening = false;  // the thesis' model, as data/ch6/sfu/*.toml
    s.appendages.push_back(a);
  }
  return s;
}

/// The Shuttle with its 33 m beam (Section 6.4), Lagrange orientation, e = 0.1; the beam
/// along the orbit normal tilted by `tilt` about y0, two modes each way.
inline model::SpacecraftDescription shuttle(double tilt = 0.0, double e = 0.1) {
  model::SpacecraftDescription s;
  s.body.mass_kg = 79710;
  s.body.J_body_kgm2 = {1077195, 8284868, 8662178};
  s.orbit.eccentricity = e;
  s.orbit.period_s = 90 * 60;
  model::Appendage a;
  a.name = "beam";
  a.mass_kg = 129;
  a.length_m = 33;
  a.ei_x_nm2 = a.ei_y_nm2 = 436;
  a.modes_x = a.modes_y = 2;
  a.nominal_orientation = rotY(tilt);
  a.length = model::Profile::constant(33);
  a.geometric_stiffening = false;  // the thesis' model, as data/ch6/shuttle/*.toml
  s.appendages.push_back(a);
  return s;
}

}  // namespace dsdsa::testing
