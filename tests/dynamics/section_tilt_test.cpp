// The sections of a beam tilt with its bending slope (docs/model.md section 2.5): the section
// points stay a rigid disc on the deformed tangent and move with its angular velocity, both
// routes agree with bending, torsion and section inertia, a spinning shaft's first bending mode
// splits into the forward and backward whirls of the Rayleigh beam, and the Jacobi integral is
// conserved under a free slew.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "dynamics/equations.hpp"
#include "dynamics/integrate.hpp"
#include "dynamics/kinematics.hpp"
#include "dynamics/section_rotation.hpp"
#include "dynamics/tape.hpp"
#include "modes/mode_shapes.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

using model::State;
using testing::kDeg;

std::string sci(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", x);
  return buf;
}

Eigen::Vector3d toEigen(const dynamics::V3<double>& v) { return {v.x, v.y, v.z}; }

/// A bent and twisted beam along z0 (C = I, the body at rest in the orbital axes): every
/// section's two pairs of points are a rigid disc, two orthonormal vectors across the deformed
/// tangent (the derivative of the deflection, from the mode shapes), turned from the smallest
/// rotation of (x_i, y_i) onto it by the twist tau; their masses add up to I_p l.
TEST(DynamicsSectionTilt, SectionPointsAreATwistedDiscAcrossTheDeformedTangent) {
  model::SpacecraftDescription d = testing::rigidBody(300, 400, 500);
  model::Appendage a;
  a.name = "beam";
  a.mass_kg = 6.0;
  a.length_m = 5.0;
  a.modes_x = 2;
  a.modes_y = 2;
  a.ei_x_nm2 = a.ei_y_nm2 = 1000.0;
  a.torsion_modes = 2;
  a.gj_nm2 = 100.0;
  a.polar_inertia_kgm = 0.3;
  a.nominal_orientation =
      testing::frameFromAxes(Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ());
  a.length = model::Profile::constant(5.0);
  d.appendages.push_back(a);
  const model::Spacecraft sc(d);
  const model::AppendageCoordinates& c = sc.layout().appendages[0];
  std::vector<double> q(sc.dof(), 0.0), qd(sc.dof(), 0.0);
  const double u[4] = {0.4, -0.15, -0.3, 0.1};  // x1 x2 y1 y2 [m]: slopes up to ~0.3
  for (int m = 0; m < 4; ++m) q[c.modal_offset + m] = u[m];
  q[c.torsion_offset] = 0.5;
  q[c.torsion_offset + 1] = -0.2;
  dynamics::PointCollector<double> pts;
  dynamics::sampleSystem(sc, q, qd, 0.0, model::Regime{}, pts);
  const model::AppendageTables& tab = sc.tables(0);
  const size_t np = tab.xi.size();
  ASSERT_EQ(pts.points.size(), 1 + np + 4 * np);  // stowed, deployed, the sections
  double mass = 0.0, worst = 0.0;
  for (size_t p = 0; p < np; ++p) {
    const double xi = tab.xi[p];
    double sx = 0.0, sy = 0.0;
    for (int j = 1; j <= 2; ++j) {
      sx += modes::cantilever(j, xi).d1 * u[j - 1] / a.length_m;
      sy += modes::cantilever(j, xi).d1 * u[j + 1] / a.length_m;
    }
    const Eigen::Vector3d t = Eigen::Vector3d(sx, sy, 1.0).normalized();
    const double tau = std::sin(M_PI / 2 * xi) * 0.5 - std::sin(3 * M_PI / 2 * xi) * 0.2;
    // The smallest rotation taking z to t, then the twist about t.
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(std::acos(t.z()), z.cross(t).normalized()).toRotationMatrix() *
        Eigen::AngleAxisd(tau, z).toRotationMatrix();
    const auto& b1 = pts.points[1 + np + 4 * p];
    const auto& b2 = pts.points[1 + np + 4 * p + 2];
    worst =
        std::max({worst, (toEigen(b1.pos) - R.col(0)).norm(), (toEigen(b2.pos) - R.col(1)).norm(),
                  (toEigen(pts.points[1 + np + 4 * p + 1].pos) + R.col(0)).norm(),
                  (toEigen(b1.pos).cross(toEigen(b2.pos)) - t).norm()});
    for (int k = 0; k < 4; ++k) mass += pts.points[1 + np + 4 * p + k].mass;
  }
  EXPECT_LT(worst, 1e-12);  // acos near 1 (the slope's small angles) loses ~1e-14
  EXPECT_NEAR(mass, a.polar_inertia_kgm * a.length_m, 1e-14);
}

