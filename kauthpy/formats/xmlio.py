"""Safe XML reading and typed access to elements, with errors that name file, line and element."""

from __future__ import annotations

import math
import re
from pathlib import Path

from lxml import etree

from ..errors import FormatError, MissingFileError
from ..fileio import MISSING, path_kind

_MAX_BYTES = 64 * 1024 * 1024
# Kautham's Tiago files declare version="1" (sic); pugixml accepts it, libxml2 does not.
_BAD_VERSION = re.compile(rb'^(\s*<\?xml[^>]*?version\s*=\s*["\'])1(["\'])')


def _parser() -> etree.XMLParser:
    return etree.XMLParser(resolve_entities=False, no_network=True, load_dtd=False,
                           dtd_validation=False, huge_tree=False, remove_comments=True,
                           remove_pis=True)


_DECLARED = re.compile(rb"<\?xml[^>]*?encoding\s*=\s*[\"']([^\"']+)[\"']")


_NO_ENTITIES = "XML entity declarations are not allowed (they are never expanded)"


_COMMENT = re.compile(rb"<!--.*?-->", re.S)


def _uncommented(data: bytes) -> bytes:
    """The document with its comments blanked (newlines kept, so lines still count)."""
    return _COMMENT.sub(lambda m: re.sub(rb"[^\n]", b" ", m.group()), data) if b"<!--" in data else data


def _line_of(data: bytes, mark: bytes) -> int:
    """The line of the first `mark` outside comments (of the <!DOCTYPE when there is none; else 1)."""
    text = _uncommented(data)
    at = text.find(mark)
    at = text.find(b"<!DOCTYPE") if at < 0 else at
    return text.count(b"\n", 0, at) + 1 if at >= 0 else 1


def parse_xml_bytes(data: bytes, file: str) -> etree._Element:
    """Parse XML bytes safely (no DTD entities, no network) and return the root element."""
    data = _BAD_VERSION.sub(rb"\g<1>1.0\g<2>", data, count=1)
    try:
        root = etree.fromstring(data, _parser())
    except etree.XMLSyntaxError as exc:
        line = exc.lineno or None
        msg = exc.msg or str(exc)
        if "entit" in msg.lower() and b"<!ENTITY" in _uncommented(data):   # libxml2's guard against a bomb
            raise FormatError(_NO_ENTITIES, file=file, line=_line_of(data, b"<!ENTITY")) from None
        declared = _DECLARED.match(data)
        if declared and data[:1] == b"<":       # 8-bit bytes under a declaration of UTF-16 or UTF-32
            enc = declared.group(1).decode("ascii", "replace")
            if enc.upper().replace("-", "").startswith(("UTF16", "UTF32", "UCS")):
                msg = f"the file declares encoding {enc!r} but its bytes are 8-bit text; fix the declaration"
        raise FormatError(f"malformed XML: {msg}", file=file, line=line) from None
    if root is None:
        raise FormatError("empty XML document", file=file)
    info = root.getroottree().docinfo
    dtd = info.internalDTD
    if dtd is not None and list(dtd.iterentities()):
        raise FormatError(_NO_ENTITIES, file=file, line=_line_of(data, b"<!ENTITY"))
    if dtd is not None and (b"<!ATTLIST" in data or any(True for e in dtd.iterelements() if any(e.iterattributes()))):
        raise FormatError("XML attribute declarations (<!ATTLIST>) are not allowed: their defaults would add "
                          "attributes the file does not write (Kautham ignores them)", file=file,
                          line=_line_of(data, b"<!ATTLIST"))
    if info.system_url or info.public_id:
        raise FormatError("an external DTD is not allowed (its entities are never loaded or expanded)", file=file,
                          line=_line_of(data, b"<!DOCTYPE"))
    for ent in root.iter(etree.Entity):
        raise FormatError(f"entity reference {ent.text} is not allowed (entities are never expanded)",
                          file=file, line=ent.sourceline)
    return root


def parse_xml(path: str | Path, what: str = "XML file", max_bytes: int = _MAX_BYTES) -> etree._Element:
    """Read and safely parse an XML file, raising clear errors for missing or malformed files."""
    p = Path(path)
    kind = path_kind(p)
    if kind == MISSING:
        raise MissingFileError(f"{what} not found", file=str(p))
    if kind is not None:
        raise MissingFileError(f"{what} expected, found {kind}", file=str(p))
    size = p.stat().st_size
    if size > max_bytes:
        raise FormatError(f"{what} is {size} bytes, larger than the {max_bytes} allowed", file=str(p))
    return parse_xml_bytes(p.read_bytes(), str(p))


