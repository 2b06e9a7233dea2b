// tiltedSectionSums for the tape scalar (section_rotation.hpp): the same sums with their
// partial derivatives written out, so that each appendage's kinetic and gravity sums are one
// recorded operation each (an edge per slope, slope rate and twist rate of every deployed
// point, and per component of Omega and e) instead of some sixty per point. The partials are
// Dual<double> (value and derivative along the direction of tape.hpp), from the reverse
// sweep of the formula by hand; the assembled route is checked against the point route's AD
// (tests/dynamics/section_tilt_test.cpp).
#include <cmath>

#include "dynamics/section_rotation.hpp"

namespace dsdsa::dynamics {
namespace {

using D = Dual<double>;

D sqrtD(const D& x) {
  const double r = std::sqrt(x.a);
  return D(r, 0.5 * x.b / r);
}

/// The inputs of one deployed point and the partials of the point's terms with respect to
/// them (sx, sy, sx', sy', tau').
struct PointPartials {
  D kinetic, gravity;
  D dk[5], dg[2];  ///< d kinetic / d (sx, sy, sx', sy', tau'), d gravity / d (sx, sy)
};

/// The point's (|W|^2 + (W . t)^2) / 2 - |Omega|^2 / 2 and 3/2 (e . t)^2 - 1/2 and their
/// partials (section_rotation.hpp's formula); Omega and e get theirs added to dO, de.
PointPartials pointTerms(const D in[5], const D O[3], const D e[3], D dO[3], D de[3]) {
  const D &s0 = in[0], &s1 = in[1], &d0 = in[2], &d1 = in[3], &tr = in[4];
  const D N = 1.0 + s0 * s0 + s1 * s1;
  const D inv_n2 = 1.0 / N;
  const D inv_n = sqrtD(inv_n2);
  const D one_n = 1.0 + inv_n;
  const D A = inv_n2 / one_n;
  const D gz = s0 * d1 - s1 * d0;
  const D w_a = -(A * gz);
  const D sigma = O[0] * s0 + O[1] * s1 + O[2];
  const D Ot = inv_n * sigma;
  const D ts = s0 * d0 + s1 * d1;
  const D q2 = d0 * d0 + d1 * d1;
  const D t_rate2 = inv_n2 * (q2 - inv_n2 * (ts * ts));
  const D Og = O[1] * d0 - O[0] * d1 + O[2] * gz;
  const D Ow = inv_n2 * Og + w_a * Ot;
  const D ax = Ot + w_a + tr;
  PointPartials out;
  out.kinetic =
      0.5 * (t_rate2 + w_a * w_a + tr * tr + 2.0 * Ow + 2.0 * (tr * (Ot + w_a)) + ax * ax);
  // Adjoints, in reverse order of the formula.
  D b_wa = w_a + tr + ax, b_Ot = tr + ax;
  const D b_tr = tr + Ot + w_a + ax;
  b_wa += Ot;  // Ow = inv_n2 Og + w_a Ot (adjoint 1)
  b_Ot += w_a;
  const D b_Og = inv_n2;
  D b_inv_n2 = Og;
  const D b_q2 = 0.5 * inv_n2;  // t_rate2 (adjoint 1/2)
  const D b_ts = -(inv_n2 * inv_n2 * ts);
  b_inv_n2 += 0.5 * (q2 - 2.0 * inv_n2 * (ts * ts));
  D b_s0(0.0), b_s1(0.0), b_d0 = b_Og * O[1], b_d1 = -(b_Og * O[0]);  // Og
  D b_gz = b_Og * O[2];
  dO[0] += -(b_Og * d1);
  dO[1] += b_Og * d0;
  dO[2] += b_Og * gz;
  D b_inv_n = b_Ot * sigma;  // Ot = inv_n sigma
  const D b_sigma = b_Ot * inv_n;
  dO[0] += b_sigma * s0;
  dO[1] += b_sigma * s1;
  dO[2] += b_sigma;
  b_s0 += b_sigma * O[0];
  b_s1 += b_sigma * O[1];
  const D b_A = -(b_wa * gz);  // w_a = -A gz
  b_gz += -(b_wa * A);
  b_inv_n2 += b_A / one_n;  // A = inv_n2 / (1 + inv_n)
  b_inv_n += -(b_A * A / one_n);
  b_d0 += 2.0 * b_q2 * d0 + b_ts * s0 - b_gz * s1;  // q2, ts, gz
  b_d1 += 2.0 * b_q2 * d1 + b_ts * s1 + b_gz * s0;
  b_s0 += b_ts * d0 + b_gz * d1;
  b_s1 += b_ts * d1 - b_gz * d0;
  // inv_n2 = 1 / N, inv_n = N^(-1/2), N = 1 + s0^2 + s1^2.
  const D b_N = -(b_inv_n2 * inv_n2 * inv_n2) - 0.5 * b_inv_n * inv_n * inv_n2;
  out.dk[0] = b_s0 + 2.0 * b_N * s0;
  out.dk[1] = b_s1 + 2.0 * b_N * s1;
  out.dk[2] = b_d0;
  out.dk[3] = b_d1;
  out.dk[4] = b_tr;
  // Gravity: et = inv_n eps, eps = e . (s0, s1, 1).
  const D eps = e[0] * s0 + e[1] * s1 + e[2];
  const D et = inv_n * eps;
  out.gravity = 1.5 * (et * et) - 0.5;
  const D b_et = 3.0 * et;
  const D b_eps = b_et * inv_n;
  const D b_Ng = -0.5 * (b_et * eps) * inv_n * inv_n2;
  de[0] += b_eps * s0;
  de[1] += b_eps * s1;
  de[2] += b_eps;
  out.dg[0] = b_eps * e[0] + 2.0 * b_Ng * s0;
  out.dg[1] = b_eps * e[1] + 2.0 * b_Ng * s1;
  return out;
}

}  // namespace

void tiltedSectionSums(const model::Spacecraft& sc, size_t i, const std::vector<TapeScalar>& q,
                       const std::vector<TapeScalar>& qd, const V3<TapeScalar>& Omega,
                       const V3<TapeScalar>& ea, const Dual<double>& length,
                       const Dual<double>& stretch, TapeScalar& kinetic, TapeScalar& gravity) {
  const model::AppendageTables& tab = sc.tables(i);
  const modes::TorsionTables& tt = tab.torsion;
  const model::AppendageCoordinates& coords = sc.layout().appendages[i];
  const D inv_l = 1.0 / length;
  const bool deploying = !sc.appendages()[i].length.isConstant();
  const size_t np = tt.weight.size();
  // Every point's inputs first: a TapeSum's edges must be the tape's last ones.
  thread_local std::vector<TapeScalar> in;
  thread_local std::vector<PointPartials> parts;
  in.resize(5 * np);
  parts.resize(np);
  for (size_t p = 0; p < np; ++p) {
    slopesAt(tab, p, q, qd, coords.modal_offset, inv_l, stretch, deploying, &in[5 * p],
             &in[5 * p + 2]);
    in[5 * p + 4] = twistRateAt(tt, p, q, qd, coords.torsion_offset, stretch);
  }
  const TapeScalar* Os[3] = {&Omega.x, &Omega.y, &Omega.z};
  const TapeScalar* es[3] = {&ea.x, &ea.y, &ea.z};
  const D O[3] = {Omega.x.v, Omega.y.v, Omega.z.v}, e[3] = {ea.x.v, ea.y.v, ea.z.v};
  D dO_k[3] = {O[0], O[1], O[2]};  // from |Omega|^2 / 2
  D de_g[3] = {0.0, 0.0, 0.0};
  D kin = 0.5 * (O[0] * O[0] + O[1] * O[1] + O[2] * O[2]), grav(0.0);
  for (size_t p = 0; p < np; ++p) {
    const D x[5] = {in[5 * p].v, in[5 * p + 1].v, in[5 * p + 2].v, in[5 * p + 3].v,
                    in[5 * p + 4].v};
    D dO[3] = {0.0, 0.0, 0.0}, de[3] = {0.0, 0.0, 0.0};
    parts[p] = pointTerms(x, O, e, dO, de);
    const double w = tt.weight[p];
    kin += w * parts[p].kinetic;
    grav += w * parts[p].gravity;
    for (int c = 0; c < 3; ++c) {
      dO_k[c] += w * dO[c];
      de_g[c] += w * de[c];
    }
  }
  TapeSum k;
  for (size_t p = 0; p < np; ++p)
    for (int j = 0; j < 5; ++j) k.addPartial(in[5 * p + j], tt.weight[p] * parts[p].dk[j]);
  for (int c = 0; c < 3; ++c) k.addPartial(*Os[c], dO_k[c]);
  kinetic = k.resultWithValue(kin);
  TapeSum g;
  for (size_t p = 0; p < np; ++p)
    for (int j = 0; j < 2; ++j) g.addPartial(in[5 * p + j], tt.weight[p] * parts[p].dg[j]);
  for (int c = 0; c < 3; ++c) g.addPartial(*es[c], de_g[c]);
  gravity = g.resultWithValue(grav);
}

}  // namespace dsdsa::dynamics