// ---------------------------------------------------------------------------------------
// The whirling shaft: a cantilever along the spin axis z0 (the orbit normal) of a hub of huge
// inertia, spun by a prescribed slew about its own axis to a constant rate, gravity off.

constexpr double kL = 2.0, kRhoA = 1.2, kEI = 14000.0, kIp = 0.2;  // m, kg/m, N m^2, kg m
constexpr double kSpin = 30.0, kHubMass = 1000.0;                  // rad/s, kg

model::SpacecraftDescription whirlingShaft(double ip) {
  model::SpacecraftDescription d = testing::rigidBody(1e12, 1e12, 1.5e12);
  d.body.mass_kg = kHubMass;
  d.gravity_gradient = false;
  model::Appendage a;
  a.name = "shaft";
  a.mass_kg = kRhoA * kL;
  a.length_m = kL;
  a.modes_x = a.modes_y = 1;
  a.ei_x_nm2 = a.ei_y_nm2 = kEI;
  a.torsion_modes = 1;
  a.gj_nm2 = 300.0;
  a.polar_inertia_kgm = ip;
  a.hinge_body_m = {0.0, 0.0, 0.5};
  a.nominal_orientation =  // z_i = z0, x_i = x0
      testing::frameFromAxes(Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ());
  a.length = model::Profile::constant(kL);
  a.slew[2].mode = model::AxisMode::Prescribed;
  a.slew[2].profile = model::Profile::spinUp(0.0, kSpin, 0.0, 1.0);  // at kSpin from 1 s on
  d.appendages.push_back(a);
  return d;
}

/// int_0^1 f(xi) dxi by composite Simpson (f smooth: error ~1e-15 with 4000 intervals).
template <class F>
double simpson(F f) {
  const int n = 4000;
  double sum = f(0.0) + f(1.0);
  for (int k = 1; k < n; ++k) sum += (k % 2 ? 4.0 : 2.0) * f(static_cast<double>(k) / n);
  return sum / (3.0 * n);
}

/// The whirl frequencies [rad/s] of the first bending mode in inertial axes, forward and
/// backward, from the Rayleigh beam's modal equations with one mode per plane. In inertial
/// axes let the deflection be (X, Y) phi(z/l) and the sections' tilts theta_y = X phi_xi / l
/// (about y), theta_x = -Y phi_xi / l (about x). Each section is a thin disc (I_p dz about its
/// axis, I_p dz / 2 across) spinning at Omega + theta_x' theta_y to second order, so
///   T = 1/2 m_e (X'^2 + Y'^2) + 1/2 int [I_p / 2 (theta_x'^2 + theta_y'^2)
///       + I_p (Omega + theta_x' theta_y)^2] dz
///     = 1/2 mu (X'^2 + Y'^2) - 2 r Omega X Y' + const,   V = 1/2 k (X^2 + Y^2),
///   r = (I_p / 2) (1/l) int phi_xi^2,  mu = m_e + r,  k = EI / l^3 int phi_xixi^2,
/// with m_e = rhoA l int phi^2 - (rhoA l int phi)^2 / M_total (the hub of finite mass moves
/// against the beam: the motion of the system's centre of mass is removed, docs/model.md
/// section 3.1). Lagrange: mu X'' + 2 r Omega Y' + k X = 0, mu Y'' - 2 r Omega X' + k Y = 0
/// (the gyroscopic matrix I_p Omega int phi' phi'). With Z = X + i Y ~ exp(i lambda t):
///   mu lambda^2 - 2 r Omega lambda - k = 0,  lambda = (r Omega +- sqrt(r^2 Omega^2 + mu k)) / mu:
/// forward w_f = (sqrt(.) + r Omega) / mu, backward w_b = (sqrt(.) - r Omega) / mu. Without the
/// sections' tilt (r = 0) both are sqrt(k / m_e): no splitting.
struct Whirl {
  double forward, backward, spin;
};

