// model::validateTranslation on descriptions built in code (the file's keys are checked with
// their lines in tests/io/translation_reader_test.cpp): what only the library can give.
#include <gtest/gtest.h>

#include <cmath>

#include "dsdsa_error.hpp"
#include "model/spacecraft.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

std::string errorOf(const model::SpacecraftDescription& d) {
  try {
    const model::Spacecraft sc(d);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

model::SpacecraftDescription translated(const Eigen::Vector3d& axis, const model::Profile& s) {
  model::SpacecraftDescription d = testing::shuttle(0, 0.0);
  d.appendages[0].hinge_body_m = {2.0, 0.0, 0.0};
  d.appendages[0].translation = model::HingeTranslation{axis, s};
  return d;
}

TEST(ModelTranslation, AcceptsATravelThroughTheBodyCentre) {
  // From x0 = 2 m to -2 m: the hinge crosses o0, where nothing in the model is singular.
  EXPECT_EQ(errorOf(translated(Eigen::Vector3d::UnitX(), model::Profile::sinusoidal(0, -4, 0, 60))),
            "(no error)");
}

TEST(ModelTranslation, RejectsWhatNoFileCanGive) {
  EXPECT_EQ(errorOf(translated({1.0, 1.0, 0.0}, model::Profile::constantRate(0, 1, 0, 60))),
            "appendage[1].translation.axis: must be a unit vector (|e| = 1.41421356237)");
  EXPECT_EQ(errorOf(translated(Eigen::Vector3d::UnitY(), model::Profile::rotation(0, 1, 0))),
            "appendage[1].translation.profile: a translation moves from from_m to to_m: "
            "constant_rate or sinusoidal");
  EXPECT_EQ(errorOf(translated(Eigen::Vector3d::UnitY(), model::Profile::spinUp(0, 1, 0, 60))),
            "appendage[1].translation.profile: a translation moves from from_m to to_m: "
            "constant_rate or sinusoidal");
  EXPECT_EQ(errorOf(translated(Eigen::Vector3d::UnitZ(),
                               model::Profile::constantRate(0, std::nan(""), 0, 60))),
            "appendage[1].translation.to_m: nan is not allowed (a finite number)");
  // A held offset (a failed translation) is checked where it holds the hinge.
  EXPECT_EQ(errorOf(translated(Eigen::Vector3d::UnitZ(), model::Profile::constant(-1e6))),
            "appendage[1].translation.from_m: -1000000 m puts the hinge at (2, 0, -1000000) m, "
            "beyond 100000 m on a body axis (the limit of hinge_m)");
}

}  // namespace
}  // namespace dsdsa
