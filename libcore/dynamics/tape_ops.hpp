#pragma once
// The frequent operations of the assembled route (assembled.hpp, vec3.hpp) for the tape
// scalar (tape.hpp), each recorded as one operation with an edge per operand instead of one
// node per product and sum, with its partial derivatives written out: the same quantities as
// the templates compute, in another order of the floating-point operations (docs/model.md
// section 3.4, round-off), and a much shorter tape. Found by argument-dependent lookup from
// the templates, which they overload.
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include "dynamics/assembled.hpp"
#include "dynamics/tape.hpp"

namespace dsdsa::dynamics {

[[gnu::always_inline]] inline TapeScalar dot(const V3<TapeScalar>& a, const V3<TapeScalar>& b) {
  TapeSum s;
  s.addProduct(a.x, b.x);
  s.addProduct(a.y, b.y);
  s.addProduct(a.z, b.z);
  return s.result();
}

inline V3<TapeScalar> cross(const V3<TapeScalar>& a, const V3<TapeScalar>& b) {
  TapeSum x, y, z;
  x.addProduct(a.y, b.z);
  x.subProduct(a.z, b.y);
  V3<TapeScalar> r;
  r.x = x.result();
  y.addProduct(a.z, b.x);
  y.subProduct(a.x, b.z);
  r.y = y.result();
  z.addProduct(a.x, b.y);
  z.subProduct(a.y, b.x);
  r.z = z.result();
  return r;
}

/// Row r of A times v, A constant.
inline TapeScalar constRowTimes(const Eigen::Matrix3d& A, int r, const V3<TapeScalar>& v) {
  TapeSum s;
  s.add(A(r, 0), v.x);
  s.add(A(r, 1), v.y);
  s.add(A(r, 2), v.z);
  return s.result();
}

inline V3<TapeScalar> constTimes(const Eigen::Matrix3d& A, const V3<TapeScalar>& v) {
  V3<TapeScalar> r;
  r.x = constRowTimes(A, 0, v);
  r.y = constRowTimes(A, 1, v);
  r.z = constRowTimes(A, 2, v);
  return r;
}

inline M3<TapeScalar> constTimes(const Eigen::Matrix3d& A, const M3<TapeScalar>& B) {
  M3<TapeScalar> C;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      TapeSum s;
      s.add(A(r, 0), B(0, c));
      s.add(A(r, 1), B(1, c));
      s.add(A(r, 2), B(2, c));
      C(r, c) = s.result();
    }
  return C;
}

inline V3<TapeScalar> crossConst(const V3<TapeScalar>& a, const Eigen::Vector3d& h) {
  V3<TapeScalar> r;
  TapeSum x, y, z;
  x.add(h.z(), a.y);
  x.add(-h.y(), a.z);
  r.x = x.result();
  y.add(h.x(), a.z);
  y.add(-h.z(), a.x);
  r.y = y.result();
  z.add(h.y(), a.x);
  z.add(-h.x(), a.y);
  r.z = z.result();
  return r;
}

inline V3<TapeScalar> operator*(const M3<TapeScalar>& A, const V3<TapeScalar>& v) {
  V3<TapeScalar> r;
  for (int k = 0; k < 3; ++k) {
    TapeSum s;
    s.addProduct(A(k, 0), v.x);
    s.addProduct(A(k, 1), v.y);
    s.addProduct(A(k, 2), v.z);
    r[k] = s.result();
  }
  return r;
}

/// One entry of a matrix or vector function of (up to) five tape scalars: its value and
/// its partial derivatives with respect to them.
inline TapeScalar tapeFunction(const Dual<double>& value,
                               std::initializer_list<const TapeScalar*> x,
                               std::initializer_list<Dual<double>> partial) {
  TapeSum s;
  auto d = partial.begin();
  for (const TapeScalar* xi : x) s.addPartial(*xi, *d++);
  return s.resultWithValue(value);
}

/// sin x and cos x of a dual number with one call each of std::sin and std::cos: the values
/// of dual.hpp's sin and cos, bit for bit.
inline void sinCos(const Dual<double>& x, Dual<double>& s, Dual<double>& c) {
  const double sv = std::sin(x.a), cv = std::cos(x.a);
  s = Dual<double>(sv, cv * x.b);
  c = Dual<double>(cv, -sv * x.b);
}

