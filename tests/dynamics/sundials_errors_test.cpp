// SUNDIALS' failures reach the caller as one exception, nothing on stderr (a tool's error is
// one line), and the flag names it allocates are freed (make sanitize's leak check found one
// leaked per failure: dynamics/arkode_cvode_detail.hpp).
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "dsdsa_error.hpp"
#include "dynamics/arkode_cvode.hpp"

namespace dsdsa {
namespace {

using Driver = void (*)(const dynamics::SegmentProblem&, std::vector<double>&,
                        const dynamics::SampleTimes&,
                        const std::function<void(const std::vector<double>&, double)>&);

class SundialsErrors : public ::testing::TestWithParam<Driver> {};

// A right-hand side that cannot be evaluated anywhere (as a mass matrix that is not positive
// definite at the start): the solver gives up at its first call.
TEST_P(SundialsErrors, ARightHandSideThatAlwaysFailsIsOneExceptionAndNoOutput) {
  dynamics::SegmentProblem p;
  p.rhs = [](double, const double*, double*) { throw EvaluationError("mass matrix singular"); };
  p.rtol = 1e-8;
  p.atol = {1e-10, 1e-10};
  std::vector<double> x{1.0, 0.0};
  int observed = 0;
  ::testing::internal::CaptureStderr();
  EXPECT_THROW(
      GetParam()(p, x, {0.0, 1.0}, [&](const std::vector<double>&, double) { ++observed; }),
      EvaluationError);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(observed, 1) << "the start only";
}

// A problem the solver rejects itself (a non-finite tolerance): its message in the exception.
TEST_P(SundialsErrors, TheSolversOwnMessageIsInTheException) {
  dynamics::SegmentProblem p;
  p.rhs = [](double, const double* x, double* dxdt) {
    dxdt[0] = x[1];
    dxdt[1] = -x[0];
  };
  p.rtol = -1.0;
  p.atol = {1e-10, 1e-10};
  std::vector<double> x{1.0, 0.0};
  ::testing::internal::CaptureStderr();
  try {
    GetParam()(p, x, {0.0, 1.0}, [](const std::vector<double>&, double) {});
    ADD_FAILURE() << "a negative rtol was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("reltol < 0 illegal"), std::string::npos) << e.what();
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

INSTANTIATE_TEST_SUITE_P(Drivers, SundialsErrors,
                         ::testing::Values(&dynamics::integrateBdfCvode,
                                           &dynamics::integrateAdamsCvode,
                                           &dynamics::integrateErk8Arkode));

}  // namespace
}  // namespace dsdsa
