// A property test over random valid spacecraft (issue 12): ~50 files generated with a fixed
// seed (body, orbit, 0-3 beams and plates with modes, free and held slews, a disturbed start),
// each run over a few degrees of true anomaly: it must finish, with every value finite, and
// where the Jacobi integral is a constant of the motion it must hold to the integrator's
// accuracy. DSDSA_LONG_TESTS=1 runs 500.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>

#include "io/spacecraft_file.hpp"
#include "model/spacecraft.hpp"
#include "run/sim_run.hpp"

namespace dsdsa::run {
namespace {

class Generator {
 public:
  explicit Generator(std::uint64_t seed) : rng_(seed) {}
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  int integer(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng_); }

  /// A spacecraft file: circular orbits twice as often as elliptic ones.
  std::string spacecraft() {
    std::ostringstream f;
    f.precision(17);
    const bool circular = integer(0, 2) > 0;
    f << "[orbit]\neccentricity = " << (circular ? 0.0 : uniform(0.01, 0.2))
      << "\nperiod_min = " << uniform(90, 200) << "\n";
    // Principal inertias obeying the triangle inequality with margin.
    const double J1 = uniform(200, 2000), J2 = uniform(200, 2000);
    const double J3 = uniform(std::abs(J1 - J2) + 50, J1 + J2 - 50);
    f << "[central_body]\nmass_kg = " << uniform(200, 5000) << "\nj1_kgm2 = " << J1
      << "\nj2_kgm2 = " << J2 << "\nj3_kgm2 = " << J3 << "\n";
    const int n = integer(0, 3);
    int free_slews = 0;
    for (int i = 0; i < n; ++i) free_slews += appendage(f);
    f << "[initial]\nyaw_deg = " << uniform(-5, 5) << "\nroll_deg = " << uniform(-5, 5)
      << "\npitch_deg = " << uniform(-5, 5) << "\npitch_rate_deg_per_deg = " << uniform(-0.1, 0.1)
      << "\n";
    (void)free_slews;
    return f.str();
  }

 private:
  /// One beam or plate; returns 1 when it has a free slew.
  int appendage(std::ostringstream& f) {
    static const char* axes[6][2] = {{"+x0", "+y0"}, {"-x0", "+y0"}, {"+y0", "+z0"},
                                     {"-y0", "+z0"}, {"+z0", "+x0"}, {"-z0", "+x0"}};
    const bool plate = integer(0, 1) == 1;
    const int a = integer(0, 5);
    const double l = uniform(2, 15);
    f << "[[appendage]]\nname = \"a\"\ntype = \"" << (plate ? "plate" : "beam")
      << "\"\nmass_kg = " << uniform(2, 40) << "\nlength_m = " << l << "\nhinge_m = ["
      << uniform(-2, 2) << ", " << uniform(-2, 2) << ", " << uniform(-2, 2) << "]\nz_axis = \""
      << axes[a][0] << "\"\ny_axis = \"" << axes[a][1] << "\"\n";
    if (plate) {
      f << "width_m = " << uniform(0.5, 3) << "\nd_nm = " << uniform(500, 5000)
        << "\nplate_modes = " << (integer(0, 1) ? "[[1, 0]]" : "[[1, 0], [1, 1]]") << "\n";
    } else {
      f << "ei_x_nm2 = " << uniform(2000, 20000) << "\nei_y_nm2 = " << uniform(2000, 20000)
        << "\nmodes_x = " << integer(0, 2) << "\nmodes_y = " << integer(0, 2) << "\n";
    }
    // A free slew about x_i (across the length: the appendage has inertia about it).
    if (integer(0, 2) == 0) {
      f << "[appendage.slew_x]\nmode = \"free\"\n";
      return 1;
    }
    return 0;
  }

  std::mt19937_64 rng_;
};

TEST(RandomSpacecraft, RunFiniteAndConserveTheJacobiIntegral) {
  const char* env_count = std::getenv("DSDSA_RANDOM_COUNT");
  const int count = env_count ? std::atoi(env_count) : std::getenv("DSDSA_LONG_TESTS") ? 500 : 50;
  Generator g(20261215);
  int conserved = 0;
  for (int k = 0; k < count; ++k) {
    const std::string text = g.spacecraft();
    SCOPED_TRACE(::testing::Message() << "spacecraft " << k << ":\n" << text);
    const io::SpacecraftFile f = io::parseSpacecraftFile(text, "random.toml");
    const model::Spacecraft sc(f.description);
    io::RunSettings run = f.run;
    run.theta_end_deg = 2.0;
    run.step_deg = 0.5;
    run.rtol = 1e-10;
    run.atol = 1e-12;
    const SimResult r = simulate(sc, io::initialState(sc, f), run);
    ASSERT_FALSE(r.stopped) << r.stop_reason;
    ASSERT_EQ(r.rows.size(), 5u);  // 0, 0.5, ..., 2 deg
    const int jc = static_cast<int>(r.columns.size()) - 1;
    ASSERT_EQ(r.columns.back(), "jacobi_rel");
    for (const auto& row : r.rows)
      for (int c = 0; c < jc; ++c) ASSERT_TRUE(std::isfinite(row[c])) << r.columns[c];
    if (r.jacobi_conserved) {
      ++conserved;
      // rtol 1e-10 over a few degrees: the relative drift of H stays near the tolerance.
      for (const auto& row : r.rows) EXPECT_LT(std::abs(row[jc]), 1e-8);
    }
  }
  EXPECT_GT(conserved, count / 4);  // the generator does produce conservative cases
}

}  // namespace
}  // namespace dsdsa::run
