"""YAML 1.2 reading with a position for every key and value, and deterministic writing.

Reading walks the parser's event stream (libyaml's C parser through PyYAML where it is built
with it, else PyYAML's pure-Python parser: the same events) and builds plain Python values with
an explicit stack, by the YAML 1.2 core schema (:mod:`sra_aug.netlist.scalars`), so ``NO``
stays a string and ``1e3`` is a number: the parser's own YAML 1.1 tag resolution is never
used. No node tree is composed, so reading is linear in the file and nothing recurses: a
10,000-component model reads in seconds. Duplicate keys, anchors/aliases (a 300-byte alias
bomb expands to gigabytes), explicit tags other than the core ones, merge keys, nesting deeper
than 64, more than MAX_NODES nodes and a second document are refused at their position. Writing is our own small
emitter: block style at the top, one flow-style line per component, connection, fault and
requirement, so that the diff between a nominal and an augmented model shows exactly the
entries that changed.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import lru_cache
from typing import Any

from sra_aug.errors import InputError
from sra_aug.netlist.model import SourceMap, SourcePos
from sra_aug.netlist.scalars import format_number, json_quote, resolve_scalar

_MAX_DEPTH = 64
#: Most YAML nodes (scalars, lists, mappings) one file may have. The byte cap of the loader bounds
#: the text, not the work: a 20 MB flow list of 10 M numbers would take many minutes and gigabytes
#: to compose. The ceiling scales with the component ceiling of resolution (MAX_COMPONENTS =
#: 50,000 in sra_aug.netlist.resolve): NODES_PER_COMPONENT nodes for each, where a component line
#: with parameters and inits and its share of the connections takes about 11 (the 10,000-mass
#: chain: 30,001 components, 330,000 nodes). Counted while the events are walked, before a value
#: is built for the node past the ceiling (docs/decisions.md).
NODES_PER_COMPONENT = 16
MAX_NODES = NODES_PER_COMPONENT * 50_000
_CORE = "tag:yaml.org,2002:"
_KNOWN_TAGS = frozenset(_CORE + t for t in ("str", "int", "float", "bool", "null", "seq", "map", "timestamp"))


def _at(file: str, mark: Any) -> SourcePos:
    return SourcePos(file=file, line=mark.line + 1, col=mark.column + 1)


def _too_large(pos: SourcePos) -> InputError:
    return InputError(f"the file has more than {MAX_NODES} YAML nodes (values, lists, mappings); "
                      "a model is far smaller, so it is refused before it is read", pos)


def read_yaml(text: str, file: str) -> tuple[Any, SourceMap]:
    """Parse YAML text into plain values and a SourceMap of every key and value."""
    import yaml

    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
    smap = SourceMap(file)
    try:
        found, root = _build(loader(text).get_event, file, smap)
    except yaml.MarkedYAMLError as err:
        mark = err.problem_mark or err.context_mark
        line, col = (mark.line + 1, mark.column + 1) if mark is not None else (1, 1)
        raise InputError(f"malformed YAML: {err.problem or err.context}", SourcePos(file=file, line=line, col=col)) from None
    except yaml.YAMLError as err:
        raise InputError(f"malformed YAML: {err}", SourcePos(file=file, line=1, col=1)) from None
    if not found:
        raise InputError("empty document", SourcePos(file=file, line=1, col=1))
    return root, smap


class _Frame:
    """An open sequence or mapping: its value so far, its path, and a mapping's pending key."""

    __slots__ = ("value", "path", "key")

    def __init__(self, value, path: tuple) -> None:
        self.value, self.path, self.key = value, path, None


