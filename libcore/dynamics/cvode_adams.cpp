// CVODE's variable-order Adams-Moulton methods (orders 1 to 12) with fixed-point
// (functional) iteration: the non-stiff runs at tight tolerances (docs/model.md section 1).
// A step costs about two evaluations of the equations, against 13 for the Fehlberg 7(8)
// pair, and the samples are interpolated (CVODE's Nordsieck history), so they end no
// steps. Measured at rtol 1e-10 (dynamics/method_choice.cpp): Chapter 5 Case 1 over 360
// deg 9.1k evaluations (Odeint rkf78 37k, ARKODE Fehlberg 7(8) 45.6k), the Shuttle
// reference over 5 orbits 1.3k (dopri5 8.8k).
#include <cvode/cvode.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "dynamics/arkode_cvode.hpp"
#include "dynamics/arkode_cvode_detail.hpp"

namespace dsdsa::dynamics {

using detail::checkCvode;

void integrateAdamsCvode(const SegmentProblem& p, std::vector<double>& x, const SampleTimes& times,
                         const std::function<void(const std::vector<double>&, double)>& observe) {
  observe(x, times.front());
  if (times.size() < 2) return;
  detail::SundialsContext ctx;
  detail::SerialVector y(x, ctx.get()), atol(p.atol, ctx.get());
  detail::Callback cb{&p, nullptr, {}};
  detail::CvodeOwned o;
  o.mem = CVodeCreate(CV_ADAMS, ctx.get());
  if (!o.mem) throw std::runtime_error("CVodeCreate failed");
  checkCvode(CVodeInit(o.mem, &detail::Callback::rhs, times.front(), y.get()), "CVodeInit", cb);
  checkCvode(CVodeSetUserData(o.mem, &cb), "CVodeSetUserData", cb);
  checkCvode(CVodeSetErrHandlerFn(o.mem, &detail::Callback::errors, &cb), "CVodeSetErrHandlerFn",
             cb);
  checkCvode(CVodeSVtolerances(o.mem, p.rtol, atol.get()), "CVodeSVtolerances", cb);
  checkCvode(CVodeSetMaxNumSteps(o.mem, -1), "CVodeSetMaxNumSteps", cb);  // no limit
  checkCvode(CVodeSetStopTime(o.mem, times.back()), "CVodeSetStopTime", cb);
  // Fixed-point iteration (no Jacobian, no Anderson acceleration): the predictor-corrector
  // of the non-stiff Adams methods.
  o.NLS = SUNNonlinSol_FixedPoint(y.get(), 0, ctx.get());
  if (!o.NLS) throw std::runtime_error("CVODE fixed-point solver: allocation failed");
  checkCvode(CVodeSetNonlinearSolver(o.mem, o.NLS), "CVodeSetNonlinearSolver", cb);
  for (size_t k = 1; k < times.size(); ++k) {
    double reached = times[k - 1];
    checkCvode(CVode(o.mem, times[k], y.get(), &reached, CV_NORMAL), "CVode", cb);
    y.copyTo(x);
    observe(x, times[k]);
  }
}

}  // namespace dsdsa::dynamics
