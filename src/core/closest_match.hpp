#pragma once
// "Did you mean …?" for misspelled names: the candidate with the smallest Levenshtein distance,
// if it is close enough to be a plausible typo.

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace littoral {

// Number of single-character insertions, deletions and substitutions turning a into b.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `word`, provided its distance is at most max(2, |word| / 3).
std::optional<std::string> closest_match(std::string_view word,
                                         std::span<const std::string_view> candidates);

}  // namespace littoral
