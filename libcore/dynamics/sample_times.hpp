#pragma once
// The increasing true anomalies a run is sampled at, given by a rule k -> theta_k instead of
// stored: a run of 10^7 rows needs no memory that grows with its length (the rows stream
// out as they come). A short list given as a vector is held as one.
#include <cstddef>
#include <functional>
#include <iterator>
#include <memory>
#include <utility>
#include <vector>

namespace dsdsa::dynamics {

class SampleTimes {
 public:
  SampleTimes() = default;
  /// `count` values, the k-th at(k); at must be increasing in k.
  SampleTimes(std::size_t count, std::function<double(std::size_t)> at)
      : count_(count), at_(std::move(at)) {}
  /// The values of a list (tests, short runs): implicit, like the vector it replaces.
  SampleTimes(std::vector<double> values)  // NOLINT(google-explicit-constructor)
      : count_(values.size()) {
    auto held = std::make_shared<const std::vector<double>>(std::move(values));
    at_ = [held](std::size_t k) { return (*held)[k]; };
  }
  SampleTimes(std::initializer_list<double> values) : SampleTimes(std::vector<double>(values)) {}

  std::size_t size() const { return count_; }
  bool empty() const { return count_ == 0; }
  double operator[](std::size_t k) const { return at_(k); }
  double front() const { return at_(0); }
  double back() const { return at_(count_ - 1); }
  std::vector<double> toVector() const {
    std::vector<double> v;
    v.reserve(count_);
    for (std::size_t k = 0; k < count_; ++k) v.push_back(at_(k));
    return v;
  }

  /// The first index whose value is >= theta (size() when none): a binary search.
  std::size_t lowerBound(double theta) const {
    std::size_t lo = 0, hi = count_;
    while (lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if (at_(mid) < theta)
        lo = mid + 1;
      else
        hi = mid;
    }
    return lo;
  }

  /// A random-access iterator over the values (for Boost.Odeint's integrate_times).
  class iterator {
   public:
    using iterator_category = std::random_access_iterator_tag;
    using value_type = double;
    using difference_type = std::ptrdiff_t;
    using pointer = const double*;
    using reference = double;
    iterator() = default;
    iterator(const SampleTimes* s, std::size_t k) : s_(s), k_(k) {}
    double operator*() const { return (*s_)[k_]; }
    iterator& operator++() {
      ++k_;
      return *this;
    }
    iterator operator++(int) {
      iterator old = *this;
      ++k_;
      return old;
    }
    iterator& operator--() {
      --k_;
      return *this;
    }
    iterator operator--(int) {
      iterator old = *this;
      --k_;
      return old;
    }
    iterator& operator+=(difference_type d) {
      k_ = static_cast<std::size_t>(static_cast<difference_type>(k_) + d);
      return *this;
    }
    iterator& operator-=(difference_type d) { return *this += -d; }
    friend iterator operator+(iterator it, difference_type d) { return it += d; }
    friend iterator operator+(difference_type d, iterator it) { return it += d; }
    friend iterator operator-(iterator it, difference_type d) { return it -= d; }
    friend difference_type operator-(const iterator& a, const iterator& b) {
      return static_cast<difference_type>(a.k_) - static_cast<difference_type>(b.k_);
    }
    double operator[](difference_type d) const { return *(*this + d); }
    bool operator==(const iterator& o) const { return k_ == o.k_; }
    bool operator!=(const iterator& o) const { return k_ != o.k_; }
    bool operator<(const iterator& o) const { return k_ < o.k_; }
    bool operator>(const iterator& o) const { return k_ > o.k_; }
    bool operator<=(const iterator& o) const { return k_ <= o.k_; }
    bool operator>=(const iterator& o) const { return k_ >= o.k_; }

   private:
    const SampleTimes* s_ = nullptr;
    std::size_t k_ = 0;
  };
  iterator begin() const { return {this, 0}; }
  iterator end() const { return {this, count_}; }

 private:
  std::size_t count_ = 0;
  std::function<double(std::size_t)> at_;
};

}  // namespace dsdsa::dynamics