/// The sines and cosines of three angles.
struct BryantTrig {
  Dual<double> ca, sa, cb, sb, cc, sc;
  BryantTrig(const TapeScalar& a, const TapeScalar& b, const TapeScalar& c) {
    sinCos(a.v, sa, ca);
    sinCos(b.v, sb, cb);
    sinCos(c.v, sc, cc);
  }
};

/// The Bryant matrix (vec3.hpp, model/bryant.hpp) as nine operations of the three angles,
/// from their sines and cosines (the entries as model::fillBryantMatrix writes them).
inline M3<TapeScalar> bryantMatrix(const TapeScalar& a, const TapeScalar& b, const TapeScalar& c,
                                   const BryantTrig& t) {
  using D1 = Dual<double>;
  const D1 &ca = t.ca, &sa = t.sa, &cb = t.cb, &sb = t.sb, &cc = t.cc, &sc = t.sc;
  M3<D1> A;
  A(0, 0) = cb * cc;
  A(0, 1) = ca * sc + sa * sb * cc;
  A(0, 2) = sa * sc - ca * sb * cc;
  A(1, 0) = -cb * sc;
  A(1, 1) = ca * cc - sa * sb * sc;
  A(1, 2) = sa * cc + ca * sb * sc;
  A(2, 0) = sb;
  A(2, 1) = -sa * cb;
  A(2, 2) = ca * cb;
  // d A / d(a, b, c), entry by entry, from A = R3(c) R2(b) R1(a) (thesis eq. 2.1).
  const D1 dA[9][3] = {{D1(0.0), -sb * cc, -cb * sc},
                       {-sa * sc + ca * sb * cc, sa * cb * cc, ca * cc - sa * sb * sc},
                       {ca * sc + sa * sb * cc, -ca * cb * cc, sa * cc + ca * sb * sc},
                       {D1(0.0), sb * sc, -cb * cc},
                       {-sa * cc - ca * sb * sc, -sa * cb * sc, -ca * sc - sa * sb * cc},
                       {ca * cc - sa * sb * sc, ca * cb * sc, -sa * sc + ca * sb * cc},
                       {D1(0.0), cb, D1(0.0)},
                       {-ca * cb, sa * sb, D1(0.0)},
                       {-sa * cb, -ca * sb, D1(0.0)}};
  M3<TapeScalar> R;
  for (int k = 0; k < 9; ++k)
    R.m[k] = tapeFunction(A.m[k], {&a, &b, &c}, {dA[k][0], dA[k][1], dA[k][2]});
  return R;
}

inline M3<TapeScalar> bryantMatrix(const TapeScalar& a, const TapeScalar& b, const TapeScalar& c) {
  return bryantMatrix(a, b, c, BryantTrig(a, b, c));
}

/// The Bryant rate (vec3.hpp) as three operations of the two angles and the three rates,
/// from the angles' sines and cosines.
inline V3<TapeScalar> bryantRate(const TapeScalar& b, const TapeScalar& c, const TapeScalar& ad,
                                 const TapeScalar& bd, const TapeScalar& cd, const BryantTrig& t) {
  using D1 = Dual<double>;
  const D1 &cb = t.cb, &sb = t.sb, &cc = t.cc, &sc = t.sc;
  const D1 x = ad.v * cb * cc + bd.v * sc, y = -ad.v * cb * sc + bd.v * cc, z = ad.v * sb + cd.v;
  V3<TapeScalar> w;
  w.x = tapeFunction(x, {&b, &c, &ad, &bd},
                     {-ad.v * sb * cc, -ad.v * cb * sc + bd.v * cc, cb * cc, sc});
  w.y = tapeFunction(y, {&b, &c, &ad, &bd},
                     {ad.v * sb * sc, -ad.v * cb * cc - bd.v * sc, -cb * sc, cc});
  w.z = tapeFunction(z, {&b, &ad, &cd}, {ad.v * cb, sb, D1(1.0)});
  return w;
}

inline V3<TapeScalar> bryantRate(const TapeScalar& b, const TapeScalar& c, const TapeScalar& ad,
                                 const TapeScalar& bd, const TapeScalar& cd) {
  return bryantRate(b, c, ad, bd, cd, BryantTrig(TapeScalar(0.0), b, c));
}

