#include "io/xml_checks.hpp"

#include <tinyxml.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>

#include "armcap/core/error.hpp"

namespace armcap::detail {

namespace {

// The byte offset of the first byte that does not belong to valid UTF-8 (overlong forms,
// surrogates and code points past U+10FFFF included) or is a control character XML 1.0 does not
// allow (all of C0 but tab, line feed and carriage return); npos when there is none.
std::size_t first_invalid_character(const std::string& text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = s[i];
    if (c < 0x80) {
      if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') return i;
      ++i;
      continue;
    }
    int length = 0;
    std::uint32_t code = 0, smallest = 0;
    if ((c & 0xE0) == 0xC0)
      length = 2, code = c & 0x1F, smallest = 0x80;
    else if ((c & 0xF0) == 0xE0)
      length = 3, code = c & 0x0F, smallest = 0x800;
    else if ((c & 0xF8) == 0xF0)
      length = 4, code = c & 0x07, smallest = 0x10000;
    else
      return i;
    if (i + static_cast<std::size_t>(length) > n) return i;
    for (int k = 1; k < length; ++k) {
      if ((s[i + static_cast<std::size_t>(k)] & 0xC0) != 0x80) return i;
      code = (code << 6) | (s[i + static_cast<std::size_t>(k)] & 0x3F);
    }
    if (code < smallest || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return i;
    i += static_cast<std::size_t>(length);
  }
  return std::string::npos;
}

bool is_predefined_reference(const std::string& name) {
  if (name == "lt" || name == "gt" || name == "amp" || name == "apos" || name == "quot")
    return true;
  if (name.size() < 2 || name[0] != '#') return false;
  const bool hex = name[1] == 'x';
  const std::size_t digits = hex ? 2 : 1;
  if (name.size() <= digits) return false;
  return std::all_of(name.begin() + static_cast<long>(digits), name.end(), [hex](char c) {
    return hex ? std::isxdigit(static_cast<unsigned char>(c)) != 0
               : std::isdigit(static_cast<unsigned char>(c)) != 0;
  });
}

class XmlScanner {
 public:
  XmlScanner(const std::string& path, const std::string& text) : path_(path), text_(text) {}

  void scan() {
    if (const std::size_t bad = first_invalid_character(text_); bad != std::string::npos)
      fail(bad,
           "a byte that is not valid UTF-8, or a control character XML does not allow; "
           "save the file as UTF-8");
    const std::size_t n = text_.size();
    std::size_t i = 0;
    while (i < n) {
      if (text_[i] == '&') {
        i = reference(i);
      } else if (text_[i] != '<') {
        ++i;
      } else if (starts(i, "<!--")) {
        i = comment(i);
      } else if (starts(i, "<![CDATA[")) {
        i = past(i, "]]>", "a CDATA section that never ends");
      } else if (starts(i, "<?")) {
        i = past(i, "?>", "a processing instruction that never ends");
      } else if (starts(i, "<!DOCTYPE")) {
        const std::size_t end = text_.find('>', i);
        if (text_.find('[', i) < end)
          fail(i,
               "a document type declaration with an internal subset (entity definitions); a "
               "URDF has none");
        i = past(i, ">", "a document type declaration that never ends");
      } else if (starts(i, "</")) {
        i = past(i, ">", "an end tag that never ends");
        if (--depth_ == 0) root_closed_ = true;
      } else {
        i = start_tag(i);
      }
    }
  }

 private:
  [[noreturn]] void fail(std::size_t at, const std::string& why) const {
    const auto line = 1 + std::count(text_.begin(), text_.begin() + static_cast<long>(at), '\n');
    throw InputError(path_, "line " + std::to_string(line), "not valid XML: " + why);
  }
  bool starts(std::size_t i, const char* what) const {
    return text_.compare(i, std::strlen(what), what) == 0;
  }
  std::size_t past(std::size_t i, const char* end, const char* unterminated) const {
    const std::size_t at = text_.find(end, i);
    if (at == std::string::npos) fail(i, unterminated);
    return at + std::strlen(end);
  }

  // A comment's text may not hold "--" nor end in "-" (XML 1.0, production 15).
  std::size_t comment(std::size_t i) const {
    const std::size_t body = i + 4, end = past(body, "-->", "a comment that never ends") - 3;
    const std::size_t dashes = text_.find("--", body);
    if (dashes < end || (end > body && text_[end - 1] == '-'))
      fail(dashes < end ? dashes : end - 1, "\"--\" inside a comment");
    return end + 3;
  }

  // &name; must be one of the five XML defines or a character reference.
  std::size_t reference(std::size_t i) const {
    const std::size_t end = text_.find(';', i);
    const std::size_t space = text_.find_first_of(" \t\r\n<&\"'", i + 1);
    if (end == std::string::npos || end > space)
      fail(i, "a \"&\" that starts no reference (write &amp;)");
    const std::string name = text_.substr(i + 1, end - i - 1);
    if (!is_predefined_reference(name))
      fail(i, "a reference to the undefined entity " + quoted_value("&" + name + ";") +
                  " (XML defines only &lt; &gt; &amp; &apos; &quot; and &#N;)");
    return end + 1;
  }

  // A start tag, its quoted attribute values read for references.
  std::size_t start_tag(std::size_t i) {
    if (root_closed_) fail(i, "an element after the end of the root element; a document has one");
    char quote = 0;
    for (std::size_t j = i + 1; j < text_.size(); ++j) {
      const char c = text_[j];
      if (quote) {
        if (c == quote)
          quote = 0;
        else if (c == '&')
          j = reference(j) - 1;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '>') {
        if (text_[j - 1] == '/') {
          if (depth_ == 0) root_closed_ = true;
        } else if (++depth_ > kMaxXmlDepth) {
          fail(i, "elements nested more than " + std::to_string(kMaxXmlDepth) +
                      " deep (a URDF needs 5)");
        }
        return j + 1;
      }
    }
    return text_.size();  // unterminated: TinyXML names it
  }

  const std::string& path_;
  const std::string& text_;
  int depth_ = 0;
  bool root_closed_ = false;
};

}  // namespace

void check_xml_structure(const std::string& path, const std::string& text) {
  XmlScanner(path, text).scan();
}

void parse_xml_document(const std::string& path, const std::string& text, const char* file_kind,
                        const char* root, TiXmlDocument& doc) {
  check_xml_structure(path, text);
  doc.Parse(text.c_str());
  if (doc.Error() && doc.ErrorRow() == 0)  // TinyXML found no element at all
    throw InputError(path, "", std::string("not ") + file_kind + ": it holds no XML element");
  if (doc.Error())
    throw InputError(path, "line " + std::to_string(doc.ErrorRow()),
                     std::string("not valid XML: ") + doc.ErrorDesc());
  if (!doc.RootElement() || std::string(doc.RootElement()->Value()) != root)
    throw InputError(path, "",
                     std::string("not ") + file_kind + ": its root element is not <" + root + ">");
}

}  // namespace armcap::detail
