// The Chapter 5 data files give the cases of analysis::chapter5Case (any m0, L).
#include <gtest/gtest.h>

#include "analysis/planar_slew.hpp"
#include "io/spacecraft_file.hpp"

namespace {

using namespace dsdsa;

TEST(AnalysisButeninDataFiles, EachFileIsItsChapter5Case) {
  for (int k = 1; k <= 8; ++k) {
    const auto f = io::loadSpacecraftFile(std::string(DSDSA_SOURCE_DIR "/data/ch5/case") +
                                          std::to_string(k) + ".toml");
    const model::Spacecraft sc(f.description);
    const auto q =
        analysis::planarSlewParameters(analysis::PlanarSlew(sc), io::initialState(sc, f));
    const auto p = analysis::chapter5Case(k);
    SCOPED_TRACE("Case " + std::to_string(k));
    EXPECT_NEAR(q.eps_m, p.eps_m, 1e-12);
    EXPECT_NEAR(q.eps_l, p.eps_l, 1e-12);
    EXPECT_NEAR((q.J_ratio - p.J_ratio).norm(), 0.0, 1e-12);
    EXPECT_NEAR(q.r_s, p.r_s, 1e-8 * p.r_s);  // EI written with 16 digits, k1 with 9
    EXPECT_NEAR(q.dalpha_rad, p.dalpha_rad, 1e-12);
    EXPECT_NEAR(q.dtheta_rad, p.dtheta_rad, 1e-12);
    EXPECT_NEAR(q.alpha0_rad, p.alpha0_rad, 1e-12);
    EXPECT_NEAR(q.psi0_rad, p.psi0_rad, 1e-12);
    EXPECT_NEAR(q.u0, p.u0, 1e-12);
    EXPECT_NEAR(q.psi_rate0, 0.0, 1e-15);
    EXPECT_NEAR(q.u_rate0, 0.0, 1e-15);
  }
}

}  // namespace