/// kinematics.hpp's bodyAttitude as twelve operations of the angles and rates: A = A_s A_B(a,
/// b, c) entry by entry, with d A / d(a, b, c) = A_s d A_B / d(a, b, c) (thesis eq. 2.1), and
/// omega = A_s w(b, c, a', b', c') + A e_Z, w the Bryant rate (vec3.hpp). The sines and
/// cosines are taken once; a partial derivative that is exactly zero (A_s is often a
/// permutation) records no edge.
inline void bodyAttitude(const Eigen::Matrix3d& As, const std::vector<TapeScalar>& q,
                         const std::vector<TapeScalar>& qd, M3<TapeScalar>& A,
                         V3<TapeScalar>& omega) {
  using D1 = Dual<double>;
  const TapeScalar &a = q[0], &b = q[1], &c = q[2], &ad = qd[0], &bd = qd[1], &cd = qd[2];
  const BryantTrig t(a, b, c);
  const D1 &ca = t.ca, &sa = t.sa, &cb = t.cb, &sb = t.sb, &cc = t.cc, &sc = t.sc;
  // A_B and d A_B / d(a, b, c), row-major entry by entry, from A_B = R3(c) R2(b) R1(a).
  const D1 sasb = sa * sb, casb = ca * sb;
  const D1 B[9] = {cb * cc,  ca * sc + sasb * cc, sa * sc - casb * cc,
                   -cb * sc, ca * cc - sasb * sc, sa * cc + casb * sc,
                   sb,       -sa * cb,            ca * cb};
  const D1 dB[3][9] = {
      {D1(0.0), -sa * sc + casb * cc, ca * sc + sasb * cc, D1(0.0), -sa * cc - casb * sc,
       ca * cc - sasb * sc, D1(0.0), -ca * cb, -sa * cb},
      {-sb * cc, sa * cb * cc, -ca * cb * cc, sb * sc, -sa * cb * sc, ca * cb * sc, cb, sasb,
       -casb},
      {-cb * sc, ca * cc - sasb * sc, sa * cc + casb * sc, -cb * cc, -ca * sc - sasb * cc,
       -sa * sc + casb * cc, D1(0.0), D1(0.0), D1(0.0)}};
  // The Bryant rate w and its partials in (b, c, a', b', c').
  const D1 w[3] = {ad.v * cb * cc + bd.v * sc, -ad.v * cb * sc + bd.v * cc, ad.v * sb + cd.v};
  const D1 dw[3][5] = {{-ad.v * sb * cc, -ad.v * cb * sc + bd.v * cc, cb * cc, sc, D1(0.0)},
                       {ad.v * sb * sc, -ad.v * cb * cc - bd.v * sc, -cb * sc, cc, D1(0.0)},
                       {ad.v * cb, D1(0.0), sb, D1(0.0), D1(1.0)}};
  const TapeScalar* angles[3] = {&a, &b, &c};
  const TapeScalar* inputs[6] = {&a, &b, &c, &ad, &bd, &cd};
  if (As == Eigen::Matrix3d::Identity()) {  // the usual reference orientation: A = A_B
    for (int k = 0; k < 9; ++k) {
      TapeSum sum;
      for (int x = 0; x < 3; ++x)
        if (dB[x][k].a != 0.0 || dB[x][k].b != 0.0) sum.addPartial(*angles[x], dB[x][k]);
      A.m[k] = sum.resultWithValue(B[k]);
    }
    for (int r = 0; r < 3; ++r) {
      TapeSum sum;
      for (int x = 0; x < 6; ++x) {
        D1 d = x == 0 ? D1(0.0) : dw[r][x - 1];
        if (x < 3) d += dB[x][3 * r + 2];
        if (d.a != 0.0 || d.b != 0.0) sum.addPartial(*inputs[x], d);
      }
      omega[r] = sum.resultWithValue(w[r] + B[3 * r + 2]);
    }
    return;
  }
  for (int r = 0; r < 3; ++r) {
    const double s0 = As(r, 0), s1 = As(r, 1), s2 = As(r, 2);
    D1 col2_partial[3];
    for (int k = 0; k < 3; ++k) {
      const D1 value = s0 * B[k] + s1 * B[3 + k] + s2 * B[6 + k];
      TapeSum sum;
      for (int x = 0; x < 3; ++x) {
        const D1 d = s0 * dB[x][k] + s1 * dB[x][3 + k] + s2 * dB[x][6 + k];
        if (k == 2) col2_partial[x] = d;
        if (d.a != 0.0 || d.b != 0.0) sum.addPartial(*angles[x], d);
      }
      A(r, k) = sum.resultWithValue(value);
    }
    const D1 value = (s0 * w[0] + s1 * w[1] + s2 * w[2]) + A(r, 2).v;
    TapeSum sum;
    for (int x = 0; x < 6; ++x) {
      D1 d = x == 0 ? D1(0.0) : s0 * dw[0][x - 1] + s1 * dw[1][x - 1] + s2 * dw[2][x - 1];
      if (x < 3) d += col2_partial[x];
      if (d.a != 0.0 || d.b != 0.0) sum.addPartial(*inputs[x], d);
    }
    omega[r] = sum.resultWithValue(value);
  }
}

