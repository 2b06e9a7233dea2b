#pragma once
// The energy sums of energy.hpp assembled from per-appendage moments instead of point by
// point (docs/model.md section 3). In appendage components a deployed point has position
// r = [defl_x, y + defl_y, l xi] and rate r' = [defl_x', defl_y', l'], each component a
// combination of the basis of AppendageTables::gram with coefficients that depend on
// (q, q', theta) but not on the point. Its inertial velocity relative to o0 is
// C (v0 + Omega x r + r'), with v0 = C^T (omega x hinge + hinge') (hinge' = 0 but for a
// translating hinge, docs/model.md section 1.9) and Omega = C^T omega + w_rel,
// so every sum over the material needs only the moments
//   m = sum m_p, S1 = sum m_p r, S2 = sum m_p r r^T, P1 = sum m_p r', X = sum m_p r x r',
//   K = sum m_p |r'|^2,
// which are Gram forms of the coefficients. The cost no longer grows with the number of
// quadrature points. kinematics.hpp's point route is the reference it must agree with.
#include <vector>

#include "dynamics/energy.hpp"

namespace dsdsa::dynamics {

/// One term of a combination of the basis functions of AppendageTables::gram.
template <class S>
struct BasisTerm {
  int basis;
  S coeff;
};

template <class S>
using Combination = std::vector<BasisTerm<S>>;

/// sum_a sum_b x_a gram(a, b) y_b.
template <class S>
S gramForm(const Eigen::MatrixXd& gram, const Combination<S>& x, const Combination<S>& y) {
  S sum(0.0);
  for (const BasisTerm<S>& xa : x) {
    S row(0.0);
    for (const BasisTerm<S>& yb : y) row += gram(xa.basis, yb.basis) * yb.coeff;
    sum += xa.coeff * row;
  }
  return sum;
}

/// sum_a gram(0, a) x_a: the mass-weighted mean of a combination.
template <class S>
S gramMean(const Eigen::MatrixXd& gram, const Combination<S>& x) {
  S sum(0.0);
  for (const BasisTerm<S>& xa : x) sum += gram(model::kBasisOne, xa.basis) * xa.coeff;
  return sum;
}

/// The moments' forms times the deployed mass m_d (it depends on theta alone):
/// m_d gram(0, .) x, m_d x^T gram y, m_d (x1^T gram y2 - x2^T gram y1) and
/// m_d sum_c x_c^T gram x_c. The tape scalar records each as one operation (tape_ops.hpp).
template <class S>
S scaledGramMean(const ThetaScalar<S>& md, const Eigen::MatrixXd& gram, const Combination<S>& x) {
  return thetaTimes<S>(md, gramMean(gram, x));
}
template <class S>
S scaledGramForm(const ThetaScalar<S>& md, const Eigen::MatrixXd& gram, const Combination<S>& x,
                 const Combination<S>& y) {
  return thetaTimes<S>(md, gramForm(gram, x, y));
}
template <class S>
S scaledGramCross(const ThetaScalar<S>& md, const Eigen::MatrixXd& gram, const Combination<S>& x1,
                  const Combination<S>& y2, const Combination<S>& x2, const Combination<S>& y1) {
  return thetaTimes<S>(md, gramForm(gram, x1, y2) - gramForm(gram, x2, y1));
}
template <class S>
S scaledGramSquares(const ThetaScalar<S>& md, const Eigen::MatrixXd& gram,
                    const Combination<S> (&x)[3]) {
  S sum(0.0);
  for (int c = 0; c < 3; ++c) sum += thetaTimes<S>(md, gramForm(gram, x[c], x[c]));
  return sum;
}

/// One appendage at (q, q', theta), in appendage components: its frame, the coefficients
/// of the deployed points' position and rate, and the moments of all its material
/// (deployed, stowed and the second moment across a rigid plate's width).
template <class S>
struct AppendageMoments {
  const Eigen::MatrixXd* gram = nullptr;  ///< the appendage's AppendageTables::gram
  const model::AppendageTables* tables = nullptr;
  const model::AppendageCoordinates* coords = nullptr;  ///< where its coordinates sit in q
  Eigen::Vector3d hinge_body_m = Eigen::Vector3d::Zero();  ///< the hinge now (it may move)
  AppendageFrame<S> frame;
  V3<S> v0, Omega;
  S deployed_mass{0.0}, mass{0.0};
  double mass_kg = 0.0;  ///< the value of mass
  Combination<S> r[3], rate[3];
  V3<S> S1, P1, X;
  M3<S> S2;
  S K{0.0};
  SectionRotationMass section;  ///< the sections' rotary inertia (section_rotation.hpp)
};

/// The geometric stiffening's terms of the axial position and rate (kinematics.hpp's
/// addShortening, docs/model.md section 2.3): per pair (a, b) of modes along the same axis,
/// -c u_a u_b / (2 l) on H_ab in the position; c (l'/(2 l^2) u_a u_b - (u_a u_b)' / (2 l)) on
/// H_ab and -c l'/(2 l^2) u_a u_b on H_ab,xi (1 - xi) in the rate (the latter only when the
/// length changes).
template <class S>
void addShorteningTerms(const model::AppendageTables& tab, const std::vector<S>& q,
                        const std::vector<S>& qd, int off, const ThetaScalar<S>& length,
                        const ThetaScalar<S>& stretch, bool deploying, AppendageMoments<S>& am) {
  const int nm = static_cast<int>(tab.mode_axis.size());
  const int np = static_cast<int>(tab.shortening_pairs.size());
  const ThetaScalar<S> inv_2l = 0.5 / length;
  const ThetaScalar<S> g = stretch * inv_2l;
  for (int k = 0; k < np; ++k) {
    const auto [a, b] = tab.shortening_pairs[static_cast<size_t>(k)];
    const double c = a == b ? 1.0 : 2.0;
    const S uu = q[off + a] * q[off + b];
    const S uu_rate = qd[off + a] * q[off + b] + q[off + a] * qd[off + b];
    am.r[2].push_back({model::basisShortening(nm, k), thetaTimes<S>(-c * inv_2l, uu)});
    if (deploying) {
      am.rate[2].push_back({model::basisShortening(nm, k),
                            thetaTimes<S>(c * g, uu) - thetaTimes<S>(c * inv_2l, uu_rate)});
      am.rate[2].push_back({model::basisShorteningStretch(nm, np, k), thetaTimes<S>(-c * g, uu)});
    } else {
      am.rate[2].push_back({model::basisShortening(nm, k), thetaTimes<S>(-c * inv_2l, uu_rate)});
    }
  }
}

/// Whether a value and its directional derivative (for Dual<double>) are both exactly 0.
inline bool isExactZero(double x) { return x == 0.0; }
inline bool isExactZero(const Dual<double>& x) { return x.a == 0.0 && x.b == 0.0; }

/// Fills `am` (its combinations keep their capacity from one call to the next, so that the
/// right-hand side allocates nothing after its first call).
template <class S>
void appendageMoments(const model::Spacecraft& sc, size_t i, const std::vector<S>& q,
                      const std::vector<S>& qd, const SystemSample<S>& body, model::Regime regime,
                      AppendageMoments<S>& am) {
  const model::Appendage& a = sc.appendages()[i];
  const model::AppendageTables& tab = sc.tables(i);
  const model::AppendageCoordinates& coords = sc.layout().appendages[i];
  const Eigen::MatrixXd& G = tab.gram;
  am.gram = &G;
  am.tables = &tab;
  am.coords = &coords;
  am.hinge_body_m = a.hinge_body_m;
  for (int c = 0; c < 3; ++c) {
    am.r[c].clear();
    am.rate[c].clear();
  }
  appendageFrame(sc, i, q, qd, body, regime, am.frame);
  const AppendageFrame<S>& f = am.frame;
  if (f.moving_hinge)  // mass_matrix.hpp's v0 Jacobian needs the hinge where it is now
    for (int c = 0; c < 3; ++c) am.hinge_body_m[c] = scalarValue(f.hinge[c]);
  // The hinge's inertial velocity relative to o0 (docs/model.md section 1.9 when it moves).
  const V3<S> omega_x_hinge = f.moving_hinge ? cross(body.omega, f.hinge) + f.hinge_rate
                                             : crossConst(body.omega, a.hinge_body_m);
  if (f.constant_C) {
    const Eigen::Matrix3d Ct = f.C_const.transpose();
    am.v0 = constTimes(Ct, omega_x_hinge);
    am.Omega = constTimes(Ct, body.omega) + f.w_rel;
  } else {
    const M3<S> Ct = transpose(f.C);
    am.v0 = Ct * omega_x_hinge;
    am.Omega = Ct * body.omega + f.w_rel;
  }

  // Coefficients of the deployed points (kinematics.hpp's sampleSystem, point by point).
  const int nm = coords.modal_count;
  const int off = coords.modal_offset;
  using Th = ThetaScalarOf<S>;
  const ThetaScalar<S> length = Th::part(f.motion.length);
  const ThetaScalar<S> stretch = Th::part(f.motion.length_rate) / length;
  const bool stretching = !isExactZero(stretch);
  am.r[1].push_back({model::kBasisY, S(1.0)});
  am.r[2].push_back({model::kBasisXi, f.motion.length});
  am.rate[2].push_back({model::kBasisOne, f.motion.length_rate});
  for (int m = 0; m < nm; ++m) {
    const int ax = tab.mode_axis[m];
    am.r[ax].push_back({model::basisShape(m), q[off + m]});
    am.rate[ax].push_back({model::basisShape(m), qd[off + m]});
    if (stretching)  // at a fixed length the stretch terms vanish exactly: left out
      am.rate[ax].push_back({model::basisStretch(nm, m), thetaTimes<S>(stretch, q[off + m])});
  }
  if (!tab.shortening_pairs.empty())
    addShorteningTerms(tab, q, qd, off, length, stretch, !a.length.isConstant(), am);

  // The masses depend on theta alone (thetaTimes: no AD products by them).
  const ThetaScalar<S> dep = (a.mass_kg / a.length_m) * length;
  const S deployed = Th::lift(dep);
  const S stowed = Th::lift(a.mass_kg - dep);
  am.deployed_mass = deployed;
  am.mass = S(a.mass_kg);
  am.mass_kg = a.mass_kg;
  for (int c = 0; c < 3; ++c) {
    am.S1[c] = scaledGramMean(dep, G, am.r[c]);
    am.P1[c] = scaledGramMean(dep, G, am.rate[c]);
    for (int d = c; d < 3; ++d) am.S2(c, d) = scaledGramForm(dep, G, am.r[c], am.r[d]);
  }
  am.K = scaledGramSquares(dep, G, am.rate);
  for (int c = 0; c < 3; ++c) {
    const int c1 = (c + 1) % 3, c2 = (c + 2) % 3;
    am.X[c] = scaledGramCross(dep, G, am.r[c1], am.rate[c2], am.r[c2], am.rate[c1]);
  }
  // Stowed material at (0, y_s, 0), at rest in the appendage frame; a rigid plate's spread
  // across the width as the second moment I_y along y (no first moment, no mass).
  am.S1.y += stowed * tab.stowed_y_mean_m;
  am.S2(1, 1) += stowed * tab.stowed_y2_mean_m2 + deployed * tab.width_moment_deployed_m2 +
                 stowed * tab.width_moment_stowed_m2;
  for (int c = 0; c < 3; ++c)
    for (int d = 0; d < c; ++d) am.S2(c, d) = am.S2(d, c);
}

/// sum m |w|^2 over one appendage's material from its moments (appendage components):
/// m |v0|^2 + Omega^T (tr S2 - S2) Omega + K + 2 v0.(Omega x S1 + P1) + 2 Omega.X.
template <class S>
S appendageKinetic(const AppendageMoments<S>& am) {
  const M3<S>& S2 = am.S2;
  const V3<S>& W = am.Omega;
  const S trS2 = S2(0, 0) + S2(1, 1) + S2(2, 2);
  const V3<S> S2W = S2 * W;
  const V3<S> WxS1 = cross(W, am.S1);
  return am.mass_kg * dot(am.v0, am.v0) + (trS2 * dot(W, W) - dot(W, S2W)) + am.K +
         2.0 * (dot(am.v0, WxS1 + am.P1) + dot(W, am.X));
}

/// Adds one appendage's moments to the energy sums (body components):
///   sum m |w|^2 = m |v0|^2 + Omega^T (tr S2 - S2) Omega + K + 2 v0.(Omega x S1 + P1) + 2 Omega.X,
///   sum m w = C (m v0 + Omega x S1 + P1),  sum m pos = m h + C S1,
///   sum m (|pos|^2 - 3 (e.pos)^2) with pos = h + C r.
/// The appendage's mass and hinge are constants, and so is C when every slew axis is
/// held: their products are taken in double precision (the same sums, fewer operations).
template <class S>
void addAppendage(EnergySums<S>& sums, const AppendageMoments<S>& am) {
  const M3<S>& C = am.frame.C;
  const V3<S>& h = am.frame.hinge;
  const M3<S>& S2 = am.S2;
  const V3<S>& W = am.Omega;
  const double m = am.mass_kg;
  const S trS2 = S2(0, 0) + S2(1, 1) + S2(2, 2);
  const V3<S> WxS1 = cross(W, am.S1);
  sums.kinetic += appendageKinetic(am);
  const V3<S> mv = scale(m, am.v0) + WxS1 + am.P1;
  V3<S> ea, Ct_h;
  if (am.frame.constant_C) {
    const Eigen::Matrix3d& Cd = am.frame.C_const;
    sums.m_vel += constTimes(Cd, mv);
    sums.m_pos += scale(m, h) + constTimes(Cd, am.S1);
    ea = constTimes(Cd.transpose().eval(), sums.e_R);
    Ct_h = constTimes(Cd.transpose().eval(), h);
  } else {
    sums.m_vel += C * mv;
    sums.m_pos += scale(m, h) + C * am.S1;
    ea = transpose(C) * sums.e_R;
    Ct_h = transpose(C) * h;
  }
  const S eh = dot(sums.e_R, h);
  const S r2 = m * dot(h, h) + 2.0 * dot(Ct_h, am.S1) + trS2;
  const S er2 = m * (eh * eh) + 2.0 * eh * dot(ea, am.S1) + dot(ea, S2 * ea);
  sums.gravity += r2 - 3.0 * er2;
}

/// The spacecraft at (q, q', theta) by moments: the sample and the energy sums, as
/// sampleSystem with EnergySums gives them point by point. `visit(moments)` sees each
/// appendage's moments (the equations of motion take the mass matrix from them).
/// `am` is scratch space for one appendage at a time.
template <class S, class Visitor>
SystemSample<S> assembleSystem(const model::Spacecraft& sc, const std::vector<S>& q,
                               const std::vector<S>& qd, const S& theta, model::Regime regime,
                               EnergySums<S>& sums, Visitor&& visit, AppendageMoments<S>& am) {
  SystemSample<S> out = sampleFrame(sc, q, qd, theta);
  sums.frame(out);
  for (size_t i = 0; i < sc.appendages().size(); ++i) {
    appendageMoments(sc, i, q, qd, out, regime, am);
    addAppendage(sums, am);
    am.section = addSectionRotation(sc, i, q, qd, am.frame.C, am.Omega, am.frame.motion.length,
                                    am.frame.motion.length_rate, sums);
    visit(am);
    out.strain_energy += strainEnergy(sc, i, q, am.frame.motion.length);
  }
  return out;
}

}  // namespace dsdsa::dynamics
