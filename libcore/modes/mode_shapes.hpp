#pragma once
// Assumed-mode functions of docs/model.md section 2.
//
// Cantilever (clamped at xi = 0, free at xi = 1), thesis normalisation:
//   phi_j(xi) = cosh(k xi) - cos(k xi) - s_j (sinh(k xi) - sin(k xi)),
//   s_j = (cosh k + cos k) / (sinh k + sin k), 1 + cosh k cos k = 0,
// so that int_0^1 phi_i phi_j = delta_ij and phi_j(1) = 2 (-1)^(j+1).
//
// Free-free across a width (eta in [0, 1]): index 0 is the rigid translation (1),
// index 1 the rigid rotation sqrt(3) (2 eta - 1), index k >= 2 the elastic free-free
// mode k - 1 (roots of 1 - cosh m cos m = 0), all with int_0^1 psi^2 = 1.
//
// Every evaluation returns the value and the first three derivatives with respect to
// the nondimensional coordinate, computed with decaying exponentials so that high
// modes keep their digits.

namespace dsdsa::modes {

/// Value and derivatives d/dxi, d2/dxi2, d3/dxi3 of a shape function.
struct ShapeValue {
  double f = 0.0;
  double d1 = 0.0;
  double d2 = 0.0;
  double d3 = 0.0;
};

/// k_j, root j >= 1 of 1 + cosh k cos k = 0 (k_1 = 1.8751...). Found by bracketing.
double cantileverRoot(int j);
/// m_j, root j >= 1 of 1 - cosh m cos m = 0, m > 0 (m_1 = 4.7300...). Found by bracketing.
double freeFreeRoot(int j);

/// s_j = (cosh k + cos k) / (sinh k + sin k) of cantilever mode j >= 1.
double cantileverRatio(int j);

/// Cantilever mode j >= 1 at xi in [0, 1].
ShapeValue cantilever(int j, double xi);
/// Free-free shape k >= 0 (0, 1: rigid; k >= 2: elastic mode k - 1) at eta in [0, 1].
ShapeValue freeFree(int k, double eta);

/// Plate shape phi_j(xi) psi_k(eta): value and the partial derivatives the
/// Kirchhoff strain energy needs (with respect to the nondimensional xi and eta).
struct PlateShapeValue {
  double w = 0.0;
  double w_xi = 0.0;
  double w_eta = 0.0;
  double w_xixi = 0.0;
  double w_etaeta = 0.0;
  double w_xieta = 0.0;
};
PlateShapeValue plate(int j, int k, double xi, double eta);

}  // namespace dsdsa::modes
