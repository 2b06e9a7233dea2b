#include "dynamics/section_tilt.hpp"

#include <cmath>

namespace dsdsa::dynamics {

void addTiltedSectionMass(const model::AppendageTables& tab, double ip_l, double length,
                          int modal_offset, int torsion_offset, const std::vector<int>& cols,
                          int frame_cols, const double* B_omega, const double* q,
                          Eigen::MatrixXd& M) {
  const modes::TorsionTables& tt = tab.torsion;
  const int nm = static_cast<int>(tab.mode_axis.size());
  const int k = frame_cols + nm + tt.count;
  // Scratch that keeps its capacity: the right-hand side allocates nothing after its first call.
  thread_local Eigen::MatrixXd G, block;
  thread_local Eigen::VectorXd Gt;
  G.resize(3, k);
  block.setZero(k, k);
  Gt.resize(k);
  G.setZero();
  for (int j = 0; j < frame_cols; ++j)
    for (int c = 0; c < 3; ++c) G(c, j) = B_omega[c + 3 * j];
  const double inv_l = 1.0 / length;
  for (size_t p = 0; p < tab.xi.size(); ++p) {
    const int row = static_cast<int>(p);
    double s[2] = {0.0, 0.0};
    for (int m = 0; m < nm; ++m) s[tab.mode_axis[m]] += tab.shape_xi(row, m) * q[modal_offset + m];
    s[0] *= inv_l;
    s[1] *= inv_l;
    const double inv_n = 1.0 / std::sqrt(1.0 + s[0] * s[0] + s[1] * s[1]);
    const double inv_n2 = inv_n * inv_n, an = inv_n2 / (1.0 + inv_n) * inv_n;
    const Eigen::Vector3d t(s[0] * inv_n, s[1] * inv_n, inv_n);
    // d w_tilt / d s_x' and d s_y' (section_tilt.hpp: w_tilt = inv_n2 g - an g_z (s_x, s_y, 1)).
    const Eigen::Vector3d d_sx(an * s[1] * s[0], inv_n2 + an * s[1] * s[1], (an - inv_n2) * s[1]);
    const Eigen::Vector3d d_sy(-inv_n2 - an * s[0] * s[0], -an * s[0] * s[1], (inv_n2 - an) * s[0]);
    for (int m = 0; m < nm; ++m)
      G.col(frame_cols + m) =
          (tab.shape_xi(row, m) * inv_l) * (tab.mode_axis[m] == 0 ? d_sx : d_sy);
    for (int j = 0; j < tt.count; ++j) G.col(frame_cols + nm + j) = tt.shape(row, j) * t;
    Gt.noalias() = G.transpose() * t;
    const double c = 0.5 * ip_l * tt.weight[p];
    block.noalias() += c * (G.transpose() * G);
    block.noalias() += c * (Gt * Gt.transpose());
  }
  const auto global = [&](int l) {
    return l < frame_cols + nm ? cols[static_cast<size_t>(l)]
                               : torsion_offset + (l - frame_cols - nm);
  };
  for (int j = 0; j < k; ++j)
    for (int l = 0; l < k; ++l) M(global(l), global(j)) += block(l, j);
}

}  // namespace dsdsa::dynamics