/// The strain energy (kinematics.hpp) as one operation of the modal coordinates:
/// V = sum_mk 1/2 stiff_mk(l) u_m u_k, dV/du_j = 1/2 sum_k (stiff_jk + stiff_kj) u_k.
inline TapeScalar strainEnergy(const model::Spacecraft& sc, size_t i,
                               const std::vector<TapeScalar>& q, const TapeScalar& length) {
  using D1 = Dual<double>;
  const model::AppendageTables& tab = sc.tables(i);
  const model::AppendageCoordinates& coords = sc.layout().appendages[i];
  const int nm = coords.modal_count;
  const int off = coords.modal_offset;
  // 1/2 stiff_mk(l) on the nonzero entries, kept per thread for the last tables (their
  // serial) and length: at a fixed length they do not change from one call to the next.
  struct Cache {
    std::uint64_t serial = 0;
    D1 l{-1.0};
    std::vector<D1> half_stiff;
  };
  thread_local std::vector<Cache> caches;
  if (caches.size() <= i) caches.resize(i + 1);
  Cache& cache = caches[i];
  const D1 l = length.v;
  if (cache.serial != tab.serial || tab.serial == 0 || cache.l.a != l.a || cache.l.b != l.b) {
    const D1 inv_l = 1.0 / l;
    const D1 c3 = inv_l * inv_l * inv_l;
    cache.half_stiff.clear();
    for (const model::AppendageTables::StiffnessEntry& e : tab.stiffness_entries)
      cache.half_stiff.push_back(0.5 * (e.k3 * c3 + e.k1 * inv_l + e.km1 * l));
    cache.serial = tab.serial;
    cache.l = l;
  }
  // One pass over the pairs: the (m, k) term's partials go to both u_m and u_k (the buffer
  // keeps its size from one call to the next).
  thread_local std::vector<D1> dV;
  dV.assign(static_cast<size_t>(nm), D1(0.0));
  D1 energy(0.0);
  for (size_t p = 0; p < cache.half_stiff.size(); ++p) {
    const model::AppendageTables::StiffnessEntry& e = tab.stiffness_entries[p];
    const D1& hs = cache.half_stiff[p];
    const D1 &um = q[off + e.m].v, &uk = q[off + e.k].v;
    energy += hs * (um * uk);
    dV[static_cast<size_t>(e.m)] += hs * uk;
    dV[static_cast<size_t>(e.k)] += hs * um;
  }
  TapeSum s;
  for (int m = 0; m < nm; ++m) s.addPartial(q[off + m], dV[static_cast<size_t>(m)]);
  // The twists' strain energy (section_rotation.hpp, docs/model.md section 2.5), as in the
  // generic strainEnergy of kinematics.hpp.
  const TapeScalar bending = s.resultWithValue(energy);
  if (coords.torsion_count == 0) return bending;
  return bending + torsionStrainEnergy(sc, i, q, ThetaScalarOf<TapeScalar>::part(length));
}