def _build(next_event: Callable[[], Any], file: str, smap: SourceMap) -> tuple[bool, Any]:
    """(whether the stream held a document, its value) from the parser's events, taken one by
    one from ``next_event`` (the loader's ``get_event``: no generator between it and this loop)."""
    kinds = _event_kinds()
    stack: list[_Frame] = []
    documents = nodes = 0
    root: list = []
    positions, key_positions = smap.positions, smap.key_positions
    plain: dict[str, Any] = {}  # plain scalar text -> its value, resolved once per distinct text
    while True:
        ev = next_event()
        kind = kinds.get(type(ev), _OTHER)
        if kind == _OTHER:
            continue
        if kind == _STREAM_END:
            break
        if kind == _END:
            value = stack.pop().value
        elif kind == _DOCUMENT:
            documents += 1
            if documents > 1:
                raise InputError("malformed YAML: expected a single document in the stream", _at(file, ev.start_mark))
            continue
        else:
            mark = ev.start_mark
            nodes += 1
            if nodes > MAX_NODES:
                raise _too_large(_at(file, mark))
            if kind == _ALIAS or ev.anchor is not None:
                raise InputError("anchors and aliases are not supported", _at(file, mark))
            if ev.tag is not None or (kind == _SCALAR and ev.value == "<<" and not ev.style):
                _check_tag(ev, file)
            top = stack[-1] if stack else None
            if top is not None and top.key is None and type(top.value) is dict:  # a mapping key
                if kind != _SCALAR:
                    raise InputError("mapping keys must be plain names", _at(file, mark))
                key = ev.value
                if key in top.value:
                    raise InputError(f"duplicate key {key!r}", _at(file, mark))
                key_positions[top.path + (key,)] = (mark.line + 1, mark.column + 1)
                top.key = key
                continue
            path = () if top is None else top.path + ((len(top.value),) if top.key is None else (top.key,))
            positions[path] = (mark.line + 1, mark.column + 1)
            if kind != _SCALAR:
                if len(stack) >= _MAX_DEPTH:
                    raise InputError(f"malformed YAML: nested deeper than the maximum depth ({_MAX_DEPTH})",
                                     _at(file, mark))
                stack.append(_Frame({} if kind == _MAPPING else [], path))
                continue
            text = ev.value
            if ev.style or ev.tag in _RAW_TAGS:
                value = text
            elif text in plain:  # the same number or type name recurs on most lines of a model
                value = plain[text]
            else:
                value = plain[text] = resolve_scalar(text)
        if not stack:
            root.append(value)
            continue
        top = stack[-1]
        if top.key is None:
            top.value.append(value)
        else:
            top.value[top.key] = value
            top.key = None
    return bool(root), (root[0] if root else None)


_OTHER, _END, _DOCUMENT, _ALIAS, _SCALAR, _SEQUENCE, _MAPPING, _STREAM_END = range(8)
_RAW_TAGS = (_CORE + "str", _CORE + "timestamp")


@lru_cache(maxsize=1)
def _event_kinds() -> dict:
    from yaml import events as e

    return {e.SequenceEndEvent: _END, e.MappingEndEvent: _END, e.DocumentStartEvent: _DOCUMENT,
            e.AliasEvent: _ALIAS, e.ScalarEvent: _SCALAR, e.SequenceStartEvent: _SEQUENCE,
            e.MappingStartEvent: _MAPPING, e.StreamEndEvent: _STREAM_END}


def _check_tag(ev: Any, file: str) -> None:
    """A merge key or an explicit tag outside the core schema is refused."""
    if ev.tag is None:
        raise InputError("merge keys ('<<') are not supported", _at(file, ev.start_mark))
    if ev.tag not in _KNOWN_TAGS:
        raise InputError(f"tag {ev.tag!r} is not supported", _at(file, ev.start_mark))


# ---------------------------------------------------------------------------------------------
# writing

@lru_cache(maxsize=1)
def _plain_resolver():
    from ruamel.yaml import YAML

    return YAML(typ="rt", pure=True).resolver


def _plain_safe(text: str) -> bool:
    """True if text can be written unquoted in flow context and reads back as this string."""
    if not text or text != text.strip() or not isinstance(resolve_scalar(text), str):
        return False
    if any(c in text for c in ",[]{}#&*!|>'\"%@`:\\") or text[0] in "-?" or not text.isprintable():
        return False
    from ruamel.yaml.nodes import ScalarNode

    tag = _plain_resolver().resolve(ScalarNode, text, (True, False))
    return str(tag) == _CORE + "str"


def _key(text: str) -> str:
    return text if _plain_safe(text) else json_quote(text)


def flow(value: Any) -> str:
    """One value in YAML flow style, deterministic."""
    if isinstance(value, dict):
        return "{" + ", ".join(f"{_key(str(k))}: {flow(v)}" for k, v in value.items()) + "}"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(flow(v) for v in value) + "]"
    if value is None:
        return "null"
    if isinstance(value, (bool, int, float)):
        return format_number(value)
    text = str(value)
    return text if _plain_safe(text) else json_quote(text)


def dump_yaml(data: dict[str, Any]) -> str:
    """The document for a netlist dictionary: top-level block mapping, sections as lists of lines."""
    lines: list[str] = []
    for key, value in data.items():
        if isinstance(value, list) and value and key != "outputs":
            lines.append(f"{_key(key)}:")
            lines.extend(f"  - {flow(item)}" for item in value)
        else:
            lines.append(f"{_key(key)}: {flow(value)}")
    return "\n".join(lines) + "\n"
