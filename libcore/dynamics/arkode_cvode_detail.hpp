#pragma once
// What cvode_bdf.cpp and arkode_erk.cpp share: the SUNDIALS context and vectors owned
// (freed on every path, exceptions included), and the right-hand side called from C with
// the C++ exception kept for rethrowing once the solver has returned.
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "dsdsa_error.hpp"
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
  std::string solver_message;  ///< SUNDIALS' last error message (not printed: see errors)

  /// SUNDIALS' error handler (CVodeSetErrHandlerFn, ERKStepSetErrHandlerFn): keeps the
  /// message for the exception instead of printing "[CVODE ERROR] ..." on stderr, so that a
  /// tool's failure stays one line.
  static void errors(int, const char* module, const char* function, char* msg, void* user) {
    static_cast<Callback*>(user)->solver_message = std::string(module ? module : "") + " " +
                                                   (function ? function : "") + ": " +
                                                   (msg ? msg : "");
  }

  /// SUNDIALS' right-hand-side signature: 0 on success; 1 (recoverable: the solver retries
  /// with a shorter step) when the equations cannot be evaluated at a trial state (a stage
  /// of a too-long step far outside the solution: mass matrix not positive definite); -1
  /// (unrecoverable) after any other throw. When the solver gives up, the last error is
  /// rethrown.
  static int rhs(double theta, N_Vector x, N_Vector dxdt, void* user) {
    auto* self = static_cast<Callback*>(user);
    try {
      self->problem->rhs(theta, N_VGetArrayPointer(x), N_VGetArrayPointer(dxdt));
      self->error = nullptr;  // recovered
      return 0;
    } catch (const EvaluationError&) {
      self->error = std::current_exception();
      return 1;
    } catch (...) {
      self->error = std::current_exception();
      return -1;
    }
  }
  /// After a failed solver call: rethrows the callback's exception, else reports `what`
  /// (with SUNDIALS' message).
  [[noreturn]] void fail(const std::string& what) const {
    if (error) std::rethrow_exception(error);
    throw std::runtime_error(solver_message.empty() ? what : what + " (" + solver_message + ")");
  }
};

/// A SUNDIALS return flag's name (`name` returns a malloc'd string the caller frees).
inline std::string flagName(char* (*name)(long), int flag) {
  char* n = name(flag);
  std::string s = n ? n : "unknown flag";
  std::free(n);
  return s;
}

/// Throws (the callback's exception, else CVODE's message) when a CVODE call failed.
inline void checkCvode(int flag, const char* call, const Callback& cb) {
  if (flag < 0)
    cb.fail(std::string("CVODE ") + call + ": " + flagName(CVodeGetReturnFlagName, flag));
}

/// CVODE's memory, matrix, linear and nonlinear solvers, freed on every path.
struct CvodeOwned {
  void* mem = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  SUNNonlinearSolver NLS = nullptr;
  CvodeOwned() = default;
  CvodeOwned(const CvodeOwned&) = delete;
  CvodeOwned& operator=(const CvodeOwned&) = delete;
  ~CvodeOwned() {
    CVodeFree(&mem);
    if (NLS) SUNNonlinSolFree(NLS);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
  }
};

}  // namespace dsdsa::dynamics::detail