/// assembled.hpp's appendageKinetic, its value and its partials into s:
///   d/dv0 = 2 m v0 + 2 (Omega x S1 + P1),  d/dS1 = 2 v0 x Omega,  d/dP1 = 2 v0,  d/dK = 1,
///   d/dOmega = 2 tr S2 Omega - (S2 + S2^T) Omega + 2 S1 x v0 + 2 X,  d/dX = 2 Omega,
///   d/dS2(c, d) = delta_cd |Omega|^2 - Omega_c Omega_d.
inline Dual<double> addAppendageKinetic(const AppendageMoments<TapeScalar>& am, TapeSum& s) {
  using D1 = Dual<double>;
  const auto val = [](const V3<TapeScalar>& x) { return V3<D1>(x.x.v, x.y.v, x.z.v); };
  const V3<D1> v0 = val(am.v0), W = val(am.Omega), S1 = val(am.S1), P1 = val(am.P1), X = val(am.X);
  M3<D1> S2;
  for (int k = 0; k < 9; ++k) S2.m[k] = am.S2.m[k].v;
  const double m = am.mass_kg;
  const D1 trS2 = S2(0, 0) + S2(1, 1) + S2(2, 2);
  // S2 is symmetric (appendageMoments copies S2(c, d), c > d, from S2(d, c), the same tape
  // node): S2^T Omega = S2 Omega, and the pair (c, d), (d, c) takes one edge of twice the partial.
  const V3<D1> S2W = S2 * W;
  const V3<D1> WxS1 = cross(W, S1);
  const D1 WW = dot(W, W);
  const D1 value =
      m * dot(v0, v0) + (trS2 * WW - dot(W, S2W)) + am.K.v + 2.0 * (dot(v0, WxS1 + P1) + dot(W, X));
  const V3<D1> S1xv0 = cross(S1, v0), v0xW = cross(v0, W);
  for (int c = 0; c < 3; ++c) {
    s.addPartial(am.v0[c], 2.0 * m * v0[c] + 2.0 * (WxS1[c] + P1[c]));
    s.addPartial(am.Omega[c], 2.0 * (trS2 * W[c] - S2W[c] + S1xv0[c] + X[c]));
    s.addPartial(am.S1[c], 2.0 * v0xW[c]);
    s.addPartial(am.P1[c], 2.0 * v0[c]);
    s.addPartial(am.X[c], 2.0 * W[c]);
    s.addPartial(am.S2(c, c), WW - W[c] * W[c]);
    for (int d = c + 1; d < 3; ++d) s.addPartial(am.S2(c, d), -2.0 * (W[c] * W[d]));
  }
  s.addPartial(am.K, D1(1.0));
  return value;
}

/// assembled.hpp's appendageKinetic as one operation of the moments.
inline TapeScalar appendageKinetic(const AppendageMoments<TapeScalar>& am) {
  TapeSum s;
  const Dual<double> value = addAppendageKinetic(am, s);
  return s.resultWithValue(value);
}

/// x + (a term whose value and partials are in s) as one operation.
inline TapeScalar accumulate(const TapeScalar& x, TapeSum& s, const Dual<double>& value) {
  s.addPartial(x, Dual<double>(1.0));
  return s.resultWithValue(x.v + value);
}

/// Adds a partial unless it is exactly zero.
inline void addNonzero(TapeSum& s, const TapeScalar& x, const Dual<double>& d) {
  if (d.a != 0.0 || d.b != 0.0) s.addPartial(x, d);
}

