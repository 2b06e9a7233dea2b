#pragma once
// A forward dual number a + b eps (eps^2 = 0) over any scalar T. Used on top of
// Eigen's AutoDiffScalar to take one directional derivative of the gradient of the
// Lagrangian: along (q', q'' = 0, theta = 1) it gives d/dtheta (dL/dq') without q''.
#include <cmath>

namespace dsdsa::dynamics {

/// atan2 of the value part (overloaded for Eigen's AD scalar in scalar.hpp, whose Eigen
/// atan2 would return a heap-allocated dynamic-size derivative).
inline double atan2Value(double y, double x) { return std::atan2(y, x); }
template <class T>
T atan2Value(const T& y, const T& x) {
  using std::atan2;
  return atan2(y, x);
}

template <class T>
struct Dual {
  T a;  ///< value
  T b;  ///< directional derivative
  Dual() : a(0.0), b(0.0) {}
  Dual(double v) : a(v), b(0.0) {}  // NOLINT: implicit from constants, like a scalar
  Dual(const T& v, const T& d) : a(v), b(d) {}

  Dual& operator+=(const Dual& o) {
    a += o.a;
    b += o.b;
    return *this;
  }
  Dual& operator-=(const Dual& o) {
    a -= o.a;
    b -= o.b;
    return *this;
  }
  Dual& operator*=(const Dual& o) {
    b = b * o.a + a * o.b;
    a *= o.a;
    return *this;
  }
  Dual& operator/=(const Dual& o) {
    *this = *this / o;
    return *this;
  }
  Dual operator-() const { return Dual(-a, -b); }

  friend Dual operator+(const Dual& x, const Dual& y) { return Dual(x.a + y.a, x.b + y.b); }
  friend Dual operator-(const Dual& x, const Dual& y) { return Dual(x.a - y.a, x.b - y.b); }
  friend Dual operator*(const Dual& x, const Dual& y) {
    return Dual(x.a * y.a, x.a * y.b + x.b * y.a);
  }
  friend Dual operator/(const Dual& x, const Dual& y) {
    const T inv = 1.0 / y.a;
    const T q = x.a * inv;
    return Dual(q, (x.b - q * y.b) * inv);
  }
  friend Dual operator+(const Dual& x, double y) { return Dual(x.a + y, x.b); }
  friend Dual operator+(double y, const Dual& x) { return Dual(x.a + y, x.b); }
  friend Dual operator-(const Dual& x, double y) { return Dual(x.a - y, x.b); }
  friend Dual operator-(double y, const Dual& x) { return Dual(y - x.a, -x.b); }
  friend Dual operator*(const Dual& x, double y) { return Dual(x.a * y, x.b * y); }
  friend Dual operator*(double y, const Dual& x) { return Dual(x.a * y, x.b * y); }
  friend Dual operator/(const Dual& x, double y) { return Dual(x.a / y, x.b / y); }
  friend Dual operator/(double y, const Dual& x) {
    const T inv = 1.0 / x.a;
    return Dual(y * inv, -y * x.b * inv * inv);
  }

  friend Dual sin(const Dual& x) {
    using std::cos;
    using std::sin;
    return Dual(sin(x.a), cos(x.a) * x.b);
  }
  friend Dual cos(const Dual& x) {
    using std::cos;
    using std::sin;
    return Dual(cos(x.a), -sin(x.a) * x.b);
  }
  friend Dual sqrt(const Dual& x) {
    using std::sqrt;
    const T r = sqrt(x.a);
    return Dual(r, x.b / (2.0 * r));
  }
  friend Dual atan2(const Dual& y, const Dual& x) {
    const T r2 = x.a * x.a + y.a * y.a;
    return Dual(atan2Value(y.a, x.a), (x.a * y.b - y.a * x.b) / r2);
  }
};

}  // namespace dsdsa::dynamics
