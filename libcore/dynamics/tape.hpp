#pragma once
// Reverse-mode automatic differentiation over dual numbers (forward over reverse), for the
// right-hand side of the assembled route (equations.cpp). Every operation on a TapeScalar
// computes its value as a Dual<double> (value and derivative along the direction
// (q', q'' = 0, theta = 1)) and records on a Tape its operands and its partial derivatives,
// themselves Dual<double>. One reverse sweep from L then gives, for every input x,
// dL/dx and its derivative along the direction: for x = q'_i the momentum dL/dq'_i and
// d/dtheta (dL/dq'_i), for x = q_i the force term dL/dq_i (docs/model.md section 3). The cost
// is a few times that of one evaluation of L, whatever the number of coordinates (the
// forward Dual<Jet<2n>> carried 2n derivatives through every operation). The tape keeps its
// capacity from one evaluation to the next: no allocation after the first.
#include <cmath>
#include <vector>

#include "dynamics/dual.hpp"
#include "dynamics/scalar.hpp"

namespace dsdsa::dynamics {

/// The recorded operations: node i has the edges ends_[i - 1] .. ends_[i] - 1 (an input
/// none), edge e the operand parent_[e] and the partial derivative partial_[e] of the node
/// with respect to it (two arrays: the reverse sweep streams through both). An operation of
/// many operands (a dot product, a Gram form) is one node.
class Tape {
 public:
  /// Forgets the recorded operations (keeps the storage).
  void clear() {
    n_edges_ = 0;
    n_nodes_ = 0;
  }
  /// An input: a node without operands.
  int input() { return close(); }
  /// Adds an operand to the operation being recorded.
  [[gnu::always_inline]] void edge(int parent, const Dual<double>& partial) {
    if (n_edges_ == edge_capacity_) growEdges();
    parent_[n_edges_] = parent;
    partial_[n_edges_] = partial;
    ++n_edges_;
  }
  /// Ends the operation being recorded (its edges since the last close): its index.
  [[gnu::always_inline]] int close() {
    if (n_nodes_ == node_capacity_) growNodes();
    ends_[n_nodes_] = static_cast<int>(n_edges_);
    return static_cast<int>(n_nodes_++);
  }
  /// Reverse sweep: the adjoints d output / d node of every node (adjoint(i)).
  void reverse(int output) {
    adjoint_.assign(n_nodes_, Dual<double>(0.0));
    if (output < 0) return;
    adjoint_[static_cast<size_t>(output)] = Dual<double>(1.0);
    // The adjoints as pairs (a, b) in one SSE register (GCC vector extension):
    //   adj(parent) += d.a (a, b) + d.b (0, a),
    // the same operations in the same order as the scalar p.a += d.a a, p.b += d.a b + d.b a.
    using Pair = double __attribute__((vector_size(16), may_alias, aligned(8)));
    static_assert(sizeof(Pair) == sizeof(Dual<double>));
    auto* adj = reinterpret_cast<Pair*>(adjoint_.data());
    const int* parent = parent_.data();
    const Dual<double>* partial = partial_.data();
    const int* ends = ends_.data();
    int end = ends[output];
    for (int i = output; i > 0; --i) {
      const int begin = ends[i - 1];
      const Pair a = adj[i];
      if (a[0] != 0.0 || a[1] != 0.0) {
        const Pair a0 = {0.0, a[0]};
        const Dual<double>* d = partial + begin;
        for (const int *p = parent + begin, *p_end = parent + end; p != p_end; ++p, ++d)
          adj[*p] += (d->a * a + d->b * a0);
      }
      end = begin;
    }
  }
  const Dual<double>& adjoint(int i) const { return adjoint_[static_cast<size_t>(i)]; }
  size_t size() const { return n_nodes_; }
  size_t edgeCount() const { return n_edges_; }

