#pragma once
// armcap's overlay JSON inside an XML file it writes (a URDF's <armcap> element, an MJCF's
// comment), so that the file reads back as the robot it was.

#include <nlohmann/json.hpp>
#include <string>

namespace armcap::detail {

/// `json` as written into XML: two-space indented, each line after the first indented by
/// `indent`, and each `unsafe` sequence (which would end the XML construct it sits in, and which
/// JSON holds only inside strings) with its last character as the JSON escape `escape`.
inline std::string embedded_json(const nlohmann::json& json, const std::string& unsafe,
                                 const std::string& escape, const std::string& indent) {
  std::string text = json.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
  for (auto at = text.find(unsafe); at != std::string::npos; at = text.find(unsafe, at))
    text.replace(at + unsafe.size() - 1, 1, escape);
  std::string out;
  for (const char c : text) out += c == '\n' ? "\n" + indent : std::string(1, c);
  return out;
}

}  // namespace armcap::detail
