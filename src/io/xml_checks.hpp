#pragma once
// What an XML 1.0 document must be that TinyXML (the parser urdfdom uses) lets through, checked
// in one linear pass before it parses.

#include <string>

namespace armcap::detail {

/// The deepest element nesting taken: TinyXML parses an element's children by recursion, so a
/// file of 200,000 nested elements (1.4 MB) would overflow the stack; a URDF needs 5 levels (robot,
/// link, visual, geometry, mesh).
inline constexpr int kMaxXmlDepth = 100;

/// Throws InputError naming the file and "line L" when the text is not valid UTF-8, nests
/// elements deeper than kMaxXmlDepth, has "--" inside a comment, a reference to an entity XML
/// does not define (only &lt; &gt; &amp; &apos; &quot; and character references: a URDF has no
/// DTD), a document type declaration with an internal subset (where such entities would be
/// defined), or an element after the root element's end.
void check_xml_structure(const std::string& path, const std::string& text);

}  // namespace armcap::detail
