#pragma once
// What an XML 1.0 document must be that TinyXML (the parser urdfdom uses) lets through, checked
// in one linear pass before it parses.

#include <string>

class TiXmlDocument;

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

/// `text` checked by check_xml_structure, then parsed by TinyXML into `doc` (for the line of a
/// syntax error, which neither urdfdom nor MuJoCo reports); throws InputError naming the file:
/// "not FILE_KIND: it holds no XML element", "line L: not valid XML: ...", or "not FILE_KIND: its
/// root element is not <ROOT>" (FILE_KIND "a URDF file", "an MJCF file").
void parse_xml_document(const std::string& path, const std::string& text, const char* file_kind,
                        const char* root, TiXmlDocument& doc);

}  // namespace armcap::detail
