#pragma once
// "did you mean ...?" for a mistyped command or option: the valid name nearest to what was typed.
#include <string>
#include <vector>

namespace celray::cli {

// Edit distance (insertions, deletions, substitutions and swaps of neighbours each count 1).
std::size_t editDistance(const std::string& a, const std::string& b);

// The candidate nearest to `typed`, or "" when none is near enough to be a likely typo (a short
// word allows one edit, a long one up to three; a single letter gets no guess) and `typed` is not
// the start of exactly one candidate. Ties go to the candidate listed first.
std::string nearestName(const std::string& typed, const std::vector<std::string>& candidates);

}  // namespace celray::cli
