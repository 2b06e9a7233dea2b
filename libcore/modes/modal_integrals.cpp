// Modal integrals over [0, 1] (docs/model.md section 2; thesis eq. 3.9 gives int phi_1 = 0.7830
// and int xi phi_1 = 0.5688) by Gauss-Legendre quadrature of order quadratureOrderFor.
#include "modes/modal_integrals.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "modes/mode_shapes.hpp"
#include "modes/quadrature.hpp"

namespace dsdsa::modes {
namespace {

void checkCount(int n, const char* what) {
  if (n < 0)
    throw std::invalid_argument(std::string(what) + ": number of shapes must be >= 0, got " +
                                std::to_string(n));
}

/// Shapes sampled at the nodes: f(q, i), d1, d2 (q node, i shape), and the weights.
struct Samples {
  Eigen::VectorXd x, w;
  Eigen::MatrixXd f, d1, d2;
};

template <class Shape>
Samples sample(int n, int order, Shape shape) {
  const QuadratureRule rule = gaussLegendre(order);
  Samples s;
  s.x = Eigen::Map<const Eigen::VectorXd>(rule.nodes.data(), order);
  s.w = Eigen::Map<const Eigen::VectorXd>(rule.weights.data(), order);
  s.f.resize(order, n);
  s.d1.resize(order, n);
  s.d2.resize(order, n);
  for (int q = 0; q < order; ++q) {
    for (int i = 0; i < n; ++i) {
      const ShapeValue v = shape(i, s.x(q));
      s.f(q, i) = v.f;
      s.d1(q, i) = v.d1;
      s.d2(q, i) = v.d2;
    }
  }
  return s;
}

/// int a_i b_j = sum_q w_q a(q, i) b(q, j).
Eigen::MatrixXd gram(const Eigen::MatrixXd& a, const Eigen::VectorXd& w, const Eigen::MatrixXd& b) {
  return a.transpose() * w.asDiagonal() * b;
}

Eigen::MatrixXd symmetric(const Eigen::MatrixXd& m) { return 0.5 * (m + m.transpose()); }

}  // namespace

CantileverIntegrals cantileverIntegrals(int n, int order) {
  checkCount(n, "cantileverIntegrals");
  const Samples s = sample(n, order, [](int i, double x) { return cantilever(i + 1, x); });
  CantileverIntegrals r;
  r.phi = s.f.transpose() * s.w;
  r.xi_phi = s.f.transpose() * s.w.cwiseProduct(s.x);
  r.phi_phi = symmetric(gram(s.f, s.w, s.f));
  r.d1_d1 = symmetric(gram(s.d1, s.w, s.d1));
  r.d2_d2 = symmetric(gram(s.d2, s.w, s.d2));
  r.xi_d1_phi = gram(s.d1, s.w.cwiseProduct(s.x), s.f);  // (i, j): int xi phi_i' phi_j
  return r;
}

CantileverIntegrals cantileverIntegrals(int n) {
  return cantileverIntegrals(n, quadratureOrderFor(n));
}

FreeFreeIntegrals freeFreeIntegrals(int n, int order) {
  checkCount(n, "freeFreeIntegrals");
  const Samples s = sample(n, order, [](int k, double x) { return freeFree(k, x); });
  FreeFreeIntegrals r;
  r.psi = s.f.transpose() * s.w;
  r.psi_psi = symmetric(gram(s.f, s.w, s.f));
  r.d1_d1 = symmetric(gram(s.d1, s.w, s.d1));
  r.d2_d2 = symmetric(gram(s.d2, s.w, s.d2));
  return r;
}

// Free-free index k has wavenumber m_{k-1} ~ (2k - 1) pi / 2, that of cantilever mode k:
// shapes 0..n-1 need the order of cantilever mode n - 1.
FreeFreeIntegrals freeFreeIntegrals(int n) {
  return freeFreeIntegrals(n, quadratureOrderFor(std::max(n - 1, 0)));
}

}  // namespace dsdsa::modes
