#pragma once
// Text inside XML documents (the report's SVG plots, URDF files written out).

#include <string>
#include <string_view>

namespace armcap::detail {

/// Escapes text for XML character data and attribute values.
std::string xml_escape(std::string_view text);

}  // namespace armcap::detail
