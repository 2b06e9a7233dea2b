// Characteristic roots of the assumed modes (docs/model.md section 2).
//
// Cantilever: 1 + cosh k cos k = 0, solved as cos k + sech k = 0.
// Free-free:  1 - cosh m cos m = 0, solved as cos m - sech m = 0 (m > 0).
// Divided by cosh, both are O(1) and well conditioned for any j: the root sits within
// arcsin(sech k) < 2 e^{-k} of the asymptote (2j - 1) pi / 2 (cantilever) resp.
// (2j + 1) pi / 2 (free-free), and the function is monotone on the bracket
// [asymptote - pi/4, asymptote + pi/4], which bisection shrinks to adjacent doubles.
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "modes/mode_shapes.hpp"

namespace dsdsa::modes {
namespace {

constexpr double kPi = std::numbers::pi;

double sech(double x) { return 1.0 / std::cosh(x); }  // cosh overflow gives 0: fine

/// Bisection of f on [lo, hi] (f(lo), f(hi) of opposite signs) down to adjacent
/// doubles; returns the end point with the smaller |f|.
template <class F>
double bisect(F f, double lo, double hi) {
  double flo = f(lo);
  double fhi = f(hi);
  if (flo == 0.0) return lo;
  if (fhi == 0.0) return hi;
  if ((flo > 0.0) == (fhi > 0.0)) throw std::logic_error("modes: root not bracketed");
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;  // lo and hi are adjacent doubles
    const double fmid = f(mid);
    if (fmid == 0.0) return mid;
    if ((fmid > 0.0) == (flo > 0.0)) {
      lo = mid;
      flo = fmid;
    } else {
      hi = mid;
      fhi = fmid;
    }
  }
  return std::abs(flo) <= std::abs(fhi) ? lo : hi;
}

double solveCantilever(int j) {
  const double a = (2 * j - 1) * kPi / 2;
  return bisect([](double k) { return std::cos(k) + sech(k); }, a - kPi / 4, a + kPi / 4);
}

double solveFreeFree(int j) {
  const double a = (2 * j + 1) * kPi / 2;
  return bisect([](double m) { return std::cos(m) - sech(m); }, a - kPi / 4, a + kPi / 4);
}

// Roots are asked for at every quadrature node: keep the first ones (computed once,
// thread-safe static initialisation); higher ones are solved on demand.
constexpr int kCached = 64;

template <double (*Solve)(int)>
const std::array<double, kCached>& table() {
  static const std::array<double, kCached> t = [] {
    std::array<double, kCached> r{};
    for (int j = 1; j <= kCached; ++j) r[j - 1] = Solve(j);
    return r;
  }();
  return t;
}

void checkIndex(int j, const char* what) {
  if (j < 1)
    throw std::invalid_argument(std::string(what) + ": mode number must be >= 1, got " +
                                std::to_string(j));
}

}  // namespace

double cantileverRoot(int j) {
  checkIndex(j, "cantileverRoot");
  return j <= kCached ? table<solveCantilever>()[j - 1] : solveCantilever(j);
}

double freeFreeRoot(int j) {
  checkIndex(j, "freeFreeRoot");
  return j <= kCached ? table<solveFreeFree>()[j - 1] : solveFreeFree(j);
}

}  // namespace dsdsa::modes
