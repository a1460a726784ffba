#include "case/xml_well_formed.hpp"

#include <expat.h>

#include <algorithm>
#include <memory>

namespace talus {

namespace {

// What expat's error points at, in words: it says only "invalid token" or "syntax error" for
// most of what TinyXML2 lets through. `at` is the byte offset expat reports.
std::string what_is_at(const std::string& text, long at, XML_Error code) {
  const long n = static_cast<long>(text.size());
  if (at < 0 || at > n) return "";
  if (code == XML_ERROR_UNDEFINED_ENTITY)
    return "in this element; XML knows only &amp; &lt; &gt; &quot; &apos; and &#N;";
  const bool cdata = text.compare(at, 9, "<![CDATA[") == 0;
  if (code == XML_ERROR_SYNTAX && at < n && (text[at] != '<' || cdata))
    return "text or CDATA outside the root element";
  if (code != XML_ERROR_INVALID_TOKEN) return "";
  if (at >= 2 && text.compare(at - 2, 2, "--") == 0) return "\"--\" inside a comment";
  const auto c = at < n ? static_cast<unsigned char>(text[at]) : 0;
  if (c == '<') return "a < inside an attribute value (write &lt;)";
  if (c != 0 && c < 0x20 && c != '\t' && c != '\n' && c != '\r') return "a control character";
  if (c >= 0x80) return "bytes that are not UTF-8";
  // An & that starts no entity: expat stops where the would-be name ends.
  for (long k = at - 1; k >= 0 && k >= at - 64; --k) {
    const char b = text[k];
    if (b == '&') return "a bare & (write &amp;)";
    if (b == ' ' || b == '"' || b == '\'' || b == '<' || b == '>' || b == '\n') break;
  }
  return "";
}

}  // namespace

std::optional<XmlSyntaxError> xml_well_formedness_error(const std::string& text) {
  std::unique_ptr<XML_ParserStruct, decltype(&XML_ParserFree)> p(XML_ParserCreate("UTF-8"),
                                                                  &XML_ParserFree);
  if (!p) return XmlSyntaxError{1, 1, "cannot check the XML (out of memory)"};
  // XML_Parse takes an int length: feed the text in pieces of at most 1 GiB.
  constexpr std::size_t kPiece = std::size_t(1) << 30;
  XML_Status status = XML_STATUS_OK;
  for (std::size_t at = 0; status == XML_STATUS_OK;) {
    const std::size_t len = std::min(kPiece, text.size() - at);
    const bool last = at + len == text.size();
    status = XML_Parse(p.get(), text.data() + at, static_cast<int>(len), last);
    at += len;
    if (last) break;
  }
  if (status == XML_STATUS_OK) return std::nullopt;
  XmlSyntaxError e;
  e.line = static_cast<long>(XML_GetCurrentLineNumber(p.get()));
  e.column = static_cast<long>(XML_GetCurrentColumnNumber(p.get())) + 1;
  e.what = XML_ErrorString(XML_GetErrorCode(p.get()));
  const std::string hint = what_is_at(text, static_cast<long>(XML_GetCurrentByteIndex(p.get())),
                                      XML_GetErrorCode(p.get()));
  if (!hint.empty()) e.what += ": " + hint;
  return e;
}

}  // namespace talus