 private:
  [[gnu::noinline]] void growEdges() {
    edge_capacity_ = 2 * edge_capacity_ + 256;
    parent_.resize(edge_capacity_);
    partial_.resize(edge_capacity_);
  }
  [[gnu::noinline]] void growNodes() {
    node_capacity_ = 2 * node_capacity_ + 256;
    ends_.resize(node_capacity_);
  }
  std::vector<int> parent_;
  std::vector<Dual<double>> partial_;
  std::vector<int> ends_;
  // size_t, not int: the stores of the int parents and ends cannot alias them, so that the
  // counters stay in registers through an operation's edges.
  size_t n_edges_ = 0, n_nodes_ = 0;
  size_t edge_capacity_ = 0, node_capacity_ = 0;
  std::vector<Dual<double>> adjoint_;
};

/// A scalar whose operations are recorded on a tape: its value (a Dual<double>) and its
/// node (-1 for a constant, which records nothing). The result of an operation goes on the
/// tape of its operands.
struct TapeScalar {
  using D1 = Dual<double>;
  D1 v;
  int i = -1;
  Tape* tape = nullptr;

  TapeScalar() : v(0.0) {}
  TapeScalar(double x) : v(x) {}     // NOLINT: implicit from constants, like a scalar
  TapeScalar(const D1& x) : v(x) {}  // NOLINT: a constant with a directional derivative
  TapeScalar(const D1& x, int index, Tape* t) : v(x), i(index), tape(t) {}

  /// The result of a one-operand operation with partial derivative d.
  [[gnu::always_inline]] static TapeScalar unary(const D1& value, const TapeScalar& x,
                                                 const D1& d) {
    if (x.i < 0) return TapeScalar(value);
    x.tape->edge(x.i, d);
    return TapeScalar(value, x.tape->close(), x.tape);
  }
  /// The result of a two-operand operation with partial derivatives dx, dy.
  [[gnu::always_inline]] static TapeScalar binary(const D1& value, const TapeScalar& x,
                                                  const D1& dx, const TapeScalar& y, const D1& dy) {
    if (x.i < 0) return unary(value, y, dy);
    if (y.i < 0) return unary(value, x, dx);
    x.tape->edge(x.i, dx);
    x.tape->edge(y.i, dy);
    return TapeScalar(value, x.tape->close(), x.tape);
  }

  TapeScalar& operator+=(const TapeScalar& o) { return *this = *this + o; }
  TapeScalar& operator-=(const TapeScalar& o) { return *this = *this - o; }
  TapeScalar& operator*=(const TapeScalar& o) { return *this = *this * o; }
  TapeScalar& operator/=(const TapeScalar& o) { return *this = *this / o; }
  TapeScalar operator-() const { return unary(-v, *this, D1(-1.0)); }

  // A sum with a constant operand has the adjoint of the other (its node, a new value).
  [[gnu::always_inline]] friend TapeScalar operator+(const TapeScalar& x, const TapeScalar& y) {
    if (x.i < 0) return TapeScalar(x.v + y.v, y.i, y.tape);
    if (y.i < 0) return TapeScalar(x.v + y.v, x.i, x.tape);
    return binary(x.v + y.v, x, D1(1.0), y, D1(1.0));
  }
  [[gnu::always_inline]] friend TapeScalar operator-(const TapeScalar& x, const TapeScalar& y) {
    if (y.i < 0) return TapeScalar(x.v - y.v, x.i, x.tape);
    return binary(x.v - y.v, x, D1(1.0), y, D1(-1.0));
  }
  [[gnu::always_inline]] friend TapeScalar operator*(const TapeScalar& x, const TapeScalar& y) {
    return binary(x.v * y.v, x, y.v, y, x.v);
  }
  friend TapeScalar operator/(const TapeScalar& x, const TapeScalar& y) {
    const D1 inv = 1.0 / y.v;
    const D1 q = x.v * inv;
    return binary(q, x, inv, y, -q * inv);
  }
  // With a constant: x + c has the adjoint of x (the same node, a new value).
  friend TapeScalar operator+(const TapeScalar& x, double c) {
    return TapeScalar(x.v + c, x.i, x.tape);
  }
  friend TapeScalar operator+(double c, const TapeScalar& x) {
    return TapeScalar(x.v + c, x.i, x.tape);
  }
  friend TapeScalar operator-(const TapeScalar& x, double c) {
    return TapeScalar(x.v - c, x.i, x.tape);
  }
  friend TapeScalar operator-(double c, const TapeScalar& x) { return unary(c - x.v, x, D1(-1.0)); }
  [[gnu::always_inline]] friend TapeScalar operator*(const TapeScalar& x, double c) {
    return unary(x.v * c, x, D1(c));
  }
  [[gnu::always_inline]] friend TapeScalar operator*(double c, const TapeScalar& x) {
    return unary(x.v * c, x, D1(c));
  }
  friend TapeScalar operator/(const TapeScalar& x, double c) {
    return unary(x.v / c, x, D1(1.0 / c));
  }
  friend TapeScalar operator/(double c, const TapeScalar& x) {
    const D1 inv = 1.0 / x.v;
    return unary(c * inv, x, -c * inv * inv);
  }

