#pragma once
// The mass matrix M = d2L/dq'2 of the assembled route (equations.cpp) from the appendage
// moments (assembled.hpp), in double precision (docs/model.md section 3). The inertial
// velocity of a deployed point, C (v0 + Omega x r + r'), is linear in q' with Jacobian
// C (A + B x r + R_p): A = d v0/dq', B = d Omega/dq', R_p the Jacobian of the rate
// coefficients. These Jacobians are written out here (they are simple: the Bryant rates are
// linear in the angle rates, the modal rates are the q' themselves), so that M needs no
// derivatives of the AD scalar. sum_p m_p G_p^T G_p is a bilinear form in (A, B, R) with the
// values of the moments, and sum_p m_p G_p = C (m A - [S1]x B + P1'). Each appendage touches
// only its own columns (the body's three angles, its free slews, its modes): its block is
// computed on those and added in, so the cost grows with the appendages, not with n^2 each.
// kinematics.hpp's point route (equations_pointwise.cpp) is the reference it must agree with.
#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "dynamics/assembled.hpp"

namespace dsdsa::dynamics {

/// d bryantRate / d(a', b', c') at roll-like angle b and pitch-like angle c (vec3.hpp):
/// bryantRate is linear in the rates with this matrix.
inline Eigen::Matrix3d bryantRateJacobian(double b, double c) {
  const double cb = std::cos(b), sb = std::sin(b), cc = std::cos(c), sc = std::sin(c);
  Eigen::Matrix3d J;
  J << cb * cc, sc, 0.0, -cb * sc, cc, 0.0, sb, 0.0, 1.0;
  return J;
}

/// The material part of M (sum over the material of m G^T G, G = d w / dq') and sum m G,
/// from the moments of each appendage (`operator()` is assembleSystem's visitor), and the
/// body's angular-velocity Jacobian d omega / dq' (columns 0..2) for the J0 terms. Every
/// buffer is a member that keeps its capacity: no allocation at a repeated size.
struct MassMatrixFromMoments {
  int n = 0;
  Eigen::MatrixXd M, Gsum;        ///< n x n and 3 x n
  Eigen::Matrix3d body_rate_jac;  ///< d omega / d(yaw', roll', pitch'), body components
  const double* q = nullptr;      ///< the state's coordinates (the shortening's rate terms)

  /// Zero sums for the state's spacecraft (`q` must outlive the assembly).
  void reset(const model::Spacecraft& sc, const Eigen::VectorXd& q_values) {
    n = sc.dof();
    q = q_values.data();
    M.setZero(n, n);
    Gsum.setZero(3, n);
    // omega = As bryantRate(roll, pitch, yaw', roll', pitch') + A e_Z (kinematics.hpp).
    body_rate_jac = sc.body().reference_orientation * bryantRateJacobian(q[1], q[2]);
  }

  template <class S>
  void operator()(const AppendageMoments<S>& am) {
    setColumns(am);
    setFrameJacobians(am);
    setRateJacobian(am);
    addBlock(am);
    addSections(am.section);
  }

 private:
  /// One nonzero of the rate coefficients' Jacobian: d coeff(basis) / d q'(local column).
  struct RateEntry {
    int basis, col;
    double value;
  };
  std::vector<int> cols_;  ///< local column -> index in q: 0..2, the free slews, the modes
  int frame_cols_ = 0;     ///< local columns 0 .. frame_cols_ - 1 move the frame (A, B)
  std::vector<double> A_, B_, P1_, X_, mA_;  ///< 3 x k, column-major (c + 3 j)
  std::vector<double> K_;                    ///< k x k
  std::vector<RateEntry> R_[3];
  std::vector<int> slew_axis_;  ///< per free slew column: the slew axis 0..2
  Eigen::Matrix3d C_;           ///< appendage -> body components
  double S1_[3] = {0.0, 0.0, 0.0};

  double& at(std::vector<double>& m, int c, int j) { return m[static_cast<size_t>(c + 3 * j)]; }

  template <class S>
  void setColumns(const AppendageMoments<S>& am) {
    const model::AppendageCoordinates& coords = *am.coords;
    cols_.assign({0, 1, 2});
    slew_axis_.clear();
    for (int k = 0; k < 3; ++k)
      if (coords.slew_index[k] >= 0) {
        cols_.push_back(coords.slew_index[k]);
        slew_axis_.push_back(k);
      }
    frame_cols_ = static_cast<int>(cols_.size());
    for (int m = 0; m < coords.modal_count; ++m) cols_.push_back(coords.modal_offset + m);
    const size_t k = cols_.size();
    for (std::vector<double>* v : {&A_, &B_, &P1_, &X_, &mA_}) v->assign(3 * k, 0.0);
    K_.assign(k * k, 0.0);
  }

