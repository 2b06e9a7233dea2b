// ARKODE's explicit Runge-Kutta-Fehlberg 7(8) (13 stages; the step advances the 8th-order
// solution) with ARKODE's Hermite interpolant at the samples, so that output samples do not
// end steps (Odeint's rkf78 has no dense output: every sample there ends a step).
#include <arkode/arkode_erkstep.h>

#include "dynamics/arkode_cvode.hpp"
#include "dynamics/arkode_cvode_detail.hpp"

namespace dsdsa::dynamics {
namespace {

struct ErkOwned {
  void* mem = nullptr;
  ~ErkOwned() { ERKStepFree(&mem); }
};

void check(int flag, const char* call, const detail::Callback& cb) {
  if (flag < 0)
    cb.fail(std::string("ARKODE ") + call + ": " +
            detail::flagName(ERKStepGetReturnFlagName, flag));
}

}  // namespace

void integrateErk8Arkode(const SegmentProblem& p, std::vector<double>& x, const SampleTimes& times,
                         const std::function<void(const std::vector<double>&, double)>& observe) {
  observe(x, times.front());
  if (times.size() < 2) return;
  detail::SundialsContext ctx;
  detail::SerialVector y(x, ctx.get()), atol(p.atol, ctx.get());
  detail::Callback cb{&p, nullptr, {}};
  ErkOwned o;
  o.mem = ERKStepCreate(&detail::Callback::rhs, times.front(), y.get(), ctx.get());
  if (!o.mem) throw std::runtime_error("ERKStepCreate failed");
  check(ERKStepSetUserData(o.mem, &cb), "ERKStepSetUserData", cb);
  check(ERKStepSetErrHandlerFn(o.mem, &detail::Callback::errors, &cb), "ERKStepSetErrHandlerFn",
        cb);
  check(ERKStepSetTableNum(o.mem, ARKODE_FEHLBERG_13_7_8), "ERKStepSetTableNum", cb);
  check(ERKStepSVtolerances(o.mem, p.rtol, atol.get()), "ERKStepSVtolerances", cb);
  check(ERKStepSetMaxNumSteps(o.mem, -1), "ERKStepSetMaxNumSteps", cb);  // no limit
  check(ERKStepSetStopTime(o.mem, times.back()), "ERKStepSetStopTime", cb);
  for (size_t k = 1; k < times.size(); ++k) {
    double reached = times[k - 1];
    check(ERKStepEvolve(o.mem, times[k], y.get(), &reached, ARK_NORMAL), "ERKStepEvolve", cb);
    y.copyTo(x);
    observe(x, times[k]);
  }
}

}  // namespace dsdsa::dynamics
