// Assumed-mode shapes of docs/model.md section 2 (thesis eq. 3.9), in decaying-exponential
// form so that high modes keep their digits.
//
// Both elastic families are  f(x) = cosh(kx) - r sinh(kx) + tau (cos(kx) - r sin(kx))
// with, for the cantilever, r = s_j = (cosh k + cos k)/(sinh k + sin k), tau = -1, and,
// for the free-free beam, r = sigma = (cosh m - cos m)/(sinh m - sin m), tau = +1.
// The textbook form subtracts numbers of size e^k / 2 (1e13 at mode 10) to get O(1).
// Instead:  cosh(kx) - r sinh(kx) = (1 - r) e^{kx} / 2 + (1 + r) e^{-kx} / 2
//                                 = c e^{k(x - 1)} / 2 + (2 - c e^{-k}) e^{-kx} / 2,
// with c = (1 - r) e^k bounded (|c| ~ 2) and computed without cancellation:
//   cantilever: c = 2 (sin k - cos k - e^{-k}) / (1 - e^{-2k} + 2 e^{-k} sin k),
//   free-free:  c = 2 (cos m - sin m - e^{-m}) / (1 - e^{-2m} - 2 e^{-m} sin m).
// Every term is then O(1) on [0, 1] and nothing overflows.
#include "modes/mode_shapes.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace dsdsa::modes {
namespace {

struct Beam {
  double k;    // wavenumber
  double c;    // (1 - r) e^k
  double r;    // s_j or sigma_j
  double tau;  // sign of the trigonometric part
};

Beam cantileverBeam(int j) {
  const double k = cantileverRoot(j);
  const double ek = std::exp(-k);
  const double c =
      2.0 * (std::sin(k) - std::cos(k) - ek) / (1.0 - ek * ek + 2.0 * ek * std::sin(k));
  return {k, c, 1.0 - c * ek, -1.0};
}

Beam freeFreeBeam(int j) {
  const double m = freeFreeRoot(j);
  const double em = std::exp(-m);
  const double c =
      2.0 * (std::cos(m) - std::sin(m) - em) / (1.0 - em * em - 2.0 * em * std::sin(m));
  return {m, c, 1.0 - c * em, +1.0};
}

ShapeValue evaluate(const Beam& b, double x) {
  const double u = b.k * x;
  const double ep = 0.5 * b.c * std::exp(u - b.k);                      // (1 - r) e^{kx} / 2
  const double em = 0.5 * (2.0 - b.c * std::exp(-b.k)) * std::exp(-u);  // (1 + r) e^{-kx} / 2
  const double cu = std::cos(u);
  const double su = std::sin(u);
  const double t0 = cu - b.r * su;  // d^n/du^n of cos u - r sin u
  const double t1 = -su - b.r * cu;
  const double k2 = b.k * b.k;
  ShapeValue v;
  v.f = ep + em + b.tau * t0;
  v.d1 = b.k * (ep - em + b.tau * t1);
  v.d2 = k2 * (ep + em - b.tau * t0);
  v.d3 = k2 * b.k * (ep - em - b.tau * t1);
  return v;
}

}  // namespace

double cantileverRatio(int j) { return cantileverBeam(j).r; }

ShapeValue cantilever(int j, double xi) {
  if (j < 1)
    throw std::invalid_argument("cantilever: mode number must be >= 1, got " + std::to_string(j));
  return evaluate(cantileverBeam(j), xi);
}

ShapeValue freeFree(int k, double eta) {
  if (k < 0)
    throw std::invalid_argument("freeFree: shape index must be >= 0, got " + std::to_string(k));
  if (k == 0) return {1.0, 0.0, 0.0, 0.0};  // rigid translation
  if (k == 1) {                             // rigid rotation, int (sqrt3 (2 eta - 1))^2 = 1
    const double r3 = std::sqrt(3.0);
    return {r3 * (2.0 * eta - 1.0), 2.0 * r3, 0.0, 0.0};
  }
  // The standard free-free shape is already unit-normalised (int psi^2 = 1, like the
  // cantilever one); the tests check it.
  return evaluate(freeFreeBeam(k - 1), eta);
}

PlateShapeValue plate(int j, int k, double xi, double eta) {
  const ShapeValue p = cantilever(j, xi);
  const ShapeValue q = freeFree(k, eta);
  PlateShapeValue w;
  w.w = p.f * q.f;
  w.w_xi = p.d1 * q.f;
  w.w_eta = p.f * q.d1;
  w.w_xixi = p.d2 * q.f;
  w.w_etaeta = p.f * q.d2;
  w.w_xieta = p.d1 * q.d1;
  return w;
}

}  // namespace dsdsa::modes
