#include "armcap/core/text_distance.hpp"

#include <algorithm>
#include <cctype>

namespace armcap {

std::size_t levenshtein_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::optional<std::string> closest_match(std::string_view word,
                                         const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  std::size_t best_distance = 0;
  for (const auto& c : candidates) {
    const std::size_t d = levenshtein_distance(word, c);
    if (!best || d < best_distance) {
      best = c;
      best_distance = d;
    }
  }
  // A third of the word's length (at least 2 edits) still reads as a typo; more is a guess.
  const std::size_t tolerance = std::max<std::size_t>(2, word.size() / 3);
  if (best && best_distance <= tolerance && best_distance < std::max(word.size(), best->size()))
    return best;
  return std::nullopt;
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates) {
  if (const auto match = closest_match(word, candidates))
    return " (did you mean \"" + *match + "\"?)";
  // A name given without its variant ("STS3215" for "STS3215-C001"): the names it begins.
  std::vector<std::string> longer;
  const auto begins = [&](const std::string& c) {
    return c.size() > word.size() && levenshtein_distance(c.substr(0, word.size()), word) == 0;
  };
  for (const auto& c : candidates)
    if (!word.empty() && begins(c)) longer.push_back(c);
  if (longer.empty() || longer.size() > 5) return {};
  std::string text = " (did you mean ";
  for (std::size_t i = 0; i < longer.size(); ++i)
    text += (i == 0 ? "" : i + 1 == longer.size() ? " or " : ", ") + ("\"" + longer[i] + "\"");
  return text + "?)";
}

}  // namespace armcap