Whirl rayleighWhirl(const model::Spacecraft& sc, double ip) {
  const auto phi = [](double xi) { return modes::cantilever(1, xi); };
  const double i_ff = simpson([&](double x) { return phi(x).f * phi(x).f; });
  const double i_f = simpson([&](double x) { return phi(x).f; });
  const double i_d1 = simpson([&](double x) { return phi(x).d1 * phi(x).d1; });
  const double i_d2 = simpson([&](double x) { return phi(x).d2 * phi(x).d2; });
  const double m_total = kHubMass + kRhoA * kL;
  const double m_e = kRhoA * kL * i_ff - std::pow(kRhoA * kL * i_f, 2) / m_total;
  const double r = 0.5 * ip / kL * i_d1;
  const double k = kEI / std::pow(kL, 3) * i_d2;
  const double mu = m_e + r;
  const double spin = kSpin + sc.meanMotion();  // the slew on top of the orbital rate
  const double root = std::sqrt(r * r * spin * spin + mu * k);
  return {(root + r * spin) / mu, (root - r * spin) / mu, spin};
}

State spinningRest(const model::Spacecraft& sc, double t_s) {
  State s;
  s.theta = t_s * sc.meanMotion();  // circular orbit: theta = n t
  s.q = Eigen::VectorXd::Zero(sc.dof());
  s.qd = Eigen::VectorXd::Zero(sc.dof());
  return s;
}

/// The rotating-frame frequencies [rad/s] of the linearized bending block about the spinning
/// rest state: M from the equations, the stiffness and gyroscopic matrices by central
/// differences of f (the hub's coupling is of order m / J ~ 1e-12, the twist's of second
/// order), the eigenvalues of the first-order system, sorted by magnitude.
std::vector<double> rotatingFrameFrequencies(const model::Spacecraft& sc) {
  const int b0 = sc.layout().appendages[0].modal_offset;
  const State s0 = spinningRest(sc, 2.0);
  const dynamics::Equations e0 = dynamics::equationsOfMotion(sc, s0);
  const Eigen::Matrix2d M = e0.M.block(b0, b0, 2, 2);
  Eigen::Matrix2d K, G;
  const double h = 1e-7;
  for (int k = 0; k < 2; ++k) {
    State p = s0, m = s0;
    p.q[b0 + k] += h;
    m.q[b0 + k] -= h;
    K.col(k) = -(dynamics::equationsOfMotion(sc, p).f - dynamics::equationsOfMotion(sc, m).f)
                    .segment(b0, 2) /
               (2 * h);
    p = s0;
    m = s0;
    p.qd[b0 + k] += h;
    m.qd[b0 + k] -= h;
    G.col(k) = -(dynamics::equationsOfMotion(sc, p).f - dynamics::equationsOfMotion(sc, m).f)
                    .segment(b0, 2) /
               (2 * h);
  }
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A.block(0, 2, 2, 2) = Eigen::Matrix2d::Identity();
  A.block(2, 0, 2, 2) = -M.inverse() * K;
  A.block(2, 2, 2, 2) = -M.inverse() * G;
  const Eigen::Vector4cd ev = A.eigenvalues();
  std::vector<double> w;
  for (int k = 0; k < 4; ++k)
    if (ev[k].imag() > 0) w.push_back(ev[k].imag() * sc.meanMotion());  // per rad -> per s
  std::sort(w.begin(), w.end());
  return w;
}

TEST(DynamicsSectionTilt, SpinningShaftWhirlsSplitAsTheRayleighBeam) {
  const model::Spacecraft sc(whirlingShaft(kIp));
  const Whirl w = rayleighWhirl(sc, kIp);
  // In the coordinates of the spinning appendage frame the forward whirl turns at w_f - Omega,
  // the backward one at -(w_b + Omega).
  std::vector<double> expected = {std::abs(w.forward - w.spin), w.backward + w.spin};
  std::sort(expected.begin(), expected.end());
  const std::vector<double> measured = rotatingFrameFrequencies(sc);
  ASSERT_EQ(measured.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(measured[k] / expected[k], 1.0, 1e-8)
        << "measured " << measured[k] << " expected " << expected[k] << " rad/s";
    RecordProperty("rotating_frequency" + std::to_string(k) + "_relative_error",
                   sci(measured[k] / expected[k] - 1.0));
  }
  // The splitting is the section's: several per cent here, far above the tolerance.
  EXPECT_GT((w.forward - w.backward) / w.backward, 0.02);
  RecordProperty("forward_rad_s", sci(w.forward));
  RecordProperty("backward_rad_s", sci(w.backward));
}

