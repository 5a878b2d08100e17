#include "core/xml_text.hpp"

namespace armcap::detail {

std::string xml_escape(std::string_view text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      // Kept by reference: an attribute value's tabs and line ends would otherwise be read back
      // as spaces (XML 1.0, attribute-value normalization).
      case '\t':
        out += "&#9;";
        break;
      case '\n':
        out += "&#10;";
        break;
      case '\r':
        out += "&#13;";
        break;
      default:
        // XML 1.0 allows no other control character, not even as a reference: U+FFFD instead.
        if (static_cast<unsigned char>(c) < 0x20)
          out += "\xEF\xBF\xBD";
        else
          out += c;
    }
  }
  return out;
}

std::string xml_comment_text(std::string_view text) {
  std::string out = xml_escape(text);
  for (auto at = out.find("--"); at != std::string::npos; at = out.find("--", at))
    out.replace(at, 2, "- -");
  return out;
}

}  // namespace armcap::detail
