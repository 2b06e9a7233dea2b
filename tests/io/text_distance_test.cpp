// Edit distance and "did you mean" (io/text_distance): Levenshtein distances whose values
// follow from the definition (one operation per inserted, deleted or substituted
// character), the metric's axioms, and the suggestion threshold max(2, |name| / 3).
#include "io/text_distance.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace dsdsa {
namespace {

using io::editDistance;
using io::nearestName;

TEST(IoTextDistance, KnownDistancesFromTheDefinition) {
  EXPECT_EQ(editDistance("", ""), 0);
  EXPECT_EQ(editDistance("mass_kg", "mass_kg"), 0);    // identical
  EXPECT_EQ(editDistance("", "length"), 6);            // six insertions
  EXPECT_EQ(editDistance("length", ""), 6);            // six deletions
  EXPECT_EQ(editDistance("mass_kg", "mass_kgs"), 1);   // one insertion at the end
  EXPECT_EQ(editDistance("mas_kg", "mass_kg"), 1);     // one insertion inside
  EXPECT_EQ(editDistance("ei_x_nm2", "ei_y_nm2"), 1);  // one substitution
  EXPECT_EQ(editDistance("pitch", "ptich"), 2);        // a swap: two substitutions
  EXPECT_EQ(editDistance("kitten", "sitting"), 3);     // k->s, e->i, +g
  EXPECT_EQ(editDistance("abc", "xyz"), 3);            // nothing in common
  EXPECT_EQ(editDistance("flaw", "lawn"), 2);          // -f, +n
}

TEST(IoTextDistance, IsAMetric) {
  const std::vector<std::string> words = {"", "a", "beam", "plate", "plates", "palte", "yaw"};
  for (const auto& a : words)
    for (const auto& b : words) {
      EXPECT_EQ(editDistance(a, b), editDistance(b, a)) << a << " / " << b;
      EXPECT_EQ(editDistance(a, b) == 0, a == b) << a << " / " << b;
      // Never more than rewriting the longer word, never less than the length difference.
      EXPECT_LE(editDistance(a, b), static_cast<int>(std::max(a.size(), b.size())));
      EXPECT_GE(editDistance(a, b), std::abs(static_cast<int>(a.size()) - int(b.size())));
      for (const auto& c : words)
        EXPECT_LE(editDistance(a, c), editDistance(a, b) + editDistance(b, c));
    }
}

TEST(IoTextDistance, NearestNameSuggestsOnlyPlausibleCandidates) {
  const std::vector<std::string> keys = {"mass_kg", "length_m", "width_m", "ei_x_nm2"};
  EXPECT_EQ(nearestName("mass_kgs", keys), "mass_kg");
  EXPECT_EQ(nearestName("lenght_m", keys), "length_m");  // a swap, distance 2
  EXPECT_EQ(nearestName("width", keys), "width_m");      // distance 2 = the floor of the limit
  EXPECT_EQ(nearestName("colour", keys), "");            // nothing near: no suggestion
  EXPECT_EQ(nearestName("mass", {}), "");
  // The limit grows with the name: max(2, |name| / 3).
  const std::string long_name = "reference_orientation";                   // 21 characters: limit 7
  EXPECT_EQ(nearestName("refrence_orientatoin", {long_name}), long_name);  // distance 3
  EXPECT_EQ(nearestName("abc", {"xyz"}), "");                              // distance 3 > 2
  // Ties go to the first candidate.
  EXPECT_EQ(nearestName("ab", {"xb", "ax"}), "xb");
  EXPECT_EQ(nearestName("ab", {"ax", "xb"}), "ax");
}

}  // namespace
}  // namespace dsdsa