/// A pure forward whirl (a circular motion of the deflection, X + i Y = eps exp(i w_f t) in
/// inertial axes): integrated, it stays circular at the predicted rate.
TEST(DynamicsSectionTilt, ForwardWhirlFromIntegration) {
  const model::Spacecraft sc(whirlingShaft(kIp));
  const Whirl w = rayleighWhirl(sc, kIp);
  const double n = sc.meanMotion();
  const double lambda = w.forward - w.spin;  // rotating frame [rad/s]
  const double eps = 1e-6;
  const int b0 = sc.layout().appendages[0].modal_offset;
  State s = spinningRest(sc, 2.0);
  s.q[b0] = eps;
  s.qd[b0 + 1] = eps * lambda / n;  // per rad of true anomaly
  const double period = 2 * M_PI / std::abs(lambda);
  std::vector<double> thetas;
  for (int k = 0; k <= 40; ++k) thetas.push_back(s.theta + k * 0.125 * period * n);  // 5 turns
  dynamics::IntegratorOptions opt;
  opt.rtol = 1e-12;
  opt.atol = 1e-18;
  opt.atol_angle_rad = 1e-18;
  opt.atol_modal_m = 1e-18;
  opt.method = dynamics::Method::Rkf78;
  opt.fast_modes = dynamics::FastModes::Resolved;
  const dynamics::IntegrationResult r = dynamics::integrate(sc, s, thetas, opt);
  ASSERT_FALSE(r.stopped) << r.stop_reason;
  ASSERT_EQ(r.samples.size(), thetas.size());
  double worst = 0.0;
  for (const State& x : r.samples) {
    const double t = (x.theta - s.theta) / n;
    const double dx = x.q[b0] - eps * std::cos(lambda * t);
    const double dy = x.q[b0 + 1] - eps * std::sin(lambda * t);
    worst = std::max(worst, std::hypot(dx, dy) / eps);
  }
  EXPECT_LT(worst, 1e-8);  // measured 1.2e-10; the backward whirl's rate would be 0.06 off
  RecordProperty("worst_relative_deviation", sci(worst));
}

double maxAbs(const Eigen::MatrixXd& x) { return x.cwiseAbs().maxCoeff(); }

/// The assembled route against the point route at random states (torsion_test.cpp's check),
/// with the bending coordinates up to u_scale [m] and their rates up to 50 u_scale per rad.
void expectSameEquations(const model::SpacecraftDescription& d, double u_scale) {
  const model::Spacecraft sc(d);
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 6; ++trial) {
    State s;
    s.theta = 0.1 + 0.4 * (u(rng) + 1.0);
    s.q.resize(sc.dof());
    s.qd.resize(sc.dof());
    for (int i = 0; i < sc.dof(); ++i) {
      const bool modal = sc.layout().names[i][0] == 'u';
      s.q[i] = (modal ? u_scale : 0.6) * u(rng);
      s.qd[i] = (modal ? 50 * u_scale : 0.6) * u(rng);
    }
    const dynamics::Equations a = dynamics::equationsOfMotion(sc, s);
    const dynamics::Equations p = dynamics::equationsOfMotionPointwise(sc, s);
    SCOPED_TRACE("trial " + std::to_string(trial));
    EXPECT_NEAR(a.lagrangian, p.lagrangian, 1e-12 * std::abs(p.lagrangian));
    EXPECT_NEAR(a.lagrangian, dynamics::lagrangianValue(sc, s), 1e-12 * std::abs(p.lagrangian));
    EXPECT_LE(maxAbs(a.M - p.M), 1e-12 * maxAbs(p.M)) << "assembled\n"
                                                      << a.M << "\npointwise\n"
                                                      << p.M;
    EXPECT_LE(maxAbs(a.f - p.f), 1e-11 * maxAbs(p.f))
        << "assembled " << a.f.transpose() << "\npointwise " << p.f.transpose();
    EXPECT_LE(maxAbs(a.momentum - p.momentum), 1e-12 * maxAbs(p.momentum));
  }
}

