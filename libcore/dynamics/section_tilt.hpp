#pragma once
// The tilt of a beam's cross-sections with the bending slope (docs/model.md section 2.5).
// At deployed point xi the slopes of the deflection along z = l xi are
//   s_x = (1/l) sum_m phi_m,xi u_m (modes along x_i),  s_y likewise (modes along y_i),
// and their material rates (the point keeps its distance from the tip, xi' = (1 - xi) l'/l)
//   s' = (1/l) sum_m [phi_m,xi u_m' + (phi_m,xixi (1 - xi) - phi_m,xi) (l'/l) u_m].
// The section's normal is the unit tangent of the deformed beam, t = (s_x, s_y, 1) / n with
// n = |(s_x, s_y, 1)|, and the section is turned from the appendage axes by the smallest
// rotation that takes z_i to t (about z_i x t, by the angle between them),
//   R u = c u + k x u + k (k . u) / (1 + c),   k = z_i x t, c = t_z,
// then by the twist tau about t. The angular velocity of that rotation relative to the
// appendage frame is exactly (t x t' for the part normal to t; the part along t keeps the
// rotation the smallest one)
//   w_tilt = t x t' - (z_i . (t x t')) / (1 + c) t
//          = (1/n^2) [g - g_z / (1 + 1/n) t],   g = (s_x, s_y, 1) x (s_x', s_y', 0),
// and w_tilt . t = -(1/n^2) g_z / (1 + 1/n). The section's angular velocity is
// Omega + w_tilt + tau' t (appendage components). Nothing is expanded: the sections are rigid
// discs whatever the slope.
#include <Eigen/Dense>
#include <vector>

#include "dynamics/scalar.hpp"
#include "dynamics/tape.hpp"
#include "dynamics/vec3.hpp"
#include "model/appendage_tables.hpp"

