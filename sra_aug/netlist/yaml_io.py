"""YAML 1.2 reading with a position for every key and value, and deterministic writing.

Reading composes the node tree with ruamel.yaml and builds plain Python values from it by the
YAML 1.2 core schema (:mod:`sra_aug.netlist.scalars`), so ``NO`` stays a string and ``1e3`` is a
number. Duplicate keys, anchors/aliases (a 300-byte alias bomb expands to gigabytes), explicit
tags and merge keys are refused. Writing is our own small emitter: block style at the top,
one flow-style line per component, connection, fault and requirement, so that the diff between
a nominal and an augmented model shows exactly the entries that changed.
"""

from __future__ import annotations

import io
from typing import Any

from ruamel.yaml import YAML
from ruamel.yaml.composer import Composer
from ruamel.yaml.error import MarkedYAMLError, YAMLError
from ruamel.yaml.nodes import MappingNode, ScalarNode, SequenceNode

from sra_aug.errors import InputError
from sra_aug.netlist.model import SourceMap, SourcePos
from sra_aug.netlist.scalars import format_number, json_quote, resolve_scalar

_MAX_DEPTH = 64
#: Most YAML nodes (scalars, lists, mappings) one file may have. The byte cap of the loader bounds
#: the text, not the work: a 20 MB flow list of 10 M numbers would take many minutes and gigabytes
#: to compose. The largest bundled model has a few hundred nodes; this allows ~10 000 components.
#: Counted first by libyaml's C parser where PyYAML has it (a 20 MB file is refused in about a
#: second), and always while composing (ruamel's pure-Python composer takes ~0.1 ms per node).
MAX_NODES = 100_000
_CORE = "tag:yaml.org,2002:"
_KNOWN_TAGS = frozenset(_CORE + t for t in ("str", "int", "float", "bool", "null", "seq", "map", "timestamp"))


def _pos(file: str, node: Any) -> SourcePos:
    return SourcePos(file=file, line=node.start_mark.line + 1, col=node.start_mark.column + 1)


class _CountingComposer(Composer):
    """A composer that stops at :data:`MAX_NODES` nodes, while composing (before the cost)."""

    nodes = 0

    def compose_node(self, parent: Any, index: Any) -> Any:
        self.nodes += 1
        if self.nodes > MAX_NODES:
            mark = self.parser.peek_event().start_mark
            raise _TooLarge(SourcePos(file=self.loader.sra_file, line=mark.line + 1, col=mark.column + 1))
        return super().compose_node(parent, index)


class _TooLarge(Exception):
    def __init__(self, pos: SourcePos) -> None:
        self.pos = pos


def _too_large(pos: SourcePos) -> InputError:
    return InputError(f"the file has more than {MAX_NODES} YAML nodes (values, lists, mappings); "
                      "a model is far smaller, so it is refused before it is read", pos)


def _precount(text: str, file: str) -> None:
    """Refuse a file of more than MAX_NODES nodes after counting them with libyaml (fast, in C).

    Only counts: a document libyaml cannot parse is left to ruamel, which reports the error.
    """
    try:
        import yaml as pyyaml
    except ImportError:
        return
    loader = getattr(pyyaml, "CSafeLoader", None)
    if loader is None:
        return
    kinds = (pyyaml.ScalarEvent, pyyaml.SequenceStartEvent, pyyaml.MappingStartEvent, pyyaml.AliasEvent)
    n = 0
    try:
        for event in pyyaml.parse(text, Loader=loader):
            if isinstance(event, kinds):
                n += 1
                if n > MAX_NODES:
                    mark = event.start_mark
                    raise _too_large(SourcePos(file=file, line=mark.line + 1, col=mark.column + 1))
    except pyyaml.YAMLError:
        return


def read_yaml(text: str, file: str) -> tuple[Any, SourceMap]:
    """Parse YAML text into plain values and a SourceMap of every key and value."""
    _precount(text, file)
    yaml = YAML(typ="rt", pure=True)
    yaml.version = (1, 2)
    yaml.max_depth = _MAX_DEPTH
    yaml.Composer = _CountingComposer
    yaml.sra_file = file
    try:
        root = yaml.compose(io.StringIO(text))
    except _TooLarge as err:
        raise _too_large(err.pos) from None
    except MarkedYAMLError as err:
        mark = err.problem_mark or err.context_mark
        line, col = (mark.line + 1, mark.column + 1) if mark is not None else (1, 1)
        raise InputError(f"malformed YAML: {err.problem or err.context}", SourcePos(file=file, line=line, col=col)) from None
    except YAMLError as err:
        raise InputError(f"malformed YAML: {err}", SourcePos(file=file, line=1, col=1)) from None
    smap = SourceMap(file)
    if root is None:
        raise InputError("empty document", SourcePos(file=file, line=1, col=1))
    builder = _Builder(file, smap)
    return builder.value(root, ()), smap


class _Builder:
    """Turns composed nodes into dicts, lists and scalars, recording positions on the way."""

    def __init__(self, file: str, smap: SourceMap) -> None:
        self.file = file
        self.smap = smap

    def check(self, node: Any) -> None:
        if getattr(node, "anchor", None) is not None:
            raise InputError("anchors and aliases are not supported", _pos(self.file, node))
        if str(node.tag) == _CORE + "merge":
            raise InputError("merge keys ('<<') are not supported", _pos(self.file, node))
        if str(node.tag) not in _KNOWN_TAGS:
            raise InputError(f"tag {str(node.tag)!r} is not supported", _pos(self.file, node))

    def value(self, node: Any, path: tuple) -> Any:
        self.check(node)
        self.smap.positions[path] = (node.start_mark.line + 1, node.start_mark.column + 1)
        if isinstance(node, ScalarNode):
            return self.scalar(node)
        if isinstance(node, SequenceNode):
            return [self.value(item, path + (i,)) for i, item in enumerate(node.value)]
        if isinstance(node, MappingNode):
            out: dict[str, Any] = {}
            for knode, vnode in node.value:
                self.check(knode)
                if not isinstance(knode, ScalarNode):
                    raise InputError("mapping keys must be plain names", _pos(self.file, knode))
                key = knode.value
                if key in out:
                    raise InputError(f"duplicate key {key!r}", _pos(self.file, knode))
                self.smap.key_positions[path + (key,)] = (knode.start_mark.line + 1, knode.start_mark.column + 1)
                out[key] = self.value(vnode, path + (key,))
            return out
        raise InputError("unsupported YAML node", _pos(self.file, node))

    def scalar(self, node: ScalarNode) -> Any:
        if node.style is not None or str(node.tag) in (_CORE + "str", _CORE + "timestamp"):
            return node.value
        return resolve_scalar(node.value)


# ---------------------------------------------------------------------------------------------
# writing

_PLAIN_RESOLVER = YAML(typ="rt", pure=True).resolver


def _plain_safe(text: str) -> bool:
    """True if text can be written unquoted in flow context and reads back as this string."""
    if not text or text != text.strip() or not isinstance(resolve_scalar(text), str):
        return False
    if any(c in text for c in ",[]{}#&*!|>'\"%@`:\\") or text[0] in "-?" or not text.isprintable():
        return False
    tag = _PLAIN_RESOLVER.resolve(ScalarNode, text, (True, False))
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
