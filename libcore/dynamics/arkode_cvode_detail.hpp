#pragma once
// What cvode_bdf.cpp and arkode_erk.cpp share: the SUNDIALS context and vectors owned
// (freed on every path, exceptions included), and the right-hand side called from C with
// the C++ exception kept for rethrowing once the solver has returned.
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "dynamics/arkode_cvode.hpp"

namespace dsdsa::dynamics::detail {

class SundialsContext {
 public:
  SundialsContext() {
    if (SUNContext_Create(nullptr, &ctx_) != 0)
      throw std::runtime_error("SUNContext_Create failed");
  }
  ~SundialsContext() { SUNContext_Free(&ctx_); }
  SundialsContext(const SundialsContext&) = delete;
  SundialsContext& operator=(const SundialsContext&) = delete;
  SUNContext get() const { return ctx_; }

 private:
  SUNContext ctx_ = nullptr;
};

class SerialVector {
 public:
  SerialVector(const std::vector<double>& values, SUNContext ctx)
      : v_(N_VNew_Serial(static_cast<sunindextype>(values.size()), ctx)) {
    if (!v_) throw std::runtime_error("N_VNew_Serial failed");
    std::copy(values.begin(), values.end(), N_VGetArrayPointer(v_));
  }
  ~SerialVector() { N_VDestroy(v_); }
  SerialVector(const SerialVector&) = delete;
  SerialVector& operator=(const SerialVector&) = delete;
  N_Vector get() const { return v_; }
  const double* data() const { return N_VGetArrayPointer(v_); }
  void copyTo(std::vector<double>& x) const { x.assign(data(), data() + x.size()); }

 private:
  N_Vector v_;
};

/// The user data of the C callbacks: the problem and the first exception it threw.
struct Callback {
  const SegmentProblem* problem;
  std::exception_ptr error;

  /// SUNDIALS' right-hand-side signature: 0 on success, -1 (unrecoverable) after a throw.
  static int rhs(double theta, N_Vector x, N_Vector dxdt, void* user) {
    auto* self = static_cast<Callback*>(user);
    try {
      self->problem->rhs(theta, N_VGetArrayPointer(x), N_VGetArrayPointer(dxdt));
      return 0;
    } catch (...) {
      self->error = std::current_exception();
      return -1;
    }
  }
  /// After a failed solver call: rethrows the callback's exception, else reports `what`.
  [[noreturn]] void fail(const std::string& what) const {
    if (error) std::rethrow_exception(error);
    throw std::runtime_error(what);
  }
};

}  // namespace dsdsa::dynamics::detail
