// Completeness of the equilibrium search by default (issue 17): the symmetric candidates,
// then random rounds until a round finds nothing new, find every relative equilibrium for
// any seed.
//
// Known counts. A triaxial rigid body: 24 (the proper signed axis permutations; thesis
// Section 4.1, docs/model.md section 5). Test Config 1 with both plates free (data/ch4):
// the thesis lists the six body orientations (a)-(f) with the plates at alpha = 0 but
// counts no others. Each of the 24 body orientations has each plate stationary at
// alpha = 0, 90, 180, 270 deg (its principal axes along the orbital axes), 24 x 4 x 4 =
// 384. A random-only search of 4000 starts (seed 7, no candidates;
// DISABLED_RandomOnlyReference, run with --gtest_also_run_disabled_tests, ~2 min) found
// no other: exactly these 384 for eight files and 383 for orientation-c-unstable (one
// missed, the failure mode of issue 17 the candidates remove).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "analysis/equilibria.hpp"
#include "analysis/equivalent_potential.hpp"
#include "io/spacecraft_file.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

const char* const kCh4[] = {"orientation-a-stable", "orientation-a-unstable", "orientation-b",
                            "orientation-c-stable", "orientation-c-unstable", "orientation-d",
                            "orientation-e-stable", "orientation-e-unstable", "orientation-f"};

model::SpacecraftDescription ch4(const std::string& name) {
  const io::SpacecraftFile f =
      io::loadSpacecraftFile(std::string(DSDSA_SOURCE_DIR) + "/data/ch4/" + name + ".toml");
  return analysis::frozenDescription(f.description, 0.0);
}

TEST(AnalysisCompleteness, RigidBodyTwentyFourForSeedsOneToTen) {
  const model::SpacecraftDescription d = testing::rigidBody(300, 500, 700);
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    analysis::SearchOptions opt;
    opt.seed = seed;
    const analysis::EquilibriumSearch s = analysis::searchEquilibria(d, opt);
    EXPECT_EQ(s.equilibria.size(), 24u) << "seed " << seed;
    EXPECT_TRUE(s.stable) << "seed " << seed;
    EXPECT_EQ(s.candidate_starts, 24);
    EXPECT_GE(s.rounds, 1);
    EXPECT_EQ(s.random_starts, s.rounds * opt.starts);
    int hits = 0;
    for (const analysis::Equilibrium& e : s.equilibria) {
      EXPECT_EQ(e.candidate_hits, 1) << analysis::orientationName(e.orientation);
      hits += e.hits;
    }
    // Every start that converged is counted once (a few random ones may fail to converge).
    EXPECT_LE(hits, s.candidate_starts + s.random_starts);
    EXPECT_GT(hits, s.candidate_starts + s.random_starts / 2);
    EXPECT_TRUE(s.reached_once.empty());  // every one reached by its candidate
  }
}

TEST(AnalysisCompleteness, RandomStartsAloneCanMissOne) {
  // Without the candidates a single small round misses some: what the candidates are for.
  analysis::SearchOptions opt;
  opt.symmetric_candidates = false;
  opt.starts = 20;
  opt.max_rounds = 1;
  const analysis::EquilibriumSearch s =
      analysis::searchEquilibria(testing::rigidBody(300, 500, 700), opt);
  EXPECT_LT(s.equilibria.size(), 24u);
  EXPECT_EQ(s.candidate_starts, 0);
  EXPECT_FALSE(s.reached_once.empty());
  for (int i : s.reached_once) EXPECT_EQ(s.equilibria[i].hits, 1);
}

TEST(AnalysisCompleteness, Chapter4FilesAll384) {
  // Every file with seed 1, the first with seeds 2-4 too: a search of one file takes ~2 s
  // (384 candidates + a round of 200 random starts).
  for (const char* name : kCh4) {
    const model::SpacecraftDescription d = ch4(name);
    const bool first = std::string(name) == kCh4[0];
    for (std::uint64_t seed = 1; seed <= (first ? 4u : 1u); ++seed) {
      analysis::SearchOptions opt;
      opt.seed = seed;
      const analysis::EquilibriumSearch s = analysis::searchEquilibria(d, opt);
      EXPECT_EQ(s.equilibria.size(), 384u) << name << " seed " << seed;
      EXPECT_TRUE(s.stable) << name;
      EXPECT_EQ(s.candidate_starts, 384) << name;
    }
  }
}

TEST(AnalysisCompleteness, NominalIsTheFilesOwnOrientationFullyClassified) {
  for (const char* name : kCh4) {
    const io::SpacecraftFile f =
        io::loadSpacecraftFile(std::string(DSDSA_SOURCE_DIR) + "/data/ch4/" + name + ".toml");
    const model::SpacecraftDescription d = analysis::frozenDescription(f.description, 0.0);
    const model::Spacecraft sc(f.description);
    const std::optional<analysis::Equilibrium> e =
        analysis::refineEquilibrium(d, io::initialState(sc, f).q);
    ASSERT_TRUE(e.has_value()) << name;
    // The file's small initial offsets relax to its reference orientation.
    EXPECT_LT((e->orientation - d.body.reference_orientation).norm(), 1e-9) << name;
    EXPECT_LT(e->gradient_norm, analysis::kStationaryRelative * 3000) << name;
    EXPECT_EQ(e->stability.k_eigenvalues.size(), sc.dof());
    EXPECT_EQ(e->hits, 1);
    EXPECT_EQ(e->candidate_hits, 0);
    if (std::string(name) != "orientation-a-stable" && std::string(name) != "orientation-b")
      continue;  // the search below takes ~2 s
    // The same point, with the same verdicts, is among the search's.
    const std::vector<analysis::Equilibrium> all = analysis::findEquilibria(d);
    bool matched = false;
    for (const analysis::Equilibrium& g : all)
      if ((g.orientation - e->orientation).norm() < 1e-9 && (g.q - e->q).norm() < 1e-6) {
        matched = true;
        EXPECT_EQ(g.stability.k_verdict, e->stability.k_verdict) << name;
        EXPECT_EQ(g.stability.linear_verdict, e->stability.linear_verdict) << name;
        EXPECT_NEAR(g.potential, e->potential, 1e-9 * 3000) << name;
      }
    EXPECT_TRUE(matched) << name;
  }
}

TEST(AnalysisCompleteness, DISABLED_RandomOnlyReference) {
  for (const char* name : kCh4) {
    analysis::SearchOptions opt;
    opt.symmetric_candidates = false;
    opt.starts = 4000;
    opt.seed = 7;
    opt.max_rounds = 1;
    // Never more than the 384 symmetric ones; random starts alone may miss one or two.
    const size_t found = analysis::searchEquilibria(ch4(name), opt).equilibria.size();
    EXPECT_LE(found, 384u) << name;
    EXPECT_GE(found, 382u) << name;
  }
}

}  // namespace
}  // namespace dsdsa
