#pragma once
// Minimal 3-vectors and 3x3 matrices over any scalar (the AD types need no Eigen
// NumTraits this way). Row-major matrices; M * v and M^T * v.
#include <array>

#include "model/bryant.hpp"

namespace dsdsa::dynamics {

template <class S>
struct V3 {
  S x{0.0}, y{0.0}, z{0.0};
  V3() = default;
  V3(S a, S b, S c) : x(std::move(a)), y(std::move(b)), z(std::move(c)) {}
  const S& operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
  S& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
  friend V3 operator+(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend V3 operator-(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend V3 operator*(const S& s, const V3& a) { return {s * a.x, s * a.y, s * a.z}; }
  V3& operator+=(const V3& b) {
    x += b.x;
    y += b.y;
    z += b.z;
    return *this;
  }
};

template <class S>
V3<S> scale(double s, const V3<S>& a) {
  return {a.x * s, a.y * s, a.z * s};
}
template <class S>
S dot(const V3<S>& a, const V3<S>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class S>
V3<S> cross(const V3<S>& a, const V3<S>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

template <class S>
struct M3 {
  std::array<S, 9> m;  ///< row-major
  const S& operator()(int r, int c) const { return m[3 * r + c]; }
  S& operator()(int r, int c) { return m[3 * r + c]; }
  V3<S> row(int r) const { return {m[3 * r], m[3 * r + 1], m[3 * r + 2]}; }
  V3<S> col(int c) const { return {m[c], m[3 + c], m[6 + c]}; }
};

template <class S>
V3<S> operator*(const M3<S>& A, const V3<S>& v) {
  return {A(0, 0) * v.x + A(0, 1) * v.y + A(0, 2) * v.z,
          A(1, 0) * v.x + A(1, 1) * v.y + A(1, 2) * v.z,
          A(2, 0) * v.x + A(2, 1) * v.y + A(2, 2) * v.z};
}
template <class S>
M3<S> operator*(const M3<S>& A, const M3<S>& B) {
  M3<S> C;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) C(r, c) = A(r, 0) * B(0, c) + A(r, 1) * B(1, c) + A(r, 2) * B(2, c);
  return C;
}
/// A B and A v for a constant A: the products of M3 * M3 and M3 * V3 without the AD
/// multiplications by constants (the same sums; the values agree to the bit).
template <class S>
M3<S> constTimes(const Eigen::Matrix3d& A, const M3<S>& B) {
  M3<S> C;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) C(r, c) = A(r, 0) * B(0, c) + A(r, 1) * B(1, c) + A(r, 2) * B(2, c);
  return C;
}
template <class S>
V3<S> constTimes(const Eigen::Matrix3d& A, const V3<S>& v) {
  return {A(0, 0) * v.x + A(0, 1) * v.y + A(0, 2) * v.z,
          A(1, 0) * v.x + A(1, 1) * v.y + A(1, 2) * v.z,
          A(2, 0) * v.x + A(2, 1) * v.y + A(2, 2) * v.z};
}

/// a x h for a constant h (the same sums as cross without the AD multiplications).
template <class S>
V3<S> crossConst(const V3<S>& a, const Eigen::Vector3d& h) {
  return {a.y * h.z() - a.z * h.y(), a.z * h.x() - a.x * h.z(), a.x * h.y() - a.y * h.x()};
}

template <class S>
M3<S> transpose(const M3<S>& A) {
  M3<S> T;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) T(r, c) = A(c, r);
  return T;
}

/// Bryant x-y-z passive rotation R3(c) R2(b) R1(a) (model/bryant.hpp: thesis eq. 2.1 with
/// a, b, c = yaw, roll, pitch), for the AD scalar.
template <class S>
M3<S> bryantMatrix(const S& a, const S& b, const S& c) {
  M3<S> A;
  model::fillBryantMatrix(a, b, c, A);
  return A;
}

/// Angular velocity of the rotated frame relative to the original, in rotated-frame
/// components, from the Bryant rates (a', b', c').
template <class S>
V3<S> bryantRate(const S& b, const S& c, const S& ad, const S& bd, const S& cd) {
  using std::cos;
  using std::sin;
  const S cb = cos(b), sb = sin(b), cc = cos(c), sc = sin(c);
  return {ad * cb * cc + bd * sc, -ad * cb * sc + bd * cc, ad * sb + cd};
}

}  // namespace dsdsa::dynamics