  /// A = C^T (d omega/dq' x h) and B = C^T d omega/dq' + d w_rel/dq' on the frame columns:
  /// v0 = C^T (omega x h), Omega = C^T omega + w_rel (assembled.hpp), w_rel the Bryant rate
  /// of the slews, linear in the free slews' rates.
  template <class S>
  void setFrameJacobians(const AppendageMoments<S>& am) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) C_(r, c) = scalarValue(am.frame.C(r, c));
    const Eigen::Vector3d h = am.hinge_body_m;
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d w = body_rate_jac.col(j);
      const Eigen::Vector3d a = C_.transpose() * w.cross(h);
      const Eigen::Vector3d b = C_.transpose() * w;
      for (int c = 0; c < 3; ++c) {
        at(A_, c, j) = a[c];
        at(B_, c, j) = b[c];
      }
    }
    if (slew_axis_.empty()) return;
    const Eigen::Matrix3d J = bryantRateJacobian(scalarValue(am.frame.motion.alpha[1]),
                                                 scalarValue(am.frame.motion.alpha[2]));
    for (size_t s = 0; s < slew_axis_.size(); ++s)
      for (int c = 0; c < 3; ++c) at(B_, c, 3 + static_cast<int>(s)) = J(c, slew_axis_[s]);
  }

  /// d/dq' of the rate coefficients (assembled.hpp's appendageMoments): 1 for each mode's
  /// own rate; the shortening's -c/(2 l) (u_a' u_b + u_a u_b') gives -c/(2 l) u_b and
  /// -c/(2 l) u_a. Nothing else in the rates depends on q'.
  template <class S>
  void setRateJacobian(const AppendageMoments<S>& am) {
    const model::AppendageTables& tab = *am.tables;
    const model::AppendageCoordinates& coords = *am.coords;
    const int nm = coords.modal_count, off = coords.modal_offset;
    for (std::vector<RateEntry>& r : R_) r.clear();
    for (int m = 0; m < nm; ++m)
      R_[tab.mode_axis[m]].push_back({model::basisShape(m), frame_cols_ + m, 1.0});
    const double inv_2l = 0.5 / scalarValue(am.frame.motion.length);
    for (size_t k = 0; k < tab.shortening_pairs.size(); ++k) {
      const auto [a, b] = tab.shortening_pairs[k];
      const double c = a == b ? 1.0 : 2.0;
      const int basis = model::basisShortening(nm, static_cast<int>(k));
      R_[2].push_back({basis, frame_cols_ + a, -c * inv_2l * q[off + b]});
      R_[2].push_back({basis, frame_cols_ + b, -c * inv_2l * q[off + a]});
    }
  }

  /// (gram times the position coefficients of component c) at one basis function.
  template <class S>
  static double gramTimesPosition(const AppendageMoments<S>& am, int c, int basis) {
    const Eigen::MatrixXd& G = *am.gram;
    double sum = 0.0;
    for (const BasisTerm<S>& t : am.r[c]) sum += G(basis, t.basis) * scalarValue(t.coeff);
    return sum;
  }

  template <class S>
  void addBlock(const AppendageMoments<S>& am);

  /// The sections' rotary inertia and twist (section_rotation.hpp, docs/model.md section 2.5).
  /// Tilted with the bending slope: section_tilt.cpp's addTiltedSectionMass. Without bending
  /// modes, the Hessian in q' of 1/2 I_p l int [(Omega_z + tau')^2 + (Omega_x^2 + Omega_y^2) / 2]:
  /// I_p l (B_x^T B_x + B_y^T B_y) / 2 + I_p l B_z^T B_z on the frame columns (B vanishes on
  /// the modal ones), I_p l mean(phi_t) B_z between a twist and them, I_p l gram on the twists.
  void addSections(const SectionRotationMass& s) {
    if (s.ip_l == 0.0) return;
    if (s.tilt_tables != nullptr) {  // sections tilted with the slope (section_tilt.hpp)
      addTiltedSectionMass(*s.tilt_tables, s.ip_l, s.length_m, s.modal_offset, s.offset, cols_,
                           frame_cols_, B_.data(), q, M);
      return;
    }
    for (int j = 0; j < frame_cols_; ++j)
      for (int l = 0; l < frame_cols_; ++l)
        M(cols_[static_cast<size_t>(l)], cols_[static_cast<size_t>(j)]) +=
            0.5 * s.ip_l * (at(B_, 0, l) * at(B_, 0, j) + at(B_, 1, l) * at(B_, 1, j)) +
            s.ip_l * (at(B_, 2, l) * at(B_, 2, j));
    const modes::TorsionTables& tt = *s.tables;
    for (int t = 0; t < tt.count; ++t) {
      const double mean = s.ip_l * tt.mean(t);
      for (int j = 0; j < frame_cols_; ++j) {
        const double v = mean * at(B_, 2, j);
        M(s.offset + t, cols_[static_cast<size_t>(j)]) += v;
        M(cols_[static_cast<size_t>(j)], s.offset + t) += v;
      }
      for (int u = 0; u < tt.count; ++u) M(s.offset + t, s.offset + u) += s.ip_l * tt.gram(t, u);
    }
  }
};

