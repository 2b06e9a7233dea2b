#pragma once
// The planar single-beam slew problem of thesis Chapter 5 (docs/model.md section 5, Ch. 5):
// a rigid central body with one beam hinged at L on x0, slewing about an axis parallel
// to z0 (the orbit normal), one in-plane cantilever mode, circular orbit, pitch and
// vibration only. Closed-form coefficients of this class, derived in docs/butenin.md
// from the same kinematics as the general model (dynamics/kinematics.hpp): linear
// deflection along the slewed x_i, Koenig's kinetic energy about the system centre of
// mass, MacCullagh's gravity gradient. The modal integrals are taken from the
// spacecraft's own quadrature tables, so the closed form reproduces the general
// equations of motion to round-off (tests/analysis/butenin_planar_test.cpp).
#include <Eigen/Dense>
#include <string>

#include "dynamics/equations.hpp"
#include "model/spacecraft.hpp"

namespace dsdsa::analysis {

/// The nondimensional parameters of a Chapter 5 case (thesis Section 5.4).
struct PlanarSlewParameters {
  double eps_m = 0.02;                      ///< m1 / m0
  double eps_l = 3.0;                       ///< l / L
  Eigen::Vector3d J_ratio{0.1, 0.5, 0.6};   ///< J0i / (m0 L^2)
  double r_s = 60.0;                        ///< clamped cantilever frequency / orbital rate
  double dalpha_rad = 30.0 * M_PI / 180.0;  ///< slew magnitude (positive: +x0 toward +y0)
  double dtheta_rad = 10.0 * M_PI / 180.0;  ///< slew duration in true anomaly
  double alpha0_rad = 0.0;                  ///< beam angle from x0 before the slew
  double psi0_rad = 0.0;                    ///< initial pitch
  /// Initial U = 2 u1_x1 / l, the thesis' printed U (tip deflection / l; docs/butenin.md,
  /// "The thesis' U": every printed U number is twice u1_x1 / l while the pitch terms agree).
  double u0 = 0.0;
  double psi_rate0 = 0.0;  ///< initial dpsi/dtheta
  double u_rate0 = 0.0;    ///< initial dU/dtheta
};

/// Thesis Chapter 5, Cases 1 to 8 (docs/model.md section 5). Throws InputError otherwise.
PlanarSlewParameters chapter5Case(int k);

/// The spacecraft of a parameter set: L = 1 m, m0 = 1 kg, period 5400 s; beam hinged at
/// (L, 0, 0), z_i = +x0, x_i = +y0, y_i = +z0, modes_x = 1, slew about y_i, sinusoidal
/// from alpha0 to alpha0 + dalpha over dtheta from the start of the run (theta = 0).
model::SpacecraftDescription planarSlewDescription(const PlanarSlewParameters& p);
/// The initial state [yaw roll pitch u1_x1] of a parameter set (u1_x1 = U l / 2 in metres).
model::State planarSlewInitialState(const model::Spacecraft& sc, const PlanarSlewParameters& p);

class PlanarSlew;
/// The nondimensional parameters of a spacecraft of the class and an initial state (the
/// inverse of planarSlewDescription / planarSlewInitialState, for any m0 and L: a data
/// file must give back its case). r_s from the strain stiffness, the slew in true anomaly.
PlanarSlewParameters planarSlewParameters(const PlanarSlew& p, const model::State& initial);

/// Closed-form planar equations E(q, q', q''; theta) = 0 of the class, dimensional
/// (kg m^2 for pitch, kg m for u; q = [psi, u] in rad and m, primes d/dtheta).
class PlanarSlew {
 public:
  /// Extracts the problem from a spacecraft; throws InputError, naming what is not of
  /// this class (number of appendages, kind, orbit, slew axis, orientation, modes, ...).
  explicit PlanarSlew(const model::Spacecraft& sc);

  // Physical constants of the class [SI].
  double J01 = 0, J02 = 0, J03 = 0;  ///< central body principal moments
  double m0 = 0, m1 = 0;             ///< central body and beam masses
  double L = 0, l = 0;               ///< hinge offset, beam length
  double mu = 0;                     ///< m0 / (m0 + m1)
  double eps = 0;                    ///< m1 / (m0 + m1)
  // Modal integrals over xi = z/l of the spacecraft's quadrature (per unit beam mass).
  double c1 = 0, c2 = 0;          ///< int xi, int xi^2
  double a1 = 0, a2 = 0, a3 = 0;  ///< int phi, int xi phi, int phi^2
  double B2 = 0, Bx = 0, Bu = 0;  ///< c2 - eps c1^2, a2 - eps c1 a1, a3 - eps a1^2
  double kappa = 0;               ///< strain stiffness / n^2 [kg]: V/n^2 = 1/2 kappa u^2
  // Slew (in true anomaly, circular orbit).
  double alpha0 = 0, alpha1 = 0;  ///< before and after [rad]
  double slew_begin = 0;          ///< true anomaly of the start [rad]
  double slew_duration = 0;       ///< [rad of theta]; 0: no slew (held)
  double theta_initial = 0;       ///< true anomaly at the start of the run [rad]
  double period_s = 0;

  bool slewing(double theta) const {
    return slew_duration > 0 && theta > slew_begin && theta < slew_begin + slew_duration;
  }
  /// alpha, alpha', alpha'' (primes d/dtheta) of the sinusoidal profile (docs/model.md 4).
  Eigen::Vector3d alpha(double theta) const;

  /// Planar mass matrix [[M11, M12], [M21, M22]] at slew angle alpha and deflection u.
  Eigen::Matrix2d massMatrix(double alpha, double u) const;
  /// Residual E(q, q', q'') of the exact planar equations (E = 0 on a solution) with the
  /// slew state a = (alpha, alpha', alpha'').
  Eigen::Vector2d residual(const Eigen::Vector3d& a, const Eigen::Vector2d& q,
                           const Eigen::Vector2d& qd, const Eigen::Vector2d& qdd) const;
  /// Gravity-gradient pitch moment Q_psi (u = 0) for given averages of sin/cos of alpha
  /// and 2 alpha: the "average gravitational moment" of eq. (5.8).
  double averagedPitchMoment(double psi, double s1, double c1a, double s2, double c2a) const;

  /// Pitch index and modal index in the general model's q.
  int pitch_index = 2, u_index = 3;
};

}  // namespace dsdsa::analysis