/// The whirling shaft with a small hub, gravity gradient, an elliptic orbit, a free slew and a
/// spin, and a second beam bending in one plane only, deploying: every term of the tilt (the
/// slopes' stretch while deploying, Omega . t, the gyroscopic terms, the tilted inertia in the
/// gravity gradient), with slopes up to ~0.5.
model::SpacecraftDescription everyTilt(bool stiffening) {
  model::SpacecraftDescription d = whirlingShaft(kIp);
  d.body.J_body_kgm2 = {300, 400, 500};
  d.gravity_gradient = true;
  d.orbit.eccentricity = 0.1;
  model::Appendage& a = d.appendages[0];
  a.geometric_stiffening = stiffening;
  a.modes_x = 2;
  a.torsion_modes = 2;
  a.hinge_body_m = {0.3, -0.2, 0.5};
  a.slew[0].mode = model::AxisMode::Free;
  a.slew[1].mode = model::AxisMode::Prescribed;
  a.slew[1].profile = model::Profile::sinusoidal(0, 40 * kDeg, 0, 3000);
  model::Appendage b = a;
  b.name = "deploying";
  b.modes_y = 0;
  b.torsion_modes = 0;
  b.polar_inertia_kgm = 0.5;
  b.hinge_body_m = {-0.5, 0.0, 0.0};
  b.nominal_orientation =
      testing::frameFromAxes(Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitX());
  b.length = model::Profile::constantRate(0.5, kL, 0, 3000);
  b.slew = {};
  d.appendages.push_back(b);
  return d;
}

TEST(DynamicsSectionTilt, AssembledEqualsPointwise) {
  expectSameEquations(everyTilt(false), 0.3);
  SCOPED_TRACE("geometric stiffening on");
  expectSameEquations(everyTilt(true), 0.3);
}

/// A beam bending in both planes and twisting, with section inertia, on a free hinge (two free
/// slews, no spring) of a tumbling hub, gravity gradient on, circular orbit: the Jacobi
/// integral is constant (the sections' tilt is in the one Lagrangian, docs/model.md
/// section 3.5).
TEST(DynamicsSectionTilt, JacobiIntegralConservedUnderAFreeSlew) {
  model::SpacecraftDescription d = testing::rigidBody(2000, 2600, 3000);
  model::Appendage a;
  a.name = "beam";
  a.mass_kg = 5.0;
  a.length_m = 4.0;
  a.modes_x = a.modes_y = 1;
  a.ei_x_nm2 = 2000.0;
  a.ei_y_nm2 = 2600.0;
  a.torsion_modes = 1;
  a.gj_nm2 = 200.0;
  a.polar_inertia_kgm = 0.3;
  a.hinge_body_m = {0.5, 0.2, 0.1};
  a.nominal_orientation =
      testing::frameFromAxes(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX());
  a.length = model::Profile::constant(4.0);
  a.slew[0].mode = model::AxisMode::Free;
  a.slew[2].mode = model::AxisMode::Free;
  d.appendages.push_back(a);
  const model::Spacecraft sc(d);
  const model::AppendageCoordinates& c = sc.layout().appendages[0];
  State s;
  s.theta = 0.0;
  s.q = Eigen::VectorXd::Zero(sc.dof());
  s.qd = Eigen::VectorXd::Zero(sc.dof());
  s.q[0] = 0.1;
  s.q[1] = -0.2;
  s.qd << 300.0, -200.0, 400.0, 600.0, -500.0, 0.0, 0.0, 0.0;  // rates per rad: ~0.5 rad/s
  s.q[c.modal_offset] = 0.2;                                   // slopes ~0.15
  s.q[c.modal_offset + 1] = -0.1;
  s.q[c.torsion_offset] = 0.05;
  std::vector<double> thetas;
  for (int k = 0; k <= 10; ++k) thetas.push_back(0.001 * k);  // 8.6 s: ~12 bending periods
  dynamics::IntegratorOptions opt;
  opt.rtol = 1e-11;
  opt.atol = 1e-13;
  opt.method = dynamics::Method::Dopri5;
  opt.fast_modes = dynamics::FastModes::Resolved;
  const dynamics::IntegrationResult r = dynamics::integrate(sc, s, thetas, opt);
  ASSERT_FALSE(r.stopped) << r.stop_reason;
  const double H0 = dynamics::jacobiIntegral(sc, r.samples.front());
  double worst = 0.0;
  for (const State& x : r.samples) {
    EXPECT_NEAR(dynamics::jacobiIntegral(sc, x), H0, 1e-9 * std::abs(H0));
    worst = std::max(worst, std::abs(dynamics::jacobiIntegral(sc, x) / H0 - 1.0));
  }
  RecordProperty("jacobi_relative_drift", sci(worst));
  // The slews did move and the beam did twist.
  EXPECT_GT(std::abs(r.samples.back().q[3] - s.q[3]), 0.1);
  EXPECT_GT(std::abs(r.samples.back().q[c.torsion_offset] - s.q[c.torsion_offset]), 1e-4);
}

