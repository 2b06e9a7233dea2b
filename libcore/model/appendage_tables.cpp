#include "model/appendage_tables.hpp"

#include <algorithm>
#include <cmath>

#include "modes/mode_shapes.hpp"
#include "modes/quadrature.hpp"

namespace dsdsa::model {
namespace {

struct ModeSpec {
  int axis;  // 0: x_i, 1: y_i
  int j;     // cantilever index along the length
  int k;     // free-free index across the width (-1: beam)
};

std::vector<ModeSpec> modeSpecs(const Appendage& a) {
  std::vector<ModeSpec> specs;
  if (a.kind == AppendageKind::Beam) {
    for (int j = 1; j <= a.modes_x; ++j) specs.push_back({0, j, -1});
    for (int j = 1; j <= a.modes_y; ++j) specs.push_back({1, j, -1});
  } else {
    for (const PlateMode& m : a.plate_modes) specs.push_back({0, m.j, m.k});
  }
  return specs;
}

/// Half width of the planform at xi, as a fraction of the widest half width.
double halfWidthFraction(Planform p, double xi) {
  return p == Planform::Diamond ? 1.0 - std::abs(2.0 * xi - 1.0) : 1.0;
}

}  // namespace

AppendageTables buildAppendageTables(const Appendage& a) {
  AppendageTables t;
  const std::vector<ModeSpec> specs = modeSpecs(a);
  const int n_modes = static_cast<int>(specs.size());
  int max_j = 1;
  for (const ModeSpec& s : specs) max_j = std::max(max_j, s.j);
  const bool plate = a.kind == AppendageKind::Plate;
  bool rigid_across = plate;
  for (const ModeSpec& s : specs) rigid_across = rigid_across && s.k == 0;
  const double d_max = plate ? 0.5 * a.width_m : 0.0;
  const modes::QuadratureRule along = modes::gaussLegendre(modes::quadratureOrderFor(max_j));
  // Across the width the integrands are polynomials in y of degree 2 (mass, y, y^2) for
  // the uniform shape (k = 0) and degree 4 with the linear one (k = 1): 2 and 3 Gauss
  // points are exact. Elastic free-free shapes (k >= 2) need the full order.
  int across_order = 1;
  if (plate) {
    int k_max = 0;
    for (const ModeSpec& s : specs) k_max = std::max(k_max, s.k);
    across_order = k_max == 0 ? 2 : (k_max == 1 ? 3 : modes::quadratureOrderFor(k_max));
  }
  const modes::QuadratureRule across = plate && !rigid_across ? modes::gaussLegendre(across_order)
                                                              : modes::QuadratureRule{{0.5}, {1.0}};

  // The diamond has a kink at mid-length: integrate each half with its own rule.
  std::vector<std::pair<double, double>> xi_nodes;  // (xi, weight)
  if (plate && a.planform == Planform::Diamond) {
    for (int half = 0; half < 2; ++half)
      for (size_t i = 0; i < along.nodes.size(); ++i)
        xi_nodes.push_back({0.5 * (half + along.nodes[i]), 0.5 * along.weights[i]});
  } else {
    for (size_t i = 0; i < along.nodes.size(); ++i)
      xi_nodes.push_back({along.nodes[i], along.weights[i]});
  }
  // Area (mass) normalisation: int_0^1 halfWidthFraction.
  const double area_norm = plate && a.planform == Planform::Diamond ? 0.5 : 1.0;

  for (const ModeSpec& s : specs) {
    t.mode_axis.push_back(s.axis);
    std::string name(1, s.axis == 0 ? 'x' : 'y');
    name += std::to_string(s.j);
    if (s.k > 0) {
      name += 'w';
      name += std::to_string(s.k);
    }
    t.mode_names.push_back(name);
  }

  const int n_points = static_cast<int>(xi_nodes.size() * across.nodes.size());
  t.shape.setZero(n_points, n_modes);
  t.shape_xi.setZero(n_points, n_modes);
  t.K_l3.setZero(n_modes, n_modes);
  t.K_l1.setZero(n_modes, n_modes);
  t.K_lm1.setZero(n_modes, n_modes);
  const double two_d = 2.0 * d_max;

  int p = 0;
  for (const auto& [xi, w_xi] : xi_nodes) {
    const double half = d_max * halfWidthFraction(a.planform, xi);
    for (size_t e = 0; e < across.nodes.size(); ++e, ++p) {
      const double y = plate ? half * (2.0 * across.nodes[e] - 1.0) : 0.0;
      const double eta = plate ? (y + d_max) / two_d : 0.0;  // mode coordinate across the width
      t.xi.push_back(xi);
      t.y_m.push_back(y);
      t.mass_frac.push_back(w_xi * across.weights[e] * halfWidthFraction(a.planform, xi) /
                            area_norm);
      // Uniform across [-half, half]: second moment half^2 / 3 per unit mass.
      if (rigid_across) t.width_moment_deployed_m2 += t.mass_frac.back() * half * half / 3.0;
      // Shapes and second derivatives at this point.
      std::vector<modes::PlateShapeValue> sv(n_modes);
      for (int m = 0; m < n_modes; ++m) {
        const ModeSpec& s = specs[m];
        if (s.k < 0) {
          const modes::ShapeValue c = modes::cantilever(s.j, xi);
          sv[m] = {c.f, c.d1, 0.0, c.d2, 0.0, 0.0};
        } else {
          sv[m] = modes::plate(s.j, s.k, xi, eta);
        }
        t.shape(p, m) = sv[m].w;
        t.shape_xi(p, m) = sv[m].w_xi;
      }
      // Strain energy (docs/model.md section 2), collected by powers of l. dA = l dxi dy.
      if (!plate) {
        for (int m = 0; m < n_modes; ++m)
          for (int n = 0; n < n_modes; ++n) {
            if (specs[m].axis != specs[n].axis) continue;
            const double ei = specs[m].axis == 0 ? a.ei_x_nm2 : a.ei_y_nm2;
            t.K_l3(m, n) += ei * w_xi * sv[m].w_xixi * sv[n].w_xixi;
          }
      } else {
        const double dy = 2.0 * half * across.weights[e];  // width element [m]
        const double w = w_xi * dy * a.d_nm;
        const double nu = a.poisson;
        for (int m = 0; m < n_modes; ++m)
          for (int n = 0; n < n_modes; ++n) {
            const auto& A = sv[m];
            const auto& B = sv[n];
            // w_zz = w_xixi / l^2, w_yy = w_etaeta / (2d)^2, w_zy = w_xieta / (l 2d).
            t.K_l3(m, n) += w * A.w_xixi * B.w_xixi;
            t.K_l1(m, n) += w *
                            (nu * (A.w_xixi * B.w_etaeta + A.w_etaeta * B.w_xixi) +
                             2.0 * (1.0 - nu) * A.w_xieta * B.w_xieta) /
                            (two_d * two_d);
            t.K_lm1(m, n) += w * A.w_etaeta * B.w_etaeta / std::pow(two_d, 4);
          }
      }
    }
  }

  // Stowed mass: a point at the hinge, or spread along the attached edge of a plate.
  const double edge_half = d_max * halfWidthFraction(a.planform, 0.0);
  if (rigid_across) {
    t.stowed_y_m.push_back(0.0);
    t.stowed_frac.push_back(1.0);
    t.width_moment_stowed_m2 = edge_half * edge_half / 3.0;
  } else if (plate && edge_half > 0.0) {
    for (size_t e = 0; e < across.nodes.size(); ++e) {
      t.stowed_y_m.push_back(edge_half * (2.0 * across.nodes[e] - 1.0));
      t.stowed_frac.push_back(across.weights[e]);
    }
  } else {
    t.stowed_y_m.push_back(0.0);
    t.stowed_frac.push_back(1.0);
  }

  t.tip_shape.setZero(n_modes);
  for (int m = 0; m < n_modes; ++m) {
    const ModeSpec& s = specs[m];
    t.tip_shape(m) = s.k < 0 ? modes::cantilever(s.j, 1.0).f : modes::plate(s.j, s.k, 1.0, 0.5).w;
  }

  // Moments of the material (AppendageTables::gram).
  Eigen::MatrixXd basis(n_points, 3 + 2 * n_modes);
  for (int q = 0; q < n_points; ++q) {
    basis(q, kBasisOne) = 1.0;
    basis(q, kBasisXi) = t.xi[q];
    basis(q, kBasisY) = t.y_m[q];
    for (int m = 0; m < n_modes; ++m) {
      basis(q, basisShape(m)) = t.shape(q, m);
      basis(q, basisStretch(n_modes, m)) = t.shape_xi(q, m) * (1.0 - t.xi[q]);
    }
  }
  const Eigen::Map<const Eigen::VectorXd> w(t.mass_frac.data(), n_points);
  t.gram = basis.transpose() * w.asDiagonal() * basis;
  for (size_t s = 0; s < t.stowed_y_m.size(); ++s) {
    t.stowed_y_mean_m += t.stowed_frac[s] * t.stowed_y_m[s];
    t.stowed_y2_mean_m2 += t.stowed_frac[s] * t.stowed_y_m[s] * t.stowed_y_m[s];
  }
  return t;
}

}  // namespace dsdsa::model