/// assembled.hpp's addAppendage for an appendage whose frame C and hinge h are constant
/// (every slew axis held, the hinge fixed): each of the eight sums gains its term in one
/// operation, with (a_r the row r of C, e = e_R, e_a = C^T e, e_h = e.h)
///   m_vel_r += a_r.(m v0 + Omega x S1 + P1): d/dOmega = S1 x a_r, d/dS1 = a_r x Omega;
///   m_pos_r += m h_r + a_r.S1;
///   gravity += m |h|^2 + 2 (C^T h).S1 + tr S2 - 3 (m e_h^2 + 2 e_h e_a.S1 + e_a^T S2 e_a):
///     d/dS1 = 2 C^T h - 6 e_h e_a, d/dS2(c, d) = delta_cd - 3 e_a,c e_a,d,
///     d/de = -6 ((m e_h + e_a.S1) h + e_h C S1 + C S2 e_a).
/// Any other appendage goes through the generic template.
inline void addAppendage(EnergySums<TapeScalar>& sums, const AppendageMoments<TapeScalar>& am) {
  if (!am.frame.constant_C || am.frame.moving_hinge) {
    addAppendage<TapeScalar>(sums, am);
    return;
  }
  using D1 = Dual<double>;
  const auto val = [](const V3<TapeScalar>& x) { return V3<D1>(x.x.v, x.y.v, x.z.v); };
  const Eigen::Matrix3d& C = am.frame.C_const;
  const Eigen::Vector3d& h = am.hinge_body_m;
  const double m = am.mass_kg;
  const V3<D1> v0 = val(am.v0), W = val(am.Omega), S1 = val(am.S1), P1 = val(am.P1);
  const V3<D1> e = val(sums.e_R);
  M3<D1> S2;
  for (int k = 0; k < 9; ++k) S2.m[k] = am.S2.m[k].v;
  {
    TapeSum s;
    const D1 value = addAppendageKinetic(am, s);
    sums.kinetic = accumulate(sums.kinetic, s, value);
  }
  const V3<D1> mv = scale(m, v0) + cross(W, S1) + P1;
  for (int r = 0; r < 3; ++r) {
    const double a[3] = {C(r, 0), C(r, 1), C(r, 2)};
    // S1 x a and a x Omega, a constant
    const D1 dW[3] = {S1[1] * a[2] - S1[2] * a[1], S1[2] * a[0] - S1[0] * a[2],
                      S1[0] * a[1] - S1[1] * a[0]};
    const D1 dS1[3] = {W[2] * a[1] - W[1] * a[2], W[0] * a[2] - W[2] * a[0],
                       W[1] * a[0] - W[0] * a[1]};
    TapeSum s;
    D1 value(0.0);
    for (int c = 0; c < 3; ++c) {
      if (a[c] != 0.0) {
        value += a[c] * mv[c];
        s.addPartial(am.v0[c], D1(a[c] * m));
        s.addPartial(am.P1[c], D1(a[c]));
      }
      addNonzero(s, am.Omega[c], dW[c]);
      addNonzero(s, am.S1[c], dS1[c]);
    }
    sums.m_vel[r] = accumulate(sums.m_vel[r], s, value);
  }
  for (int r = 0; r < 3; ++r) {
    TapeSum s;
    D1 value(m * h[r]);
    for (int c = 0; c < 3; ++c)
      if (C(r, c) != 0.0) {
        value += C(r, c) * S1[c];
        s.addPartial(am.S1[c], D1(C(r, c)));
      }
    sums.m_pos[r] = accumulate(sums.m_pos[r], s, value);
  }
  V3<D1> ea;
  Eigen::Vector3d Cth = C.transpose() * h;
  for (int c = 0; c < 3; ++c) ea[c] = C(0, c) * e[0] + C(1, c) * e[1] + C(2, c) * e[2];
  const D1 eh = h[0] * e[0] + h[1] * e[1] + h[2] * e[2];
  const D1 eaS1 = dot(ea, S1);
  const V3<D1> S2ea = S2 * ea;
  const D1 trS2 = S2(0, 0) + S2(1, 1) + S2(2, 2);
  const D1 r2 = m * h.squaredNorm() + 2.0 * (Cth[0] * S1[0] + Cth[1] * S1[1] + Cth[2] * S1[2]) + trS2;
  const D1 er2 = m * (eh * eh) + 2.0 * eh * eaS1 + dot(ea, S2ea);
  TapeSum s;
  for (int c = 0; c < 3; ++c) {
    addNonzero(s, am.S1[c], 2.0 * Cth[c] - 6.0 * eh * ea[c]);
    s.addPartial(am.S2(c, c), 1.0 - 3.0 * (ea[c] * ea[c]));
    for (int d = c + 1; d < 3; ++d) s.addPartial(am.S2(c, d), -6.0 * (ea[c] * ea[d]));
  }
  const D1 k = m * eh + eaS1;
  for (int r = 0; r < 3; ++r) {
    const D1 CS1 = C(r, 0) * S1[0] + C(r, 1) * S1[1] + C(r, 2) * S1[2];
    const D1 CS2ea = C(r, 0) * S2ea[0] + C(r, 1) * S2ea[1] + C(r, 2) * S2ea[2];
    addNonzero(s, sums.e_R[r], -6.0 * (k * h[r] + eh * CS1 + CS2ea));
  }
  sums.gravity = accumulate(sums.gravity, s, r2 - 3.0 * er2);
}

