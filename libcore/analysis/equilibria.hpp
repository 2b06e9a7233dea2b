#pragma once
// Relative equilibria: the stationary points of the equivalent potential V_e of a
// frozen spacecraft in a circular orbit (thesis Chapter 4), found by a multi-start
// search (NLopt) over the libration angles, the free appendage rotations and the static
// modal deflections, refined by Newton steps with the AD Hessian, merged and classified.
//
// Charts. The libration angles are singular at roll = +-90 deg (docs/model.md section 1). Every
// local solve runs in a chart A_s centred on its own start (angles start at zero), and
// re-charts (A_s := A_s A_B(angles), angles := 0) whenever |cos roll| drops below
// SearchOptions::singular_cos. A point is finally reported in the description's own
// chart if it is regular there, else in the chart A_0 P with P the signed permutation
// nearest to it (so the 8 equilibria of a rigid body with z0 along the local vertical
// appear with angles near zero in a regular chart).
#include <Eigen/Dense>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "analysis/stability.hpp"
#include "model/spacecraft.hpp"

namespace dsdsa::analysis {

// Completeness. The search first starts from every symmetric candidate (each of the 24
// proper signed permutations of the body axes onto the orbital axes, times the free
// appendage angles at multiples of 90 deg), then adds rounds of `starts` random starts
// until `rounds_until_stable` consecutive rounds find nothing new, at most `max_rounds`.
struct SearchOptions {
  int starts = 200;        ///< random starts per round
  std::uint64_t seed = 1;  ///< of the start generator (std::mt19937_64)
  /// Start from the symmetric candidates first (cheap: Newton converges at once there).
  bool symmetric_candidates = true;
  /// Stop after this many consecutive random rounds that found no new equilibrium.
  int rounds_until_stable = 1;
  /// Cap on the random rounds (the search then reports stable = false).
  int max_rounds = 20;
  /// true: free appendage rotations start uniform in [-pi, pi); false: at their nominal
  /// (description) values. Modal coordinates always start at zero: the strain energy makes
  /// V_e convex in them near the undeformed shape, so one static deflection per orientation.
  bool random_free_angles = true;
  /// Re-chart when |cos roll| falls below this (60 deg from the singularity's 90).
  double singular_cos = 0.5;
};

/// A stationary point of V_e.
struct Equilibrium {
  Eigen::Matrix3d chart = Eigen::Matrix3d::Identity();  ///< A_s the angles in q are measured from
  Eigen::VectorXd q;                                    ///< coordinates in that chart
  Eigen::Matrix3d orientation;                          ///< A = A_s A_B(q): orbital -> body
  double potential = 0.0;                               ///< V_e / n^2 [kg m^2]
  double gradient_norm = 0.0;                           ///< |dV_e/dq| after refinement
  int hits = 1;                                         ///< starts that converged here
  int candidate_hits = 0;     ///< of those, symmetric candidates (the rest random starts)
  StabilityReport stability;  ///< in the chart above
};

/// |dV_e/dq| below this times the inertia scale (trace of the system inertia) accepts a
/// point as stationary. Newton steps reach ~1e-15; the spurious minima of |grad V_e|^2 that
/// are not stationary have |grad| of order the scale, so 1e-8 separates them with margin.
inline constexpr double kStationaryRelative = 1e-8;
/// Two equilibria are the same point when their orientation matrices differ by less than
/// this (Frobenius), their free angles modulo 2 pi and modal coordinates (m) too.
inline constexpr double kSamePoint = 1e-6;

/// Free angles take the four multiples of 90 deg in the symmetric candidates while
/// 4^(free angles) is at most this, else {0, 180 deg} while 2^k is, else their nominal values.
inline constexpr int kMaxFreeAngleCombinations = 64;

/// A search and how it went.
struct EquilibriumSearch {
  std::vector<Equilibrium> equilibria;  ///< sorted by V_e, each classified
  int candidate_starts = 0;             ///< symmetric candidates tried
  int random_starts = 0;                ///< random starts tried (rounds x opt.starts)
  int rounds = 0;                       ///< random rounds run
  /// true when the last `rounds_until_stable` rounds found nothing new (false: max_rounds hit)
  bool stable = false;
  /// Indices into `equilibria` of those reached by one random start only and by no
  /// symmetric candidate: found by luck, so others like them may have been missed.
  std::vector<int> reached_once;
};

/// The search described above. `frozen` must describe a circular orbit with nothing
/// prescribed (frozenDescription).
EquilibriumSearch searchEquilibria(const model::SpacecraftDescription& frozen,
                                   const SearchOptions& opt = {});

/// searchEquilibria(...).equilibria: all the stationary points found, sorted by V_e.
std::vector<Equilibrium> findEquilibria(const model::SpacecraftDescription& frozen,
                                        const SearchOptions& opt = {});

/// The stationary point reached from q0 (coordinates in the description's own chart):
/// the nominal equilibrium of a file's initial state (`--nominal`), fully classified
/// (potential, stability), with no random search (hits = 1, candidate_hits = 0). Newton steps first
/// (they converge to the nearby stationary point), the NLopt + Newton solve if they fail. Empty
/// when neither reaches a stationary point.
std::optional<Equilibrium> refineEquilibrium(const model::SpacecraftDescription& frozen,
                                             const Eigen::VectorXd& q0,
                                             const SearchOptions& opt = {});

/// The body axes along the orbital axes, e.g. "x0=+X y0=+Z z0=-Y"; an axis not aligned
/// within 1e-6 is written with '~' (e.g. "x0~+X").
std::string orientationName(const Eigen::Matrix3d& A);
/// Orientation matrix from a name as above ("x0=+X y0=+Z z0=-Y"); InputError if malformed.
Eigen::Matrix3d orientationFromName(const std::string& name);

}  // namespace dsdsa::analysis
