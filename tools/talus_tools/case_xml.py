"""Edit one attribute of a Talus case file's text (the benches, sweeps and tests make variants
of committed cases this way). Elements inside comments do not count, so a case whose comment
quotes `cone="..."` or `<soil>` is edited where it should be. Python standard library only.

  from talus_tools import case_xml
  text = case_xml.set_attr(text, "constants", "dp", "0.125")
  cone = case_xml.get_attr(text, "soil", "cone")        # None if the attribute is not set
  text = case_xml.set_attr_all(text, "soil", "srf", "1.2")  # every <soil> (several materials)
"""
import re


class CaseXmlError(ValueError):
    pass


def _elements(xml, tag):
    comments = [(m.start(), m.end()) for m in re.finditer(r"<!--.*?-->", xml, re.S)]
    return [m for m in re.finditer(r"<%s\b[^>]*>" % re.escape(tag), xml, re.S)
            if not any(a <= m.start() < b for a, b in comments)]


def _element(xml, tag):
    found = _elements(xml, tag)
    if len(found) != 1:
        raise CaseXmlError("the case needs exactly one <%s> element, found %d" % (tag, len(found)))
    return found[0]


def _with_attr(elem, attr, value):
    apat = _attr_re(attr)
    if apat.search(elem):
        return apat.sub(lambda a: a.group(1) + value + a.group(3), elem)
    close = "/>" if elem.endswith("/>") else ">"
    return elem[: -len(close)].rstrip() + ' %s="%s"%s' % (attr, value, close)


def _attr_re(attr):
    return re.compile(r'(\s%s\s*=\s*")([^"]*)(")' % re.escape(attr))


def get_attr(xml, tag, attr):
    """The value of `attr` on the single element <tag>, or None if it is not set."""
    a = _attr_re(attr).search(_element(xml, tag).group(0))
    return a.group(2) if a else None


def set_attr(xml, tag, attr, value):
    """The case text with `attr` of the single element <tag> set to `value` (added if absent)."""
    m = _element(xml, tag)
    return xml[: m.start()] + _with_attr(m.group(0), attr, value) + xml[m.end():]


def set_attr_all(xml, tag, attr, value):
    """The same on every <tag> element (a case with several soil materials); at least one."""
    found = _elements(xml, tag)
    if not found:
        raise CaseXmlError("the case has no <%s> element" % tag)
    for m in reversed(found):
        xml = xml[: m.start()] + _with_attr(m.group(0), attr, value) + xml[m.end():]
    return xml