/// The tape's tiltedSectionSums (partials written out, section_tilt_tape.cpp) against the
/// template over double (the formula of section_rotation.hpp): the same values, and its
/// partials the central differences of the template's.
TEST(DynamicsSectionTilt, TapeSumsArePartialsOfTheFormula) {
  const model::Spacecraft sc(everyTilt(true));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const int n = sc.dof();
  std::vector<double> q(n), qd(n);
  for (int k = 0; k < n; ++k) {
    q[k] = 0.3 * u(rng);
    qd[k] = 5.0 * u(rng);
  }
  const double O[3] = {0.7, -1.2, 2.5}, e[3] = {0.6, 0.0, 0.8};
  const double length = 1.3, stretch = 0.4;
  const auto sums = [&](const std::vector<double>& x, const std::vector<double>& xd, size_t i,
                        double& kin, double& grav) {
    dynamics::tiltedSectionSums<double>(sc, i, x, xd, {O[0], O[1], O[2]}, {e[0], e[1], e[2]},
                                        length, stretch, kin, grav);
  };
  for (size_t i = 0; i < 2; ++i) {
    SCOPED_TRACE("appendage " + std::to_string(i + 1));
    dynamics::Tape tape;
    std::vector<dynamics::TapeScalar> tq(n), tqd(n);
    for (int k = 0; k < n; ++k) tq[k] = dynamics::TapeScalar(q[k], tape.input(), &tape);
    for (int k = 0; k < n; ++k) tqd[k] = dynamics::TapeScalar(qd[k], tape.input(), &tape);
    dynamics::V3<dynamics::TapeScalar> tO, te;
    for (int c = 0; c < 3; ++c) tO[c] = dynamics::TapeScalar(O[c], tape.input(), &tape);
    for (int c = 0; c < 3; ++c) te[c] = dynamics::TapeScalar(e[c], tape.input(), &tape);
    dynamics::TapeScalar tk, tg;
    dynamics::tiltedSectionSums(sc, i, tq, tqd, tO, te, length, stretch, tk, tg);
    double kin, grav;
    sums(q, qd, i, kin, grav);
    EXPECT_NEAR(tk.v.a, kin, 1e-14 * std::abs(kin));
    EXPECT_NEAR(tg.v.a, grav, 1e-14);
    tape.reverse(tk.i);
    const double h = 1e-6;
    for (int k = 0; k < n; ++k) {
      std::vector<double> p = q, m = q;
      p[k] += h;
      m[k] -= h;
      double kp, km, g;
      sums(p, qd, i, kp, g);
      sums(m, qd, i, km, g);
      EXPECT_NEAR(tape.adjoint(tq[k].i).a, (kp - km) / (2 * h), 1e-7 * (1 + std::abs(kin)))
          << "d/dq " << k;
      p = qd;
      m = qd;
      p[k] += h;
      m[k] -= h;
      sums(q, p, i, kp, g);
      sums(q, m, i, km, g);
      EXPECT_NEAR(tape.adjoint(tqd[k].i).a, (kp - km) / (2 * h), 1e-7 * (1 + std::abs(kin)))
          << "d/dq' " << k;
    }
  }
}

}  // namespace
}  // namespace dsdsa
