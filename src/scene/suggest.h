#pragma once
// "Did you mean ...?" for unknown keys and values.
#include <string>
#include <string_view>
#include <vector>

namespace filosim {

/// Levenshtein distance (insertions, deletions, substitutions of bytes).
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate nearest to `word` if it is near enough to be a likely typo (distance at most
/// max(2, |word| / 3)), or "" when none is.
std::string nearest(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace filosim
