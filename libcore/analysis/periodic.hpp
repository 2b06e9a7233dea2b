#pragma once
// Periodic solutions in an elliptic orbit and their Floquet stability (issue 17; beyond
// the thesis, whose Chapter 4 treats circular orbits only).
//
// In an elliptic orbit the gravity-gradient forcing depends on the true anomaly theta, so
// there are no relative equilibria; the attitude motions of interest are the 2 pi-periodic
// solutions x(theta + 2 pi) = x(theta), x = [q; q'] (primes d/dtheta), of the full
// (non-frozen-orbit) equations of motion M q'' = f (dynamics/equations.hpp, docs/model.md
// section 3). They are found by shooting: Newton on the one-orbit map P(x0) - x0 = 0, whose
// Jacobian is the monodromy matrix minus I, continued in e from a circular-orbit
// equilibrium (e = 0, where the equilibrium is the periodic solution) to the file's e, so
// each periodic solution is tied to the equilibrium it grows from.
//
// Floquet theory: the solution is stable (linearly) when every eigenvalue (multiplier) of
// the monodromy matrix dP/dx0 lies on or inside the unit circle. For a conservative system
// the monodromy is symplectic (in canonical coordinates; [q; q'] are related to them by a
// 2 pi-periodic change, which keeps the eigenvalues): multipliers in reciprocal pairs,
// product 1, so stability means all on the unit circle.
//
// Numerics: Boost.Odeint runge_kutta_fehlberg78 (controlled, integrate_adaptive) on the
// first-order system, with the variational equations Phi' = J Phi where a Jacobian is
// needed; J = d[q'; q'']/d[q; q'] by central differences of dynamics::accelerations (an AD
// Jacobian of M^-1 f is not available through the dynamics interface; the differences are
// second order, error ~ step^2 ~ 1e-12 relative). Each right-hand side of the variational
// system costs 1 + 4n evaluations of q'' against 1 for the state alone, so Newton is a chord
// method (PeriodicOptions::reuse_jacobian): it keeps the arcs' Jacobians of the last
// variational integration, even from an earlier e, integrates the state alone while the
// closure falls fast enough, and integrates the variational equations again only when it
// does not, and once at each recorded e for the monodromy at the solution itself.
#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "analysis/equilibria.hpp"
#include "model/spacecraft.hpp"

