#include "dynamics/stiff_stepper.hpp"

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <utility>

namespace dsdsa::dynamics {

void integrateStiff(const StiffSystem& sys, std::vector<double>& x,
                    const SampleTimes& times, double dt0, double atol, double rtol,
                    const std::function<void(const std::vector<double>&, double)>& observe) {
  namespace odeint = boost::numeric::odeint;
  using UVec = boost::numeric::ublas::vector<double>;
  using UMat = boost::numeric::ublas::matrix<double>;
  const size_t n = x.size();
  std::vector<double> xs(n), dx(n), jac(n * n), dfdt(n);
  auto rhs = [&](const UVec& u, UVec& dudt, double theta) {
    std::copy(u.begin(), u.end(), xs.begin());
    sys.rhs(xs, dx, theta);
    std::copy(dx.begin(), dx.end(), dudt.begin());
  };
  auto jacobian = [&](const UVec& u, UMat& J, const double& theta, UVec& dudtheta) {
    std::copy(u.begin(), u.end(), xs.begin());
    sys.jacobian(xs, jac, theta, dfdt);
    for (size_t r = 0; r < n; ++r)
      for (size_t c = 0; c < n; ++c) J(r, c) = jac[r * n + c];
    std::copy(dfdt.begin(), dfdt.end(), dudtheta.begin());
  };
  auto watch = [&](const UVec& u, double theta) {
    std::copy(u.begin(), u.end(), xs.begin());
    observe(xs, theta);
  };
  UVec u(n);
  std::copy(x.begin(), x.end(), u.begin());
  auto stepper = odeint::make_dense_output<odeint::rosenbrock4<double>>(atol, rtol);
  odeint::integrate_times(stepper, std::make_pair(rhs, jacobian), u, times.begin(), times.end(),
                          dt0, watch);
  std::copy(u.begin(), u.end(), x.begin());
}

}  // namespace dsdsa::dynamics
