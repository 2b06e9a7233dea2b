#pragma once
// Edit distance for "did you mean" suggestions on unknown names.
#include <string>
#include <string_view>
#include <vector>

namespace dsdsa::io {

/// Levenshtein distance (insertions, deletions, substitutions; each costs 1).
int editDistance(std::string_view a, std::string_view b);

/// The candidate nearest to `name` by edit distance, or "" when none is plausibly meant
/// (distance above max(2, |name| / 3)). Ties go to the first candidate.
std::string nearestName(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace dsdsa::io
