#pragma once
// Stability of a relative equilibrium, judged twice (thesis Section 4.1):
//  - by the stiffness matrix K = Hessian of V_e: positive definite => Liapunov stable
//    (H* = T2 + V_e - V_e0 is a Liapunov function; sufficient only);
//  - by the eigenvalues of the linearized gyroscopic system M q'' + G q' + K q = 0: all
//    purely imaginary => linearly stable. This catches gyroscopic stabilisation where
//    K is indefinite (the DeBra-Delp region of a rigid body).
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "analysis/linearize.hpp"
#include "model/spacecraft.hpp"

namespace dsdsa::analysis {

/// K verdict: Definite (stable), Indefinite (a negative eigenvalue: not proven stable by
/// K), Semidefinite (a zero eigenvalue within the tolerance).
enum class KVerdict { Definite, Indefinite, Semidefinite };
/// Linearized verdict: Stable (all eigenvalues purely imaginary and nonzero), Unstable
/// (an eigenvalue with a positive real part), Marginal (a zero eigenvalue).
enum class LinearVerdict { Stable, Unstable, Marginal };

/// "stable", "indefinite", "semidefinite" / "stable", "unstable", "marginal".
std::string name(KVerdict v);
std::string name(LinearVerdict v);

/// |eigenvalue of K| below this times the largest |eigenvalue| counts as zero: K comes
/// from AD to round-off (~1e-15 relative); 1e-10 leaves margin for the refinement error
/// of the equilibrium itself.
inline constexpr double kKZeroRelative = 1e-10;
/// |Re s| below this times max |s| counts as zero: a nonsymmetric eigenvalue problem loses
/// up to sqrt(eps) ~ 1e-8 at (near-)repeated roots; 1e-6 leaves margin.
inline constexpr double kRealPartRelative = 1e-6;

struct StabilityReport {
  Linearization lin;               ///< M, G, K by AD (linearizeAtRest)
  Eigen::VectorXd k_eigenvalues;   ///< ascending
  Eigen::MatrixXd k_eigenvectors;  ///< columns
  KVerdict k_verdict = KVerdict::Definite;
  Eigen::VectorXcd eigenvalues;  ///< of the first-order form, per rad of true anomaly
  LinearVerdict linear_verdict = LinearVerdict::Stable;
  double max_real_part = 0.0;           ///< largest Re s (growth per rad of true anomaly)
  std::vector<double> frequencies_cpo;  ///< natural frequencies [cycles per orbit], ascending
  /// For each negative eigenvalue of K, the dominant coordinates of its eigenvector
  /// (components >= half the largest), joined by '+'. A K verdict only: the gyroscopic
  /// (linear) verdict may still be stable with entries here (DeBra-Delp region).
  std::vector<std::string> k_negative_coordinates;
};

/// Classifies the relative equilibrium q of a frozen spacecraft in a circular orbit
/// (q' = 0). M, G, K by AD (linearizeAtRest).
StabilityReport analyseStability(const model::Spacecraft& sc, const Eigen::VectorXd& q);

/// The K verdict of a symmetric matrix with the tolerance above.
KVerdict classifyStiffness(const Eigen::VectorXd& ascending_eigenvalues);

}  // namespace dsdsa::analysis
