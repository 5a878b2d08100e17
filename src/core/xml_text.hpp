#pragma once
// Text inside XML documents (the report's SVG plots, URDF and MJCF files written out).

#include <string>
#include <string_view>

namespace armcap::detail {

/// Escapes text for XML character data and attribute values: the five markup characters and
/// tab, line feed and carriage return by reference, any other control character (which XML 1.0
/// does not allow) as U+FFFD.
std::string xml_escape(std::string_view text);

/// A number as the XML files armcap writes show it: -0 as 0.
inline double unsigned_zero(double v) {
  return v == 0.0 ? 0.0 : v;
}

/// Text for inside an XML comment, which may not hold "--": escaped, each "--" as "- -".
std::string xml_comment_text(std::string_view text);

}  // namespace armcap::detail
