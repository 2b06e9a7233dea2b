// The moment tables of every kind against closed forms: the mass is the integral of the
// density, the first and second moments along the length and across the width are those of
// the planform, the mode shapes are orthonormal and the strain energy is EI k^4 (beam) or
// D (2d) k^4 (plate) (docs/model.md section 2).
#include "model/appendage_tables.hpp"

#include <gtest/gtest.h>

#include <numeric>

#include "kind_descriptions.hpp"
#include "modes/mode_shapes.hpp"

namespace dsdsa {
namespace {

using model::Planform;
using testing_model::beam;
using testing_model::plate;

constexpr double kQuadrature = 1e-12;  // Gauss rules exact for these polynomials, to rounding

double total(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

TEST(AppendageTables, MassFractionsIntegrateTheDensityToOne) {
  for (const model::Appendage& a :
       {beam(2, 1), plate({{1, 0}}), plate({{1, 1}, {2, 2}}), plate({}, Planform::Diamond),
        plate({{1, 0}, {2, 1}}, Planform::Diamond)}) {
    const model::AppendageTables t = model::buildAppendageTables(a);
    EXPECT_NEAR(total(t.mass_frac), 1.0, kQuadrature) << a.name;
    EXPECT_NEAR(t.gram(model::kBasisOne, model::kBasisOne), 1.0, kQuadrature) << a.name;
    EXPECT_NEAR(total(t.stowed_frac), 1.0, kQuadrature) << a.name;
  }
}

// A rigid beam: first moment l/2 and inertia m l^2 / 3 about the root (per unit mass and
// l^2: 1/2, 1/3); the stowed mass is a point at the hinge.
TEST(AppendageTables, RigidBeamHasTheInertiaOfARodAboutItsRoot) {
  const model::AppendageTables t = model::buildAppendageTables(beam(0, 0));
  EXPECT_NEAR(t.gram(model::kBasisOne, model::kBasisXi), 0.5, kQuadrature);
  EXPECT_NEAR(t.gram(model::kBasisXi, model::kBasisXi), 1.0 / 3.0, kQuadrature);
  EXPECT_NEAR(t.gram(model::kBasisY, model::kBasisY), 0.0, 0.0);
  EXPECT_EQ(t.stowed_y_m, std::vector<double>{0.0});
  EXPECT_EQ(t.width_moment_deployed_m2, 0.0);
  EXPECT_TRUE(t.mode_names.empty());
}

// Cantilever shapes: orthonormal (int phi_i phi_j = delta_ij), tip value 2 (-1)^(j+1), strain
// energy EI int phi''^2 = EI k_j^4 and no coupling between the two bending planes.
TEST(AppendageTables, BeamModesAreOrthonormalWithStrainEnergyEIk4) {
  const model::Appendage a = beam(3, 1);
  const model::AppendageTables t = model::buildAppendageTables(a);
  ASSERT_EQ(t.mode_names, (std::vector<std::string>{"x1", "x2", "x3", "y1"}));
  const int j_of[4] = {1, 2, 3, 1};  // x1 and y1 share the shape phi_1, along other axes
  for (int m = 0; m < 4; ++m) {
    for (int n = 0; n < 4; ++n) {
      const bool same_axis = t.mode_axis[m] == t.mode_axis[n];
      EXPECT_NEAR(t.gram(model::basisShape(m), model::basisShape(n)),
                  j_of[m] == j_of[n] ? 1.0 : 0.0, 1e-10)
          << m << " " << n;
      if (!same_axis) {
        EXPECT_EQ(t.K_l3(m, n), 0.0);
      }
    }
    const int j = j_of[m];
    const double k = modes::cantileverRoot(j);
    const double ei = m < 3 ? a.ei_x_nm2 : a.ei_y_nm2;
    EXPECT_NEAR(t.K_l3(m, m), ei * std::pow(k, 4), 1e-9 * ei * std::pow(k, 4)) << m;
    EXPECT_NEAR(t.tip_shape(m), j % 2 == 1 ? 2.0 : -2.0, 1e-10);
  }
  EXPECT_EQ(t.K_l1.norm(), 0.0);
  EXPECT_EQ(t.K_lm1.norm(), 0.0);
}

// A rectangle of half width d rigid across: y^2 averages d^2 / 3 over the deployed part and
// over the stowed edge; xi and xi^2 average 1/2 and 1/3.
TEST(AppendageTables, RectangularPlateMomentsAreThoseOfTheRectangle) {
  const model::Appendage a = plate({{1, 0}});
  const double d = 0.5 * a.width_m;
  const model::AppendageTables t = model::buildAppendageTables(a);
  EXPECT_NEAR(t.width_moment_deployed_m2, d * d / 3.0, kQuadrature);
  EXPECT_NEAR(t.width_moment_stowed_m2, d * d / 3.0, kQuadrature);
  EXPECT_NEAR(t.gram(model::kBasisOne, model::kBasisXi), 0.5, kQuadrature);
  EXPECT_NEAR(t.gram(model::kBasisXi, model::kBasisXi), 1.0 / 3.0, kQuadrature);
  // Points spread across the width (a mode with a shape across it): the same moments.
  const model::AppendageTables w = model::buildAppendageTables(plate({{1, 0}, {1, 1}}));
  EXPECT_EQ(w.width_moment_deployed_m2, 0.0);
  EXPECT_NEAR(w.gram(model::kBasisY, model::kBasisY), d * d / 3.0, kQuadrature);
  EXPECT_NEAR(w.gram(model::kBasisOne, model::kBasisY), 0.0, kQuadrature);
  EXPECT_NEAR(w.stowed_y2_mean_m2, d * d / 3.0, kQuadrature);
  EXPECT_NEAR(w.stowed_y_mean_m, 0.0, kQuadrature);
}

// The uniform-across mode (j, 0) of a plate: D int int (w_zz)^2 dA = D (2d) k_j^4 / l^3.
TEST(AppendageTables, PlateBendingModeHasStrainEnergyDWidthK4) {
  const model::Appendage a = plate({{1, 0}, {2, 0}});
  const model::AppendageTables t = model::buildAppendageTables(a);
  for (int m = 0; m < 2; ++m) {
    const double expected = a.d_nm * a.width_m * std::pow(modes::cantileverRoot(m + 1), 4);
    EXPECT_NEAR(t.K_l3(m, m), expected, 1e-9 * expected);
    EXPECT_NEAR(t.K_l1(m, m), 0.0, 1e-9 * expected);
    EXPECT_NEAR(t.K_lm1(m, m), 0.0, 1e-9 * expected);
  }
  EXPECT_NEAR(t.K_l3(0, 1), 0.0, 1e-9 * t.K_l3(1, 1));
}

// The diamond: density 2 (1 - |2 xi - 1|) along the length, so xi averages 1/2 and xi^2
// 7/24; half width d (1 - |2 xi - 1|), so y^2 averages int 2 h d^2 h^2 / 3 = d^2 / 6; the
// hinge is a corner (no stowed spread).
TEST(AppendageTables, DiamondPlateMomentsAreThoseOfTheSquareOnItsCorner) {
  const model::Appendage a = plate({}, Planform::Diamond);
  const double d = 0.5 * a.width_m;
  const model::AppendageTables t = model::buildAppendageTables(a);
  EXPECT_NEAR(t.gram(model::kBasisOne, model::kBasisXi), 0.5, kQuadrature);
  EXPECT_NEAR(t.gram(model::kBasisXi, model::kBasisXi), 7.0 / 24.0, kQuadrature);
  EXPECT_NEAR(t.width_moment_deployed_m2, d * d / 6.0, kQuadrature);
  EXPECT_EQ(t.width_moment_stowed_m2, 0.0);
  const model::AppendageTables w = model::buildAppendageTables(plate({{1, 1}}, Planform::Diamond));
  EXPECT_NEAR(w.gram(model::kBasisY, model::kBasisY), d * d / 6.0, kQuadrature);
  EXPECT_EQ(w.stowed_y_m, std::vector<double>{0.0});
}

TEST(AppendageTables, PlateModeNamesCarryTheWidthIndex) {
  const model::AppendageTables t = model::buildAppendageTables(plate({{1, 0}, {2, 1}, {1, 3}}));
  EXPECT_EQ(t.mode_names, (std::vector<std::string>{"x1", "x2w1", "x1w3"}));
  EXPECT_EQ(t.mode_axis, (std::vector<int>{0, 0, 0}));
}

}  // namespace
}  // namespace dsdsa
