#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>
#include <utility>

#include "armcap/sizing/datasheet.hpp"

namespace armcap {

namespace {

struct Candidate {
  const char* definition;
  std::optional<double> value;
};

// The makers' payload definition a claim's words name (its source quotes the maker): at full
// reach or extension, within half the reach (a working payload), near the base; "" otherwise.
std::string worded_definition(std::string words) {
  std::transform(words.begin(), words.end(), words.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const auto says = [&](const char* w) { return words.find(w) != std::string::npos; };
  if (says("full extension") || says("full reach") || says("fully extended") || says("at full"))
    return "full_reach";
  if (says("working payload") || says("50 % of") || says("50% of") || says("half the reach") ||
      says("half of the reach"))
    return "within_reach_fraction";
  if (says("near the base") || says("close to the base")) return "near_base";
  return "";
}

// armcap's figures of the claim's kind, the first the one the datasheet leads with.
std::vector<Candidate> candidates(const Datasheet& s, const MakerClaim& c) {
  switch (c.what) {
    case ClaimKind::Payload: {
      std::vector<Candidate> out = {
          {"rated (peak)", s.payload.quoted.value},
          {"rated (continuous)", rated_figure(s.payload.rated_continuous)},
          {"dynamic", s.payload.dynamic.value},
          {"maximum", s.payload.maximum.value}};
      for (const PayloadDefinition& d : s.payload.definitions)
        if (d.name != "anywhere") out.push_back({d.name.c_str(), d.figure.value});
      // A claim whose words name a definition is compared with that one.
      const std::string named = worded_definition(c.source);
      const auto match = std::find_if(out.begin(), out.end(),
                                      [&](const Candidate& f) { return named == f.definition; });
      if (match != out.end()) std::rotate(out.begin(), match, match + 1);
      return out;
    }
    case ClaimKind::Reach:
      return {{"from the first joint axis", s.reach_from_axis_m},
              {"from the base", s.reach_from_base_m}};
    case ClaimKind::Repeatability:
      // Like with like: a maker's repeatability is the spread on returning to one pose.
      return {{"repeatability", s.repeatability_m.value},
              {"worst case (accuracy)", s.accuracy_max_m.value},
              {"RMS (accuracy)", s.accuracy_rms_m.value}};
    case ClaimKind::MaxSpeed: {
      if (!c.angular)
        return {{"tool, largest", s.tool_max_speed.value},
                {"tool, in every direction", s.tool_guaranteed_speed.value}};
      std::optional<double> fastest, slowest;
      for (const SheetJoint& j : s.joints)
        if (j.max_speed.value && j.lower != j.upper) {
          fastest = std::max(fastest.value_or(0.0), *j.max_speed.value);
          slowest = std::min(slowest.value_or(*j.max_speed.value), *j.max_speed.value);
        }
      return {{"fastest joint", fastest}, {"slowest joint", slowest}};
    }
    case ClaimKind::Mass:
      return {{"links and servos", s.mass_kg}, {"links", s.link_mass_kg}};
  }
  return {};
}

}  // namespace

std::vector<ClaimCheck> check_claims(const Datasheet& sheet,
                                     const std::vector<MakerClaim>& claims) {
  std::vector<ClaimCheck> out;
  for (const MakerClaim& claim : claims) {
    const std::vector<Candidate> figures = candidates(sheet, claim);
    ClaimCheck check;
    check.claim = claim;
    check.definition = figures.front().definition;
    check.armcap = figures.front().value;
    double nearest = std::numeric_limits<double>::infinity();
    for (const Candidate& f : figures) {
      if (!f.value || !(*f.value > 0.0)) continue;
      const double distance = std::abs(std::log(*f.value / claim.value));
      if (distance < nearest) {
        nearest = distance;
        check.likely = f.definition;
        check.likely_value = f.value;
      }
    }
    out.push_back(std::move(check));
  }
  return out;
}

}  // namespace armcap
