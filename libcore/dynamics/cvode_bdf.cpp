// CVODE's BDF (orders 1 and 2) (docs/model.md section 1: the stiff runs, short appendages
// whose modes are 1e5 times the orbital rate). Newton iterations with a dense direct solver
// and CVODE's own difference-quotient Jacobian (2 dof evaluations, reused over many steps):
// measured on Figure 6-11, it costs no more than central differences of the accelerations
// and needs no second code path.
#include <cvode/cvode.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "dynamics/arkode_cvode.hpp"
#include "dynamics/arkode_cvode_detail.hpp"

namespace dsdsa::dynamics {

using detail::checkCvode;

void integrateBdfCvode(const SegmentProblem& p, std::vector<double>& x, const SampleTimes& times,
                       const std::function<void(const std::vector<double>&, double)>& observe) {
  observe(x, times.front());
  if (times.size() < 2) return;
  detail::SundialsContext ctx;
  detail::SerialVector y(x, ctx.get()), atol(p.atol, ctx.get());
  detail::Callback cb{&p, nullptr, {}};
  detail::CvodeOwned o;
  const sunindextype n = static_cast<sunindextype>(x.size());
  o.mem = CVodeCreate(CV_BDF, ctx.get());
  if (!o.mem) throw std::runtime_error("CVodeCreate failed");
  checkCvode(CVodeInit(o.mem, &detail::Callback::rhs, times.front(), y.get()), "CVodeInit", cb);
  checkCvode(CVodeSetUserData(o.mem, &cb), "CVodeSetUserData", cb);
  checkCvode(CVodeSetErrHandlerFn(o.mem, &detail::Callback::errors, &cb), "CVodeSetErrHandlerFn",
             cb);
  checkCvode(CVodeSVtolerances(o.mem, p.rtol, atol.get()), "CVodeSVtolerances", cb);
  checkCvode(CVodeSetMaxNumSteps(o.mem, -1), "CVodeSetMaxNumSteps", cb);  // no limit
  checkCvode(CVodeSetStopTime(o.mem, times.back()), "CVodeSetStopTime", cb);
  o.A = SUNDenseMatrix(n, n, ctx.get());
  o.LS = SUNLinSol_Dense(y.get(), o.A, ctx.get());
  if (!o.A || !o.LS) throw std::runtime_error("CVODE dense linear solver: allocation failed");
  checkCvode(CVodeSetLinearSolver(o.mem, o.LS, o.A), "CVodeSetLinearSolver", cb);
  // BDF of orders 3 to 5 are not A-stable: an undamped vibration far faster than the step
  // (h omega >> 1, on the imaginary axis) lies outside their stability regions, and CVODE
  // then takes steps that follow it. BDF2 damps it at any step: measured on Figure 6-11 to
  // 90 deg, 60k evaluations at order <= 2 against 180k at order <= 5.
  checkCvode(CVodeSetMaxOrd(o.mem, 2), "CVodeSetMaxOrd", cb);
  for (size_t k = 1; k < times.size(); ++k) {
    double reached = times[k - 1];
    checkCvode(CVode(o.mem, times[k], y.get(), &reached, CV_NORMAL), "CVode", cb);
    y.copyTo(x);
    observe(x, times[k]);
  }
}

}  // namespace dsdsa::dynamics
