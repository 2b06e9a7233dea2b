#include "dynamics/section_tilt.hpp"

#include <cmath>

namespace dsdsa::dynamics {

namespace {

/// The per-point sums of addTiltedSectionMass: sum P = c_sum I + sum c t t^T, and V (3 x nm),
/// U (3 x nt), MM (nm x nm), MT (nm x nt), TT (nt x nt), column-major in one buffer that keeps
/// its capacity whatever the appendage (the right-hand side allocates nothing after its first
/// call).
struct TiltedSums {
  int nm = 0, nt = 0;
  double c_sum = 0.0, ctt[3][3] = {};
  double *v = nullptr, *u = nullptr, *mm = nullptr, *mt = nullptr, *tw = nullptr;

  TiltedSums(int n_modes, int n_twists) : nm(n_modes), nt(n_twists) {
    thread_local std::vector<double> scratch;
    scratch.assign(static_cast<size_t>(3 * nm + 3 * nt + nm * nm + nm * nt + nt * nt), 0.0);
    v = scratch.data();
    u = v + 3 * nm;
    mm = u + 3 * nt;
    mt = mm + nm * nm;
    tw = mt + nm * nt;
  }
  double& V(int r, int m) const { return v[r + 3 * m]; }
  double& U(int r, int j) const { return u[r + 3 * j]; }
  double& MM(int m, int n) const { return mm[m + nm * n]; }
  double& MT(int m, int j) const { return mt[m + nm * j]; }
  double& TT(int j, int k) const { return tw[j + nt * k]; }
};

/// The sums over the deployed points (see addTiltedSectionMass).
void accumulatePoints(const model::AppendageTables& tab, double ip_l, double length,
                      int modal_offset, const double* q, TiltedSums& S) {
  const modes::TorsionTables& tt = tab.torsion;
  const int nm = S.nm, nt = S.nt;
  const int np = static_cast<int>(tab.xi.size());
  const double inv_l = 1.0 / length;
  const double* f = tab.shape_xi.data();  // points x modes, column-major
  const double* phi = tt.shape.data();    // points x twists
  const int* axis = tab.mode_axis.data();
  for (int p = 0; p < np; ++p) {
    double s[2] = {0.0, 0.0};
    for (int m = 0; m < nm; ++m) s[axis[m]] += f[p + np * m] * q[modal_offset + m];
    s[0] *= inv_l;
    s[1] *= inv_l;
    const double inv_n = 1.0 / std::sqrt(1.0 + s[0] * s[0] + s[1] * s[1]);
    const double inv_n2 = inv_n * inv_n, an = inv_n2 / (1.0 + inv_n) * inv_n;
    const double t[3] = {s[0] * inv_n, s[1] * inv_n, inv_n};
    // d w_tilt / d s_x' and d s_y' (section_tilt.hpp: w_tilt = inv_n2 g - an g_z (s_x, s_y, 1)).
    const double d[2][3] = {{an * s[1] * s[0], inv_n2 + an * s[1] * s[1], (an - inv_n2) * s[1]},
                            {-inv_n2 - an * s[0] * s[0], -an * s[0] * s[1], (inv_n2 - an) * s[0]}};
    const double c = 0.5 * ip_l * tt.weight[static_cast<size_t>(p)];
    S.c_sum += c;
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) S.ctt[r][k] += c * t[r] * t[k];
    double dt[2], Pd[2][3], dPd[2][2];
    for (int a = 0; a < 2; ++a) dt[a] = d[a][0] * t[0] + d[a][1] * t[1] + d[a][2] * t[2];
    for (int a = 0; a < 2; ++a)
      for (int r = 0; r < 3; ++r) Pd[a][r] = c * (d[a][r] + t[r] * dt[a]);  // P d_a
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b)
        dPd[a][b] = d[a][0] * Pd[b][0] + d[a][1] * Pd[b][1] + d[a][2] * Pd[b][2];
    for (int m = 0; m < nm; ++m) {
      const int a = axis[m];
      const double gm = f[p + np * m] * inv_l;
      for (int r = 0; r < 3; ++r) S.V(r, m) += gm * Pd[a][r];
      for (int n = 0; n < nm; ++n) S.MM(m, n) += gm * f[p + np * n] * inv_l * dPd[a][axis[n]];
      for (int j = 0; j < nt; ++j) S.MT(m, j) += 2.0 * c * gm * phi[p + np * j] * dt[a];
    }
    for (int j = 0; j < nt; ++j) {
      const double cj = 2.0 * c * phi[p + np * j];
      for (int r = 0; r < 3; ++r) S.U(r, j) += cj * t[r];
      for (int k = 0; k < nt; ++k) S.TT(j, k) += cj * phi[p + np * k];
    }
  }
}

}  // namespace

