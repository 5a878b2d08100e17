#pragma once
// Edit distance for "did you mean" suggestions on misspelt field, unit, actuator, command and
// option names.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace armcap {

/// Levenshtein distance between two strings (insertions, deletions, substitutions).
std::size_t levenshtein_distance(std::string_view a, std::string_view b);

/// The candidate closest to `word`, if it is close enough to be a plausible typo.
std::optional<std::string> closest_match(std::string_view word,
                                         const std::vector<std::string>& candidates);

/// " (did you mean "x"?)" for a plausible typo, else the names that begin with `word` (a name
/// given without its variant: " (did you mean "STS3215-C001" or "STS3215-C018"?)"), else "".
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace armcap