/// The block of one appendage: with W = P1 - [S1]x B,
///   m A^T A + A^T W + W^T A + B^T (tr S2 - S2) B + B^T X + X^T B + K,
/// P1 = m_d gram(0, .) R, X = m_d (Gr_c1^T R_c2 - Gr_c2^T R_c1), K = m_d sum_c R_c^T gram R_c
/// (Gr_c = gram times the position coefficients of component c)
/// (the moments of assembled.hpp differentiated twice in q').
template <class S>
void MassMatrixFromMoments::addBlock(const AppendageMoments<S>& am) {
  const Eigen::MatrixXd& G = *am.gram;
  const int k = static_cast<int>(cols_.size());
  const double md = scalarValue(am.deployed_mass), m = am.mass_kg;
  for (int c = 0; c < 3; ++c) S1_[c] = scalarValue(am.S1[c]);
  Eigen::Matrix3d S2;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) S2(r, c) = scalarValue(am.S2(r, c));
  const Eigen::Matrix3d rot = S2.trace() * Eigen::Matrix3d::Identity() - S2;
  for (int c = 0; c < 3; ++c) {
    const int c1 = (c + 1) % 3, c2 = (c + 2) % 3;
    for (const RateEntry& t : R_[c]) {
      at(P1_, c, t.col) += md * G(model::kBasisOne, t.basis) * t.value;
      at(X_, c2, t.col) -= md * gramTimesPosition(am, c1, t.basis) * t.value;
      at(X_, c1, t.col) += md * gramTimesPosition(am, c2, t.basis) * t.value;
      for (const RateEntry& u : R_[c])
        K_[static_cast<size_t>(t.col + k * u.col)] += md * t.value * G(t.basis, u.basis) * u.value;
    }
  }
  // W = P1 - S1 x B (in mA_ for now), then the block, then mA_ = m A + W for sum m G.
  for (int j = 0; j < k; ++j) {
    const double b0 = at(B_, 0, j), b1 = at(B_, 1, j), b2 = at(B_, 2, j);
    at(mA_, 0, j) = at(P1_, 0, j) - (S1_[1] * b2 - S1_[2] * b1);
    at(mA_, 1, j) = at(P1_, 1, j) - (S1_[2] * b0 - S1_[0] * b2);
    at(mA_, 2, j) = at(P1_, 2, j) - (S1_[0] * b1 - S1_[1] * b0);
  }
  // Per frame column j: P_j = m A_j + W_j and Q_j = X_j + (tr S2 - S2) B_j, so that the
  // frame x frame entry is A_l.P_j + W_l.A_j + B_l.Q_j + X_l.B_j.
  double P[3 * 6], Q[3 * 6];
  for (int j = 0; j < frame_cols_; ++j)
    for (int c = 0; c < 3; ++c) {
      P[c + 3 * j] = m * at(A_, c, j) + at(mA_, c, j);
      Q[c + 3 * j] = at(X_, c, j) + (rot(c, 0) * at(B_, 0, j) + rot(c, 1) * at(B_, 1, j) +
                                     rot(c, 2) * at(B_, 2, j));
    }
  // A and B vanish on the modal columns (l, j >= frame_cols_): there only K is left, and
  // between a frame column l and a modal one j only A_l^T W_j + B_l^T X_j (the terms with
  // the modal column's A and B are exact zeros, left out).
  for (int j = 0; j < k; ++j) {
    const int gj = cols_[static_cast<size_t>(j)];
    for (int l = 0; l <= j; ++l) {
      double sum = K_[static_cast<size_t>(l + k * j)];
      if (l >= frame_cols_) {
        M(cols_[static_cast<size_t>(l)], gj) += sum;
        if (l != j) M(gj, cols_[static_cast<size_t>(l)]) += sum;
        continue;
      }
      if (j >= frame_cols_) {
        for (int c = 0; c < 3; ++c)
          sum += at(A_, c, l) * at(mA_, c, j) + at(B_, c, l) * at(X_, c, j);
      } else {
        for (int c = 0; c < 3; ++c)
          sum += at(A_, c, l) * P[c + 3 * j] + at(mA_, c, l) * at(A_, c, j) +
                 at(B_, c, l) * Q[c + 3 * j] + at(X_, c, l) * at(B_, c, j);
      }
      const int gl = cols_[static_cast<size_t>(l)];
      M(gl, gj) += sum;
      if (l != j) M(gj, gl) += sum;
    }
  }
  for (int j = 0; j < k; ++j) {
    const Eigen::Vector3d w(m * at(A_, 0, j) + at(mA_, 0, j), m * at(A_, 1, j) + at(mA_, 1, j),
                            m * at(A_, 2, j) + at(mA_, 2, j));
    Gsum.col(cols_[static_cast<size_t>(j)]) += C_ * w;
  }
}

}  // namespace dsdsa::dynamics
