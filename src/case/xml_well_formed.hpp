// Well-formedness of a case file by the XML 1.0 rules, checked with expat.
//
// TinyXML2, which builds the case's element tree, is lenient: it accepts "--" inside a comment,
// a bare & or < in text or in an attribute value, undefined entities, control characters,
// bytes that are not UTF-8, and text or CDATA outside the root element. Python's parser,
// xmllint and editors refuse such files, so the case reader refuses them too, after TinyXML2
// has accepted the text (so that TinyXML2's own messages stay for what it does catch).
#pragma once
#include <optional>
#include <string>

namespace talus {

struct XmlSyntaxError {
  long line = 0;    // 1-based
  long column = 0;  // 1-based, in bytes
  std::string what;  // one line: expat's reason, and what XML forbids there
};

// The first place where `text` breaks the XML 1.0 well-formedness rules, or nothing.
std::optional<XmlSyntaxError> xml_well_formedness_error(const std::string& text);

}  // namespace talus