  friend TapeScalar sin(const TapeScalar& x) { return unary(sin(x.v), x, cos(x.v)); }
  friend TapeScalar cos(const TapeScalar& x) { return unary(cos(x.v), x, -sin(x.v)); }
  friend TapeScalar sqrt(const TapeScalar& x) {
    const D1 r = sqrt(x.v);
    return unary(r, x, 0.5 / r);
  }
  friend TapeScalar atan2(const TapeScalar& y, const TapeScalar& x) {
    const D1 r2 = x.v * x.v + y.v * y.v;
    return binary(atan2(y.v, x.v), y, x.v / r2, x, -y.v / r2);
  }
};

inline double scalarValue(const TapeScalar& x) { return x.v.a; }

/// A sum of terms c x and x y recorded as one operation (one node, an edge per operand).
/// Its operands must all exist before the first term is added: no other operation may be
/// recorded between the first term and result().
class TapeSum {
 public:
  using D1 = Dual<double>;
  /// + c x (nothing for c = 0: products by constant matrices skip their zeros)
  void add(double c, const TapeScalar& x) {
    if (c == 0.0) return;
    value_ += c * x.v;
    edge(x, D1(c));
  }
  /// + x y
  void addProduct(const TapeScalar& x, const TapeScalar& y) {
    value_ += x.v * y.v;
    edge(x, y.v);
    edge(y, x.v);
  }
  /// - x y
  void subProduct(const TapeScalar& x, const TapeScalar& y) {
    value_ -= x.v * y.v;
    edge(x, -y.v);
    edge(y, -x.v);
  }
  /// d (the result) / d x += d, the value unchanged (for a term already counted)
  void addPartial(const TapeScalar& x, const D1& d) { edge(x, d); }
  /// + x d for d depending on theta alone
  void addScaled(const TapeScalar& x, const D1& d) {
    value_ += x.v * d;
    edge(x, d);
  }
  /// The operation with this value (for a function whose partials were added).
  [[gnu::always_inline]] TapeScalar resultWithValue(const D1& value) const {
    if (!tape_) return TapeScalar(value);
    return TapeScalar(value, tape_->close(), tape_);
  }
  [[gnu::always_inline]] TapeScalar result() const {
    if (!tape_) return TapeScalar(value_);
    return TapeScalar(value_, tape_->close(), tape_);
  }

 private:
  [[gnu::always_inline]] void edge(const TapeScalar& x, const D1& d) {
    if (x.i < 0) return;
    tape_ = x.tape;
    tape_->edge(x.i, d);
  }
  D1 value_{0.0};
  Tape* tape_ = nullptr;
};

/// What depends on theta alone is a constant on the tape (no node): its Dual<double> value.
template <>
struct ThetaScalarOf<TapeScalar> {
  using type = Dual<double>;
  static const Dual<double>& part(const TapeScalar& x) { return x.v; }
  static TapeScalar lift(const Dual<double>& x) { return TapeScalar(x); }
};

}  // namespace dsdsa::dynamics