/// The partials of m_d x^T gram y into s (sign +1 or -1), its value into value.
inline void addScaledGramForm(const Dual<double>& md, double sign, const Eigen::MatrixXd& gram,
                              const Combination<TapeScalar>& x, const Combination<TapeScalar>& y,
                              TapeSum& s, Dual<double>& value) {
  using D1 = Dual<double>;
  const D1 smd = sign * md;
  D1 sum(0.0);
  for (const BasisTerm<TapeScalar>& xa : x) {
    D1 row(0.0);
    for (const BasisTerm<TapeScalar>& yb : y) row += gram(xa.basis, yb.basis) * yb.coeff.v;
    sum += xa.coeff.v * row;
    if (xa.coeff.i >= 0) s.addPartial(xa.coeff, smd * row);
  }
  for (const BasisTerm<TapeScalar>& yb : y) {
    if (yb.coeff.i < 0) continue;
    D1 col(0.0);
    for (const BasisTerm<TapeScalar>& xa : x) col += gram(xa.basis, yb.basis) * xa.coeff.v;
    s.addPartial(yb.coeff, smd * col);
  }
  value += smd * sum;
}

/// m_d x^T gram y as one operation: d/dx_a = m_d (gram y)_a, d/dy_b = m_d (x^T gram)_b.
inline TapeScalar scaledGramForm(const Dual<double>& md, const Eigen::MatrixXd& gram,
                                 const Combination<TapeScalar>& x,
                                 const Combination<TapeScalar>& y) {
  TapeSum s;
  Dual<double> value(0.0);
  addScaledGramForm(md, 1.0, gram, x, y, s, value);
  return s.resultWithValue(value);
}

/// m_d (x1^T gram y2 - x2^T gram y1) as one operation (a component of X).
inline TapeScalar scaledGramCross(const Dual<double>& md, const Eigen::MatrixXd& gram,
                                  const Combination<TapeScalar>& x1,
                                  const Combination<TapeScalar>& y2,
                                  const Combination<TapeScalar>& x2,
                                  const Combination<TapeScalar>& y1) {
  TapeSum s;
  Dual<double> value(0.0);
  addScaledGramForm(md, 1.0, gram, x1, y2, s, value);
  addScaledGramForm(md, -1.0, gram, x2, y1, s, value);
  return s.resultWithValue(value);
}

/// m_d sum_c x_c^T gram x_c as one operation (K).
inline TapeScalar scaledGramSquares(const Dual<double>& md, const Eigen::MatrixXd& gram,
                                    const Combination<TapeScalar> (&x)[3]) {
  TapeSum s;
  Dual<double> value(0.0);
  for (int c = 0; c < 3; ++c) addScaledGramForm(md, 1.0, gram, x[c], x[c], s, value);
  return s.resultWithValue(value);
}

/// m_d gram(0, .) x as one operation.
inline TapeScalar scaledGramMean(const Dual<double>& md, const Eigen::MatrixXd& gram,
                                 const Combination<TapeScalar>& x) {
  using D1 = Dual<double>;
  TapeSum s;
  D1 sum(0.0);
  for (const BasisTerm<TapeScalar>& xa : x) {
    const double g = gram(model::kBasisOne, xa.basis);
    sum += g * xa.coeff.v;
    if (xa.coeff.i >= 0 && g != 0.0) s.addPartial(xa.coeff, g * md);
  }
  return s.resultWithValue(md * sum);
}

/// sum_a gram(0, a) x_a.
inline TapeScalar gramMean(const Eigen::MatrixXd& gram, const Combination<TapeScalar>& x) {
  TapeSum s;
  for (const BasisTerm<TapeScalar>& xa : x) s.add(gram(model::kBasisOne, xa.basis), xa.coeff);
  return s.result();
}

}  // namespace dsdsa::dynamics