namespace dsdsa::analysis {

struct PeriodicOptions {
  double e_step = 0.01;  ///< largest continuation step in e (halved on failure)
  /// A step is refused (and halved) when Newton moves the predicted states by more than
  /// this (max norm) [rad, m, per rad]: it then jumped to another branch.
  double max_correction = 0.1;
  int max_step_halvings = 6;    ///< a step is halved at most this many times
  int newton_iterations = 15;   ///< per continuation step
  double closure_tol = 1e-11;   ///< accept when max |x(2 pi) - x(0)| is below this
  double rtol = 1e-12;          ///< integrator (relative, on x and Phi)
  double atol = 1e-13;          ///< integrator (absolute)
  double jacobian_step = 1e-6;  ///< central-difference step, times max(1, |x_j|)
  /// Multiple shooting over this many equal arcs of the orbit: an unstable solution's
  /// perturbations grow by the largest multiplier over a whole orbit (e.g. 1e4 for a
  /// pitch-unstable rigid body), over an arc only by its N-th root.
  int segments = 4;
  double max_newton_step = 0.5;  ///< largest Newton correction (max norm) [rad, m, per rad]
  double max_angle_rad = 3.0;    ///< an arc whose libration angle leaves this fails
  long max_steps = 20000;        ///< integrator steps per arc before it fails
  /// The variational equations on J interpolated (a Chebyshev series over each arc from
  /// J at `jacobian_nodes` Lobatto points of the state integrated alone) rather than J
  /// differenced at every stage: accepted when the series' last two coefficients are below
  /// `jacobian_series_tol` times J's largest entry (analysis/periodic_variational.cpp).
  bool interpolate_jacobian = true;
  int jacobian_nodes = 33;
  double jacobian_series_tol = 1e-10;
  /// Chord Newton (the arcs' Jacobians reused across iterations and continuation steps,
  /// refreshed when the closure falls by less than `chord_rate` per iteration); false: a
  /// fresh Jacobian every iteration (full Newton, every arc with the variational equations).
  bool reuse_jacobian = true;
  double chord_rate = 0.1;
  /// Stable when every multiplier has modulus <= 1 + this: the monodromy is accurate to
  /// ~1e-9 (integration and differences); symplectic pairs on the unit circle split off it
  /// only by that error.
  double multiplier_tol = 1e-6;
};

/// Floquet verdict of a periodic solution.
enum class FloquetVerdict { Stable, Unstable };
/// "stable" | "unstable".
std::string name(FloquetVerdict v);

struct FloquetReport {
  Eigen::MatrixXd monodromy;      ///< dx(theta0 + 2 pi) / dx(theta0), x = [q; q']
  Eigen::VectorXcd multipliers;   ///< its eigenvalues, by decreasing modulus
  double max_abs_multiplier = 0;  ///< largest modulus
  double multiplier_product = 0;  ///< det of the monodromy (1 for a conservative system)
  FloquetVerdict verdict = FloquetVerdict::Stable;
};

/// Multipliers, their largest modulus, product and the verdict (tolerance as above).
FloquetReport floquetReport(const Eigen::MatrixXd& monodromy, double multiplier_tol = 1e-6);

/// x(theta0 + 2 pi) and the monodromy from x0 = [q0; q0'] at theta0.
/// ok is false when the integration failed (singular mass matrix, an angle beyond
/// opt.max_angle_rad, or more than opt.max_steps steps).
struct OneOrbitMap {
  bool ok = false;
  Eigen::VectorXd x_end;
  Eigen::MatrixXd monodromy;
};
OneOrbitMap oneOrbitMap(const model::Spacecraft& sc, const Eigen::VectorXd& x0, double theta0,
                        const PeriodicOptions& opt = {});

/// What a periodic solution cost, summed over its continuation (the tables' metadata).
struct PeriodicWork {
  long state_arcs = 0;        ///< arcs integrated with the state alone
  long variational_arcs = 0;  ///< arcs integrated with the variational equations
  long steps = 0;             ///< integrator steps, every arc
  long rhs = 0;               ///< evaluations of q'' (dynamics::accelerations)
  int newton_iterations = 0;  ///< one-orbit residuals evaluated
  int refused_steps = 0;      ///< continuation steps refused (then halved)
  PeriodicWork& operator+=(const PeriodicWork& o);
};

struct PeriodicSolution {
  Equilibrium origin;  ///< the circular-orbit equilibrium it grows from
  /// A_s the angles are measured from: the origin's orientation (the signed permutation of
  /// the axes when it is one), so the angles start near zero.
  Eigen::Matrix3d chart;
  double theta0 = 0;           ///< true anomaly of the initial state [rad]
  double eccentricity = 0;     ///< reached (the description's when converged)
  bool converged = false;      ///< false: continuation stopped at `eccentricity`
  int continuation_steps = 0;  ///< e steps taken
  Eigen::VectorXd q0;          ///< initial coordinates in `chart` [rad, m]
  Eigen::VectorXd qd0;         ///< initial dq/dtheta [rad or m per rad of true anomaly]
  double closure = 0;          ///< max |x(theta0 + 2 pi) - x(theta0)|
  FloquetReport floquet;       ///< at `eccentricity`
  PeriodicWork work;           ///< from e = 0 to `eccentricity`
};

/// The periodic solution grown from `origin` (an equilibrium of the circular copy of
/// `d`, e.g. from findEquilibria(circularDescription(d))), by continuation in e from 0 to
/// d.orbit.eccentricity. `d` must have nothing prescribed (frozenDescription first);
/// its initial true anomaly is theta0.
PeriodicSolution continuePeriodicSolution(const model::SpacecraftDescription& d,
                                          const Equilibrium& origin,
                                          const PeriodicOptions& opt = {});

/// The same along one continuation, recorded at each of the ascending `eccentricities`
/// (d.orbit.eccentricity is ignored): the rows of a chart in e. Past a failure every
/// later entry has converged = false and holds the last e reached.
std::vector<PeriodicSolution> continuePeriodicSolutions(const model::SpacecraftDescription& d,
                                                        const Equilibrium& origin,
                                                        const std::vector<double>& eccentricities,
                                                        const PeriodicOptions& opt = {});

/// `d` with a circular orbit (e = 0), for the equilibria the continuation starts from.
model::SpacecraftDescription circularDescription(const model::SpacecraftDescription& d);

/// Every circular-orbit equilibrium (searchEquilibria with `search`) continued to the
/// description's e, in the order of the equilibria (by V_e).
std::vector<PeriodicSolution> findPeriodicSolutions(const model::SpacecraftDescription& d,
                                                    const PeriodicOptions& opt = {},
                                                    const SearchOptions& search = {});

}  // namespace dsdsa::analysis
