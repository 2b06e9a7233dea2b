// The tables of one appendage assembled from its kind (model/appendage_kind.hpp): the
// kind gives the modes, the material points, the stowed mass and the strain energy; this
// file fills AppendageTables and the moments of the material (docs/model.md section 2).
#include "model/appendage_tables.hpp"

#include <algorithm>
#include <atomic>

#include "model/appendage_kind.hpp"
#include "modes/quadrature.hpp"
#include "modes/shortening.hpp"

namespace dsdsa::model {
namespace {

/// "x1", "y2"; plate modes with a shape across the width (k > 0): "x1w2".
std::string modeName(const ModeSpec& s) {
  std::string name(1, s.axis == 0 ? 'x' : 'y');
  name += std::to_string(s.j);
  if (s.k > 0) {
    name += 'w';
    name += std::to_string(s.k);
  }
  return name;
}

/// The shortening pairs and, at every deployed point, H_ab = int_0^xi w_a,xi w_b,xi along
/// its line (eta fixed) and w_a,xi w_b,xi (docs/model.md section 2.3).
void fillShortening(const AppendageKindModel& kind, const Appendage& a,
                    const std::vector<ModeSpec>& specs, const DeployedMaterial& material,
                    AppendageTables& t) {
  const int n_modes = static_cast<int>(specs.size());
  for (int m = 0; m < n_modes; ++m)
    for (int n = m; n < n_modes; ++n)
      if (specs[m].axis == specs[n].axis) t.shortening_pairs.push_back({m, n});
  const int n_pairs = static_cast<int>(t.shortening_pairs.size());
  const int n_points = static_cast<int>(material.points.size());
  t.shortening.setZero(n_points, n_pairs);
  t.shortening_xi.setZero(n_points, n_pairs);
  const modes::QuadratureRule rule = alongRule(a, specs);
  for (int p = 0; p < n_points; ++p) {
    const double eta = material.points[static_cast<size_t>(p)].eta;
    const auto slopes = [&](double x) {
      Eigen::VectorXd s(n_modes);
      for (int m = 0; m < n_modes; ++m) s[m] = kind.shape(specs[m], x, eta).w_xi;
      return s;
    };
    const Eigen::MatrixXd H = modes::shorteningIntegrals(slopes, t.xi[p], rule);
    for (int k = 0; k < n_pairs; ++k) {
      const auto [m, n] = t.shortening_pairs[static_cast<size_t>(k)];
      t.shortening(p, k) = H(m, n);
      t.shortening_xi(p, k) = t.shape_xi(p, m) * t.shape_xi(p, n);
    }
  }
}

/// The deployed points, their mode shapes and the strain-energy matrices.
void fillDeployed(const AppendageKindModel& kind, const Appendage& a,
                  const std::vector<ModeSpec>& specs, AppendageTables& t) {
  const DeployedMaterial material = kind.deployed(a, specs);
  const int n_modes = static_cast<int>(specs.size());
  const int n_points = static_cast<int>(material.points.size());
  t.shape.setZero(n_points, n_modes);
  t.shape_xi.setZero(n_points, n_modes);
  t.K_l3.setZero(n_modes, n_modes);
  t.K_l1.setZero(n_modes, n_modes);
  t.K_lm1.setZero(n_modes, n_modes);
  // The sections of a beam tilt with its slope (docs/model.md section 2.5).
  const bool tilts = a.kind == AppendageKind::Beam && a.polar_inertia_kgm > 0.0;
  if (tilts) t.slope_stretch.setZero(n_points, n_modes);
  std::vector<modes::PlateShapeValue> sv(static_cast<size_t>(n_modes));
  for (int p = 0; p < n_points; ++p) {
    const MaterialPoint& point = material.points[static_cast<size_t>(p)];
    t.xi.push_back(point.xi);
    t.y_m.push_back(point.y_m);
    t.mass_frac.push_back(point.mass_frac);
    for (int m = 0; m < n_modes; ++m) {
      sv[m] = kind.shape(specs[m], point.xi, point.eta);
      t.shape(p, m) = sv[m].w;
      t.shape_xi(p, m) = sv[m].w_xi;
      if (tilts) t.slope_stretch(p, m) = sv[m].w_xixi * (1.0 - point.xi) - sv[m].w_xi;
    }
    kind.addStrainEnergy(a, specs, point, sv, t);
  }
  t.width_moment_deployed_m2 = material.width_moment_m2;
  if (a.geometric_stiffening) fillShortening(kind, a, specs, material, t);
}

/// gram(a, b) = sum_p mass_frac[p] f_a f_b over the basis of AppendageTables::gram, and
/// the stowed mass's first and second moments across the width.
void fillMoments(AppendageTables& t) {
  const int n_points = static_cast<int>(t.xi.size());
  const int n_modes = static_cast<int>(t.mode_names.size());
  const int n_pairs = static_cast<int>(t.shortening_pairs.size());
  Eigen::MatrixXd basis(n_points, 3 + 2 * n_modes + 2 * n_pairs);
  for (int q = 0; q < n_points; ++q) {
    basis(q, kBasisOne) = 1.0;
    basis(q, kBasisXi) = t.xi[q];
    basis(q, kBasisY) = t.y_m[q];
    for (int m = 0; m < n_modes; ++m) {
      basis(q, basisShape(m)) = t.shape(q, m);
      basis(q, basisStretch(n_modes, m)) = t.shape_xi(q, m) * (1.0 - t.xi[q]);
    }
    for (int k = 0; k < n_pairs; ++k) {
      basis(q, basisShortening(n_modes, k)) = t.shortening(q, k);
      basis(q, basisShorteningStretch(n_modes, n_pairs, k)) =
          t.shortening_xi(q, k) * (1.0 - t.xi[q]);
    }
  }
  const Eigen::Map<const Eigen::VectorXd> w(t.mass_frac.data(), n_points);
  t.gram = basis.transpose() * w.asDiagonal() * basis;
  for (size_t s = 0; s < t.stowed_y_m.size(); ++s) {
    t.stowed_y_mean_m += t.stowed_frac[s] * t.stowed_y_m[s];
    t.stowed_y2_mean_m2 += t.stowed_frac[s] * t.stowed_y_m[s] * t.stowed_y_m[s];
  }
}

}  // namespace

modes::QuadratureRule alongRule(const Appendage& a, const std::vector<ModeSpec>& modes) {
  int max_j = 1;
  for (const ModeSpec& s : modes) max_j = std::max(max_j, s.j);
  // Torsion (docs/model.md section 2.5): products of two shaft modes, which are not
  // polynomials; twice the index keeps the rule's error far below round-off of the energies.
  if (a.torsion_modes > 0) max_j = std::max(max_j, 2 * a.torsion_modes);
  // The shortening puts products of four shapes into the moments (H_ab H_cd, H_ab phi_c).
  const bool four = a.geometric_stiffening && !modes.empty();
  return modes::gaussLegendre(modes::quadratureOrderFor(four ? 2 * max_j : max_j));
}

AppendageTables buildAppendageTables(const Appendage& a) {
  const AppendageKindModel& kind = kindModelOf(a, a.name);
  const std::vector<ModeSpec> specs = kind.modes(a);
  AppendageTables t;
  for (const ModeSpec& s : specs) {
    t.mode_axis.push_back(s.axis);
    t.mode_names.push_back(modeName(s));
  }
  fillDeployed(kind, a, specs, t);
  for (int m = 0; m < t.K_l3.rows(); ++m)
    for (int k = 0; k < t.K_l3.cols(); ++k)
      if (t.K_l3(m, k) != 0.0 || t.K_l1(m, k) != 0.0 || t.K_lm1(m, k) != 0.0)
        t.stiffness_entries.push_back({m, k, t.K_l3(m, k), t.K_l1(m, k), t.K_lm1(m, k)});
  static std::atomic<std::uint64_t> serials{0};
  t.serial = ++serials;
  StowedMaterial stowed = kind.stowed(a, specs);
  t.stowed_y_m = std::move(stowed.y_m);
  t.stowed_frac = std::move(stowed.frac);
  t.width_moment_stowed_m2 = stowed.width_moment_m2;
  t.tip_shape.setZero(static_cast<int>(specs.size()));
  for (size_t m = 0; m < specs.size(); ++m)
    t.tip_shape(static_cast<int>(m)) = kind.shape(specs[m], 1.0, 0.5).w;
  fillMoments(t);
  if (a.kind == AppendageKind::Beam)
    t.torsion = modes::torsionTables(a.torsion_modes, a.gj_nm2, t.xi, t.mass_frac);
  return t;
}

}  // namespace dsdsa::model
