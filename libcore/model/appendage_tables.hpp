#pragma once
// Precomputed, immutable tables of one appendage: the material points of the
// quadrature over the deployed part (in nondimensional coordinates, so they hold for
// any deployed length), the mode shapes at those points, the stowed-mass points and
// the strain-energy matrices. Derived once from the description (docs/model.md section 2).
#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "model/spacecraft.hpp"
#include "modes/torsion_modes.hpp"

namespace dsdsa::model {

struct AppendageTables {
  // Deployed material, one entry per quadrature point. Position in the appendage frame:
  // r = [sum_m shape(p, m) u_m along x_i or y_i, y_m[p], l xi[p]].
  std::vector<double> xi;               ///< z_i / l
  std::vector<double> y_m;              ///< y_i [m] (0 for a beam)
  std::vector<double> mass_frac;        ///< fraction of the deployed mass; sums to 1
  Eigen::MatrixXd shape;                ///< points x modes: mode shape value
  Eigen::MatrixXd shape_xi;             ///< points x modes: d shape / d xi
  std::vector<int> mode_axis;           ///< per mode: 0 deflects along x_i, 1 along y_i
  std::vector<std::string> mode_names;  ///< "x1", "y2", plate (j, k > 0): "x1w2"
  // Stowed mass at the hinge (a point for a beam, spread along the edge for a plate).
  std::vector<double> stowed_y_m;
  std::vector<double> stowed_frac;  ///< sums to 1
  // A plate whose modes are all uniform across the width (k = 0, or rigid) moves rigidly
  // across it: its points sit at y = 0 and the spread in y enters exactly through the
  // second moments sum m y^2 per unit deployed and stowed mass [m^2] (the kinematics adds
  // them as one pair of points at +-1 m along y_i; the first moments vanish).
  double width_moment_deployed_m2 = 0.0;
  double width_moment_stowed_m2 = 0.0;
  // Strain energy V = 1/2 u^T (K_l3 / l^3 + K_l1 / l + K_lm1 l) u, u in metres.
  Eigen::MatrixXd K_l3, K_l1, K_lm1;
  /// Their nonzero entries (m, k), row by row.
  struct StiffnessEntry {
    int m, k;
    double k3, k1, km1;
  };
  std::vector<StiffnessEntry> stiffness_entries;
  /// Tables built at different times have different serials (copies share it with their
  /// contents): a per-thread cache keyed on it cannot mistake one appendage for another.
  std::uint64_t serial = 0;
  /// Tip value of each mode shape at (xi = 1, y = 0), for tip deflections.
  Eigen::VectorXd tip_shape;

  // Geometric stiffening (docs/model.md section 2.3; empty without it): the pairs (a, b),
  // a <= b, of modes deflecting along the same axis, and at each deployed point the
  // shortening integral H_ab = int_0^xi w_a,xi w_b,xi dxi' along its line y = const and its
  // derivative w_a,xi w_b,xi. The point moves toward the root by 1/(2 l) sum u_a u_b H_ab.
  std::vector<std::array<int, 2>> shortening_pairs;
  Eigen::MatrixXd shortening;     ///< points x pairs: H_ab
  Eigen::MatrixXd shortening_xi;  ///< points x pairs: d H_ab / d xi

  // The deployed material as moments (for the assembled equations of motion): with the
  // basis f_0 = 1, f_1 = xi, f_2 = y, f_{3+m} = shape_m, f_{3+nm+m} = shape_xi_m (1 - xi),
  // then, with np shortening pairs, f_{3+2nm+k} = shortening_k and
  // f_{3+2nm+np+k} = shortening_xi_k (1 - xi), over the quadrature points,
  // gram(a, b) = sum_p mass_frac[p] f_a f_b. Every position and rate component of a
  // deployed point is a combination of the basis.
  Eigen::MatrixXd gram;
  double stowed_y_mean_m = 0.0;    ///< sum stowed_frac y
  double stowed_y2_mean_m2 = 0.0;  ///< sum stowed_frac y^2

  /// A beam's torsion modes at its deployed points (docs/model.md section 2.5; count 0
  /// without them).
  modes::TorsionTables torsion;
  /// A beam with section inertia (polar_inertia_kgm > 0; empty otherwise): points x modes,
  /// phi_m,xixi (1 - xi) - phi_m,xi, the stretch part of the material rate of the bending
  /// slope while the beam deploys (the section tilts with the slope, docs/model.md
  /// section 2.5).
  Eigen::MatrixXd slope_stretch;
};

/// Basis indices of gram (see AppendageTables::gram).
inline constexpr int kBasisOne = 0, kBasisXi = 1, kBasisY = 2;
inline int basisShape(int m) { return 3 + m; }
inline int basisStretch(int n_modes, int m) { return 3 + n_modes + m; }
inline int basisShortening(int n_modes, int k) { return 3 + 2 * n_modes + k; }
inline int basisShorteningStretch(int n_modes, int n_pairs, int k) {
  return 3 + 2 * n_modes + n_pairs + k;
}

AppendageTables buildAppendageTables(const Appendage& a);

}  // namespace dsdsa::model
