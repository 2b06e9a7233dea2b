// run::runGuarded: what each exception means for a tool's exit status (docs/dsdsa-tools.md).
#include <gtest/gtest.h>

#include <stdexcept>

#include "dsdsa_error.hpp"
#include "run/tool_main.hpp"

namespace {

using namespace dsdsa;

TEST(RunGuarded, EachExceptionHasItsExitStatus) {
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(run::runGuarded("t", [] { return 0; }), 0);
  EXPECT_EQ(run::runGuarded("t", [] { return 3; }), 3);
  EXPECT_EQ(run::runGuarded("t", []() -> int { throw InputError("bad\nfile"); }), 2);
  EXPECT_EQ(run::runGuarded("t", []() -> int { throw EvaluationError("singular"); }), 3);
  EXPECT_EQ(run::runGuarded("t", []() -> int { throw run::OutputError("disk full"); }), 74);
  EXPECT_EQ(run::runGuarded("t", []() -> int { throw std::logic_error("oops"); }), 70);
  EXPECT_EQ(run::runGuarded("t", []() -> int { throw 42; }), 70);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("t: bad\\nfile\n"), std::string::npos) << err;  // one line, escaped
  EXPECT_NE(err.find("t: stopped: singular\n"), std::string::npos) << err;
  EXPECT_NE(err.find("t: disk full\n"), std::string::npos) << err;
  EXPECT_NE(err.find("t: internal error (a bug, please report it): oops\n"), std::string::npos)
      << err;
}

TEST(RunGuarded, OptionLookingOutputNamesAreRefused) {
  EXPECT_THROW(run::checkOutputPath("-o", "-q"), InputError);
  EXPECT_THROW(run::checkOutputPath("-o", ""), InputError);
  EXPECT_NO_THROW(run::checkOutputPath("-o", "./-q"));
  EXPECT_NO_THROW(run::checkOutputPath("-o", "out.tsv"));
}

}  // namespace