/// The section's angular velocity W = Omega + w_tilt + tau' t has the Jacobian
/// G_p = [B | (phi_m,xi / l) d_a(m) | phi_j t] (frame columns, bending modes along axis a(m),
/// twists), d_a = d w_tilt / d s_a'. With P_p = c_p (I + t t^T), c_p = I_p l w_p / 2, the block
/// sum_p G_p^T P_p G_p is assembled from per-point sums of 3-vectors and numbers:
///   frame-frame B^T (sum P) B, frame-mode B^T sum (phi_m,xi / l) P d_a, frame-twist
///   B^T sum 2 c phi_j t, mode-mode sum (phi_m,xi phi_n,xi / l^2) d_a . P d_b, mode-twist
///   sum 2 c (phi_m,xi / l) phi_j d_a . t, twist-twist sum 2 c phi_i phi_j ((I + t t^T) t = 2 t).
void addTiltedSectionMass(const model::AppendageTables& tab, double ip_l, double length,
                          int modal_offset, int torsion_offset, const std::vector<int>& cols,
                          int frame_cols, const double* B_omega, const double* q,
                          Eigen::MatrixXd& M) {
  const int nm = static_cast<int>(tab.mode_axis.size());
  const int nt = tab.torsion.count;
  TiltedSums S(nm, nt);
  accumulatePoints(tab, ip_l, length, modal_offset, q, S);
  Eigen::Matrix3d P_sum;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) P_sum(r, k) = S.ctt[r][k] + (r == k ? S.c_sum : 0.0);
  const Eigen::Map<const Eigen::MatrixXd> B(B_omega, 3, frame_cols);
  const auto col = [&](int l) { return cols[static_cast<size_t>(l)]; };
  for (int j = 0; j < frame_cols; ++j) {
    const Eigen::Vector3d PBj = P_sum * B.col(j);
    for (int l = 0; l < frame_cols; ++l) M(col(l), col(j)) += B.col(l).dot(PBj);
    for (int m = 0; m < nm; ++m) {
      const double bv = B(0, j) * S.V(0, m) + B(1, j) * S.V(1, m) + B(2, j) * S.V(2, m);
      M(col(j), modal_offset + m) += bv;
      M(modal_offset + m, col(j)) += bv;
    }
    for (int k = 0; k < nt; ++k) {
      const double bu = B(0, j) * S.U(0, k) + B(1, j) * S.U(1, k) + B(2, j) * S.U(2, k);
      M(col(j), torsion_offset + k) += bu;
      M(torsion_offset + k, col(j)) += bu;
    }
  }
  for (int m = 0; m < nm; ++m) {
    for (int n = 0; n < nm; ++n) M(modal_offset + m, modal_offset + n) += S.MM(m, n);
    for (int k = 0; k < nt; ++k) {
      M(modal_offset + m, torsion_offset + k) += S.MT(m, k);
      M(torsion_offset + k, modal_offset + m) += S.MT(m, k);
    }
  }
  for (int j = 0; j < nt; ++j)
    for (int k = 0; k < nt; ++k) M(torsion_offset + j, torsion_offset + k) += S.TT(j, k);
}

}  // namespace dsdsa::dynamics
