// The plate kinds' shared part (model/kinds/plate_common.hpp): keys, checks, modes, the
// material points across the width, the stowed edge and the strain energy of a thin plate
// (docs/model.md section 2).
#include "model/kinds/plate_common.hpp"

#include <algorithm>
#include <cmath>

#include "model/appendage_tables.hpp"
#include "model/checks.hpp"

namespace dsdsa::model {
namespace {

bool rigidAcross(const std::vector<ModeSpec>& specs) {
  bool rigid = true;
  for (const ModeSpec& s : specs) rigid = rigid && s.k == 0;
  return rigid;
}

/// Across the width the integrands are polynomials in y of degree 2 (mass, y, y^2) for
/// the uniform shape (k = 0) and degree 4 with the linear one (k = 1; degree 5 with the
/// geometric stiffening's products of four shapes): 2 and 3 Gauss points are exact. Elastic
/// free-free shapes (k >= 2) need the full order (twice the index for four shapes). A plate
/// rigid across its width has one point at mid-width (its spread enters as a second moment).
modes::QuadratureRule acrossRule(const Appendage& a, const std::vector<ModeSpec>& specs) {
  if (rigidAcross(specs)) return modes::QuadratureRule{{0.5}, {1.0}};
  int k_max = 0;
  for (const ModeSpec& s : specs) k_max = std::max(k_max, s.k);
  const int elastic = modes::quadratureOrderFor(a.geometric_stiffening ? 2 * k_max : k_max);
  return modes::gaussLegendre(k_max == 0 ? 2 : (k_max == 1 ? 3 : elastic));
}

}  // namespace

const std::vector<ParameterKey>& PlateKindBase::keys() const {
  static const KeyRange kPoisson{-1.0, 0.5, false, false};
  static const std::vector<ParameterKey> k = {
      {"width_m", KeyType::Number, "m", true, 0.0, kPositive, &Appendage::width_m, {}},
      {"planform",
       KeyType::Choice,
       "",
       false,
       0.0,
       {},
       &Appendage::planform,
       {{"rectangle", Planform::Rectangle}, {"diamond", Planform::Diamond}}},
      {"d_nm", KeyType::Number, "N m", false, 0.0, kNonNegative, &Appendage::d_nm, {}},
      {"poisson", KeyType::Number, "", false, 0.3, kPoisson, &Appendage::poisson, {}},
      {"plate_modes", KeyType::ModePairs, "", false, 0.0, {}, &Appendage::plate_modes, {}},
  };
  return k;
}

void PlateKindBase::validate(const Appendage& a, const std::string& p) const {
  if (a.modes_x != 0 || a.modes_y != 0)
    fail(p + ".modes_x", "a plate deflects only normal to its plane; give plate_modes instead");
  if (a.torsion_modes != 0 || a.gj_nm2 != 0.0 || a.polar_inertia_kgm != 0.0)
    fail(p + ".torsion_modes",
         "only a beam has torsion modes (torsion_modes, gj_nm2, "
         "polar_inertia_kgm)");
  for (size_t i = 0; i < a.plate_modes.size(); ++i) {
    const PlateMode& m = a.plate_modes[i];
    if (m.j < 1 || m.j > kMaxModeIndex)
      fail(p + ".plate_modes", "unknown mode: cantilever index " + std::to_string(m.j) +
                                   " (allowed 1.." + std::to_string(kMaxModeIndex) + ")");
    if (m.k < 0 || m.k > kMaxModeIndex)
      fail(p + ".plate_modes", "unknown mode: free-free index " + std::to_string(m.k) +
                                   " (allowed 0.." + std::to_string(kMaxModeIndex) + ")");
    for (size_t e = 0; e < i; ++e)
      if (a.plate_modes[e].j == m.j && a.plate_modes[e].k == m.k)
        fail(p + ".plate_modes", "[" + std::to_string(m.j) + ", " + std::to_string(m.k) +
                                     "] is listed twice (each mode once)");
  }
  if (!a.plate_modes.empty()) requirePositive(p + ".d_nm", a.d_nm, "N m");
}

std::vector<ModeSpec> PlateKindBase::modes(const Appendage& a) const {
  std::vector<ModeSpec> specs;
  for (const PlateMode& m : a.plate_modes) specs.push_back({0, m.j, m.k});
  return specs;
}

/// Points at (xi, y) on the planform, y across [-half(xi), half(xi)].
DeployedMaterial PlateKindBase::deployed(const Appendage& a,
                                         const std::vector<ModeSpec>& specs) const {
  const bool rigid_across = rigidAcross(specs);
  const double d_max = 0.5 * a.width_m;
  const double two_d = 2.0 * d_max;
  const modes::QuadratureRule across = acrossRule(a, specs);
  const double area_norm = areaFraction();
  DeployedMaterial d;
  for (const auto& [xi, w_xi] : alongNodes(alongRule(a, specs))) {
    const double half = d_max * halfWidthFraction(xi);
    for (size_t e = 0; e < across.nodes.size(); ++e) {
      MaterialPoint p;
      p.xi = xi;
      p.y_m = half * (2.0 * across.nodes[e] - 1.0);
      p.eta = (p.y_m + d_max) / two_d;
      p.mass_frac = w_xi * across.weights[e] * halfWidthFraction(xi) / area_norm;
      p.w_xi = w_xi;
      p.dy_m = 2.0 * half * across.weights[e];
      // Uniform across [-half, half]: second moment half^2 / 3 per unit mass.
      if (rigid_across) d.width_moment_m2 += p.mass_frac * half * half / 3.0;
      d.points.push_back(p);
    }
  }
  return d;
}

/// The stowed mass spread uniformly along the attached edge (a point where the edge has
/// no width, as the diamond's corner).
StowedMaterial PlateKindBase::stowed(const Appendage& a, const std::vector<ModeSpec>& specs) const {
  const double edge_half = 0.5 * a.width_m * halfWidthFraction(0.0);
  if (rigidAcross(specs)) return StowedMaterial{{0.0}, {1.0}, edge_half * edge_half / 3.0};
  if (!(edge_half > 0.0)) return StowedMaterial{{0.0}, {1.0}, 0.0};
  const modes::QuadratureRule across = acrossRule(a, specs);
  StowedMaterial s;
  for (size_t e = 0; e < across.nodes.size(); ++e) {
    s.y_m.push_back(edge_half * (2.0 * across.nodes[e] - 1.0));
    s.frac.push_back(across.weights[e]);
  }
  return s;
}

modes::PlateShapeValue PlateKindBase::shape(const ModeSpec& m, double xi, double eta) const {
  return modes::plate(m.j, m.k, xi, eta);
}

/// D int [w_zz^2 + w_yy^2 + 2 nu w_zz w_yy + 2 (1 - nu) w_zy^2] dA with w_zz = w_xixi / l^2,
/// w_yy = w_etaeta / (2d)^2, w_zy = w_xieta / (l 2d) and dA = l dxi dy, by powers of l.
void PlateKindBase::addStrainEnergy(const Appendage& a, const std::vector<ModeSpec>& specs,
                                    const MaterialPoint& p,
                                    const std::vector<modes::PlateShapeValue>& sv,
                                    AppendageTables& t) const {
  const int n_modes = static_cast<int>(specs.size());
  const double two_d = 2.0 * (0.5 * a.width_m);
  const double w = p.w_xi * p.dy_m * a.d_nm;
  const double nu = a.poisson;
  for (int m = 0; m < n_modes; ++m)
    for (int n = 0; n < n_modes; ++n) {
      const auto& A = sv[m];
      const auto& B = sv[n];
      t.K_l3(m, n) += w * A.w_xixi * B.w_xixi;
      t.K_l1(m, n) += w *
                      (nu * (A.w_xixi * B.w_etaeta + A.w_etaeta * B.w_xixi) +
                       2.0 * (1.0 - nu) * A.w_xieta * B.w_xieta) /
                      (two_d * two_d);
      t.K_lm1(m, n) += w * A.w_etaeta * B.w_etaeta / std::pow(two_d, 4);
    }
}

}  // namespace dsdsa::model
