#pragma once
// Text inside XML documents (the report's SVG plots, URDF files written out).

#include <string>
#include <string_view>

namespace armcap::detail {

/// Escapes text for XML character data and attribute values: the five markup characters and
/// tab, line feed and carriage return by reference, any other control character (which XML 1.0
/// does not allow) as U+FFFD.
std::string xml_escape(std::string_view text);

}  // namespace armcap::detail