def tag(el) -> str:
    """Return the local tag name of an element ('' for comments and entities)."""
    t = el.tag
    return t if isinstance(t, str) else ""


def children(el, name: str | None = None) -> list:
    """Return the element children of `el`, optionally only those with tag `name`."""
    return [c for c in el if isinstance(c.tag, str) and (name is None or c.tag == name)]


def child(el, name: str):
    """Return the first child called `name`, or None."""
    for c in el:
        if c.tag == name:
            return c
    return None


NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?", re.ASCII)   # a decimal number, as C reads one


def decimal(text: str | None) -> float | None:
    """The value of a decimal number written in ASCII ('1e-3', '.5', '-2'), else None: Python's float()
    also takes '1_0', 'infinity' and other scripts' digits, which Kautham's C reader does not."""
    if text is None:
        return None
    text = text.strip()
    return float(text) if NUMBER.fullmatch(text) else None


def nonfinite_word(text: str | None) -> bool:
    """True for 'nan', 'inf', '-Infinity' and the like (a number, but not a finite one)."""
    return (text or "").strip().lower().lstrip("+-") in ("nan", "inf", "infinity")


def to_float(text: str | None, *, file: str, el, what: str) -> float:
    """Parse a finite float, or raise FormatError naming the element and what was found."""
    value = decimal(text)
    if value is None:
        if nonfinite_word(text):
            raise FormatError(f"{what}: expected a finite number, found {text!r}", file=file,
                              line=el.sourceline, element=tag(el))
        raise FormatError(f"{what}: expected a number, found {text!r}", file=file,
                          line=el.sourceline, element=tag(el)) from None
    if not math.isfinite(value):
        raise FormatError(f"{what}: expected a finite number, found {text!r}", file=file,
                          line=el.sourceline, element=tag(el))
    return value


def attr_float(el, name: str, default: float | None, *, file: str) -> float:
    """Return attribute `name` of `el` as a float; `default` when absent (None: required)."""
    text = el.get(name)
    if text is None or (text.strip() == "" and default is not None):
        if default is None:
            raise FormatError(f"missing attribute '{name}'", file=file, line=el.sourceline,
                              element=tag(el))
        return default
    return to_float(text.strip(), file=file, el=el, what=f"attribute '{name}'")


MAX_NUMBER = 1e6   # lengths, angles, coordinates, scales in Kautham's files: larger ones are mistakes (and overflow)
MIN_SCALE = 1e-9          # a smaller scale (of a model or a mesh axis) leaves nothing to collide
MIN_TIME = 1e-6           # seconds: OMPL's clocks count microseconds; a shorter limit is no time at all


def attr_bounded(el, name: str, default: float | None, *, file: str, positive: bool = False,
                 error: type = FormatError) -> float:
    """attr_float at most MAX_NUMBER in size (and > 0 when `positive`); `error` names the file kind."""
    v = attr_float(el, name, default, file=file)
    if not abs(v) <= MAX_NUMBER or (positive and not v > 0):
        want = "a positive number" if positive else "a number"
        raise error(f"attribute '{name}': expected {want} of at most {MAX_NUMBER:g} in size, found {v:g}",
                    file=file, line=el.sourceline, element=tag(el))
    return v


def attr_str(el, name: str, *, file: str, default: str | None = None) -> str:
    """Return attribute `name` as text; raise when it is required and absent or empty."""
    text = el.get(name)
    if text is None or text.strip() == "":
        if default is None:
            raise FormatError(f"missing attribute '{name}'", file=file, line=el.sourceline,
                              element=tag(el))
        return default
    return text.strip()


def text_floats(el, *, file: str, what: str | None = None) -> list[float]:
    """Parse the whitespace-separated numbers of an element's text."""
    text = (el.text or "").split()
    what = what or f"<{tag(el)}> text"
    return [to_float(t, file=file, el=el, what=what) for t in text]


def attr_bool(el, name: str, default: bool, *, file: str) -> bool:
    """Return a boolean attribute ('true'/'false'/'1'/'0')."""
    text = el.get(name)
    if text is None:
        return default
    t = text.strip().lower()
    if t in ("true", "1", "yes"):
        return True
    if t in ("false", "0", "no"):
        return False
    raise FormatError(f"attribute '{name}': expected true or false, found {text!r}", file=file,
                      line=el.sourceline, element=tag(el))