namespace dsdsa::dynamics {

/// One section's tilt (appendage components).
template <class S>
struct SectionTilt {
  V3<S> t;       ///< the unit tangent: the section's normal
  V3<S> w_tilt;  ///< angular velocity of the tilt relative to the appendage frame / theta_dot
  S w_axial;     ///< w_tilt . t
};

/// The slopes (s_x, s_y) and their material rates at deployed point p (see the top of this
/// file); inv_l = 1 / l, stretch = l'/l, `deploying` false when l' is exactly zero.
template <class S>
void slopesAt(const model::AppendageTables& tab, size_t p, const std::vector<S>& q,
              const std::vector<S>& qd, int off, const ThetaScalar<S>& inv_l,
              const ThetaScalar<S>& stretch, bool deploying, S slope[2], S slope_rate[2]) {
  S sum[2] = {S(0.0), S(0.0)}, rate[2] = {S(0.0), S(0.0)};
  const int row = static_cast<int>(p);
  const int nm = static_cast<int>(tab.mode_axis.size());
  for (int m = 0; m < nm; ++m) {
    const int ax = tab.mode_axis[static_cast<size_t>(m)];
    const double f = tab.shape_xi(row, m);
    const S& u = q[static_cast<size_t>(off + m)];
    sum[ax] += f * u;
    rate[ax] += f * qd[static_cast<size_t>(off + m)];
    if (deploying) rate[ax] += tab.slope_stretch(row, m) * thetaTimes<S>(stretch, u);
  }
  for (int ax = 0; ax < 2; ++ax) {
    slope[ax] = thetaTimes<S>(inv_l, sum[ax]);
    slope_rate[ax] = thetaTimes<S>(inv_l, rate[ax]);
  }
}

/// slopesAt for the tape scalar (tape.hpp): each slope and rate one recorded operation.
inline void slopesAt(const model::AppendageTables& tab, size_t p, const std::vector<TapeScalar>& q,
                     const std::vector<TapeScalar>& qd, int off, const Dual<double>& inv_l,
                     const Dual<double>& stretch, bool deploying, TapeScalar slope[2],
                     TapeScalar slope_rate[2]) {
  const int row = static_cast<int>(p);
  const int nm = static_cast<int>(tab.mode_axis.size());
  const Dual<double> stretch_l = stretch * inv_l;
  // One sum at a time: a TapeSum's edges are the tape's last ones until its result().
  for (int ax = 0; ax < 2; ++ax) {
    TapeSum sum;
    for (int m = 0; m < nm; ++m)
      if (tab.mode_axis[static_cast<size_t>(m)] == ax)
        sum.addScaled(q[static_cast<size_t>(off + m)], tab.shape_xi(row, m) * inv_l);
    slope[ax] = sum.result();
    TapeSum rate;
    for (int m = 0; m < nm; ++m) {
      if (tab.mode_axis[static_cast<size_t>(m)] != ax) continue;
      rate.addScaled(qd[static_cast<size_t>(off + m)], tab.shape_xi(row, m) * inv_l);
      if (deploying)
        rate.addScaled(q[static_cast<size_t>(off + m)], tab.slope_stretch(row, m) * stretch_l);
    }
    slope_rate[ax] = rate.result();
  }
}

/// The tilt at deployed point p (see the top of this file).
template <class S>
SectionTilt<S> sectionTiltAt(const model::AppendageTables& tab, size_t p, const std::vector<S>& q,
                             const std::vector<S>& qd, int off, const ThetaScalar<S>& inv_l,
                             const ThetaScalar<S>& stretch, bool deploying) {
  using std::sqrt;
  S s[2], sd[2];
  slopesAt(tab, p, q, qd, off, inv_l, stretch, deploying, s, sd);
  const S inv_n = 1.0 / sqrt(1.0 + s[0] * s[0] + s[1] * s[1]);
  const S inv_n2 = inv_n * inv_n;
  SectionTilt<S> out;
  out.t = V3<S>{s[0] * inv_n, s[1] * inv_n, inv_n};
  const S gz = s[0] * sd[1] - s[1] * sd[0];
  const S a = inv_n2 / (1.0 + inv_n);  // w_tilt = inv_n2 g - a g_z inv_n (s_x, s_y, 1)
  const S b = a * gz;
  const S bn = b * inv_n;
  out.w_tilt = V3<S>{-inv_n2 * sd[1] - bn * s[0], inv_n2 * sd[0] - bn * s[1], inv_n2 * gz - bn};
  out.w_axial = -b;
  return out;
}

/// R u for a vector u in the section's plane before the tilt (u_z = 0): the smallest rotation
/// that takes z_i to t (see the top of this file).
template <class S>
V3<S> tiltVector(const V3<S>& t, const S& ux, const S& uy) {
  const S tu = t.x * ux + t.y * uy;  // t . u; k x u = -(t . u) z_i
  const S ku = t.x * uy - t.y * ux;  // k . u with k = (-t_y, t_x, 0)
  const S f = ku / (1.0 + t.z);      // k (k . u) / (1 + c)
  return V3<S>{t.z * ux - f * t.y, t.z * uy + f * t.x, -tu};
}

/// The assembled mass matrix' part of the tilted sections (mass_matrix.hpp's addSections):
/// the section's angular velocity W = Omega + w_tilt + tau' t is linear in q' with the
/// Jacobian G_p (3 x columns) at each deployed point, and the Hessian in q' of
/// 1/2 I_p l sum_p w_p (|W|^2 + (W . t)^2) / 2 is I_p l / 2 sum_p w_p (G_p^T G_p + G_p^T t t^T
/// G_p). Columns: `cols` (the frame columns 0 .. frame_cols - 1, whose Omega Jacobian is
/// `B_omega`, 3 x frame_cols column-major, then the appendage's bending modes), then the
/// twists from `torsion_offset`. `q` the state's coordinates, `length` l [m].
void addTiltedSectionMass(const model::AppendageTables& tab, double ip_l, double length,
                          int modal_offset, int torsion_offset, const std::vector<int>& cols,
                          int frame_cols, const double* B_omega, const double* q,
                          Eigen::MatrixXd& M);

}  // namespace dsdsa::dynamics
