#pragma once
// Odeint's controlled steppers with one more reason to reject a trial step: a stage of a
// too-long step that leaves the admissible set (the equations cannot be evaluated there:
// EvaluationError, e.g. "mass matrix not positive definite" when a retrieval's trial state
// is far outside the solution). The step is then rejected as an error-test failure is,
// with half the step size, and retried; the state stays as it was (Odeint computes the trial
// into its own storage). A step that still fails after kMaxHalvings halvings is a real
// failure and the error propagates. Where no evaluation fails, the steps are Odeint's own,
// to the last digit. Used by integrate.cpp for rkf78 (integrate_times' controlled loop) and
// dopri5 (inside the dense-output stepper); SUNDIALS' methods do the same through the
// right-hand side's recoverable error (arkode_cvode_detail.hpp).
#include <boost/numeric/odeint.hpp>

#include "dsdsa_error.hpp"

namespace dsdsa::dynamics {

template <class Controlled>
class RetryOnInvalidState {
 public:
  using stepper_type = typename Controlled::stepper_type;
  using state_type = typename Controlled::state_type;
  using value_type = typename Controlled::value_type;
  using deriv_type = typename Controlled::deriv_type;
  using time_type = typename Controlled::time_type;
  using stepper_category = typename Controlled::stepper_category;

  /// Halvings of one step before the evaluation error is final (a factor 1e-18).
  static constexpr int kMaxHalvings = 60;

  explicit RetryOnInvalidState(const Controlled& inner) : inner_(inner) {}

  /// The explicit (non-FSAL) form: integrate_times' controlled loop calls it.
  template <class System>
  boost::numeric::odeint::controlled_step_result try_step(System system, state_type& x,
                                                          time_type& t, time_type& dt) {
    return guarded(dt, [&] { return inner_.try_step(system, x, t, dt); });
  }
  /// The FSAL form: the dense-output stepper's do_step calls it (`out` is separate storage).
  template <class System>
  boost::numeric::odeint::controlled_step_result try_step(System system, const state_type& in,
                                                          const deriv_type& dxdt_in, time_type& t,
                                                          state_type& out, deriv_type& dxdt_out,
                                                          time_type& dt) {
    return guarded(dt, [&] { return inner_.try_step(system, in, dxdt_in, t, out, dxdt_out, dt); });
  }
  stepper_type& stepper() { return inner_.stepper(); }
  const stepper_type& stepper() const { return inner_.stepper(); }

 private:
  Controlled inner_;
  int halvings_ = 0;  ///< consecutive rejections for an invalid trial state

  template <class Step>
  boost::numeric::odeint::controlled_step_result guarded(time_type& dt, Step step) {
    try {
      const auto result = step();
      halvings_ = 0;
      return result;
    } catch (const EvaluationError&) {
      if (++halvings_ > kMaxHalvings) throw;
      dt *= 0.5;
      return boost::numeric::odeint::fail;
    }
  }
};

}  // namespace dsdsa::dynamics
