"""Edit one attribute of a Talus case file's text (the benches, sweeps and tests make variants
of committed cases this way). Elements inside comments do not count, so a case whose comment
quotes `cone="..."` or `<soil>` is edited where it should be. Python standard library only.

  from talus_tools import case_xml
  text = case_xml.set_attr(text, "constants", "dp", "0.125")
  cone = case_xml.get_attr(text, "soil", "cone")        # None if the attribute is not set
"""
import re


class CaseXmlError(ValueError):
    pass


def _element(xml, tag):
    comments = [(m.start(), m.end()) for m in re.finditer(r"<!--.*?-->", xml, re.S)]
    found = [m for m in re.finditer(r"<%s\b[^>]*>" % re.escape(tag), xml, re.S)
             if not any(a <= m.start() < b for a, b in comments)]
    if len(found) != 1:
        raise CaseXmlError("the case needs exactly one <%s> element, found %d" % (tag, len(found)))
    return found[0]


def _attr_re(attr):
    return re.compile(r'(\s%s\s*=\s*")([^"]*)(")' % re.escape(attr))


def get_attr(xml, tag, attr):
    """The value of `attr` on the single element <tag>, or None if it is not set."""
    a = _attr_re(attr).search(_element(xml, tag).group(0))
    return a.group(2) if a else None


def set_attr(xml, tag, attr, value):
    """The case text with `attr` of the single element <tag> set to `value` (added if absent)."""
    m = _element(xml, tag)
    elem = m.group(0)
    apat = _attr_re(attr)
    if apat.search(elem):
        new = apat.sub(lambda a: a.group(1) + value + a.group(3), elem)
    else:
        close = "/>" if elem.endswith("/>") else ">"
        new = elem[: -len(close)].rstrip() + ' %s="%s"%s' % (attr, value, close)
    return xml[: m.start()] + new + xml[m.end():]
