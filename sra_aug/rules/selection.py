"""Candidate selection: which domains, fault classes, kinds and components a study augments.

This is the paper's candidate-definition step (Figures 3 and 14). A :class:`Selection` comes
from command-line options or from a selection file, so that a study is reproducible::

    sra-selection: 1
    domains: [elec]                   # short or long names; `mech` = trans + rot
    classes: [component, connector, bridge, signal]
    kinds: [short_to_ground]          # optional; default: each class's default kinds
    include: ['R*']                   # globs on component names or types
    exclude: ['sensor*']
    rules: [component.parametric]     # optional; default: the rules of the classes
    components: [R1]                  # explicit candidates (names or globs) ...
    connectors: {two-pin: [R2.p], one-pin: [L1.n]}   # ... ports, and nodes by a port on them
    bridges: [[R1.p, C1.n]]           # pairs of nodes, each given by a port on it
    signals: [driver.y]               # signal nodes, given by their output (or any port)
    bridge-hops: 1                    # proposed bridges: nodes at most this many components apart

An explicit list replaces the bulk choice for its class; entries keep their source position, so
a name that does not exist in the model is reported at ``file:line:col``.
"""

from __future__ import annotations

import fnmatch
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path

from sra_aug.errors import InputError, file_pos, os_input_error
from sra_aug.library.domains import DOMAINS, resolve_domains
from sra_aug.netlist.model import SourcePos
from sra_aug.rules.kinds import FAULT_CLASSES, check_kinds, nominal_type
from sra_aug.rules.graph import COMPONENT, ModelGraph

SELECTION_VERSION = 1
_MAX_BYTES = 1_000_000


@dataclass(frozen=True)
class Target:
    """An explicit candidate as written: a name, a port reference or a pair of them."""

    value: str | tuple[str, str]
    pos: SourcePos | None = field(default=None, compare=False)


@dataclass(frozen=True)
class Selection:
    """What to augment. ``None`` for an explicit list means: choose in bulk."""

    domains: tuple[str, ...] = tuple(DOMAINS)
    classes: tuple[str, ...] = FAULT_CLASSES
    kinds: tuple[str, ...] = ()
    include: tuple[str, ...] = ()
    exclude: tuple[str, ...] = ()
    rules: tuple[str, ...] = ()
    components: tuple[Target, ...] | None = None
    two_pin: tuple[Target, ...] | None = None
    one_pin: tuple[Target, ...] | None = None
    bridges: tuple[Target, ...] | None = None
    signals: tuple[Target, ...] | None = None
    bridge_hops: int = 1

    def __post_init__(self) -> None:
        for c in self.classes:
            if c not in FAULT_CLASSES:
                raise InputError(f"unknown fault class {c!r} (known: {', '.join(FAULT_CLASSES)})")
        if self.bridge_hops < 1:
            raise InputError(f"bridge-hops must be at least 1, got {self.bridge_hops}")

    def with_options(self, **options) -> Selection:
        """This selection with the given options replaced (command-line flags win over a file)."""
        return replace(self, **{k: v for k, v in options.items() if v is not None})

    def picks(self, graph: ModelGraph, name: str) -> bool:
        """Whether a component is a bulk candidate: nominal, and passing include and exclude.

        Types match by their nominal name also after the component got its counterpart, so a
        second augmentation picks the same components.
        """
        if graph.kind(name) != COMPONENT or graph.is_fault_element(name):
            return False
        typ = nominal_type(graph.ctype(name))
        if self.include and not any(_match(name, typ, pat) for pat in self.include):
            return False
        return not any(_match(name, typ, pat) for pat in self.exclude)

    def covers_physical(self, domain: str | None) -> bool:
        """Whether ``domain`` is a selected physical (non-signal) domain."""
        return domain is not None and not DOMAINS[domain].is_signal and domain in self.domains

    def unmatched(self, graph: ModelGraph) -> list[str]:
        """Warnings for selectors that match nothing in the model."""
        names = [c for c in graph.components() if not graph.is_fault_element(c)]
        out = []
        for label, patterns in (("include", self.include), ("exclude", self.exclude)):
            for pat in patterns:
                if not any(_match(n, nominal_type(graph.ctype(n)), pat) for n in names):
                    out.append(f"--{label} {pat!r} matches no component")
        if self.domains != tuple(DOMAINS):  # only domains the user narrowed to are worth a warning
            present = {p.domain for n in names for p in graph.ctype(n).ports}
            out += [f"domain {d!r}: the model has no {d} ports" for d in self.domains if d not in present]
        return out


def _match(name: str, type_name: str, pattern: str) -> bool:
    return fnmatch.fnmatchcase(name, pattern) or fnmatch.fnmatchcase(type_name, pattern)


def is_glob(text: str) -> bool:
    return any(ch in text for ch in "*?[")


def parse_domains(spec: str | list[str], pos: SourcePos | None = None) -> tuple[str, ...]:
    """Domain names from `elec,mech` or a list; an unknown one is an InputError."""
    try:
        return resolve_domains(spec)
    except ValueError as err:
        raise InputError(str(err), pos) from None


def split_list(spec: str | None) -> tuple[str, ...] | None:
    """'a, b' -> ('a', 'b'); None stays None (the option was not given)."""
    if spec is None:
        return None
    return tuple(s.strip() for s in spec.split(",") if s.strip())


# selection files --------------------------------------------------------------------------------
def load_selection(path: str | Path) -> Selection:
    """Read a selection file (YAML 1.2); every error is located at file:line:col."""
    from ruamel.yaml import YAML
    from ruamel.yaml.error import MarkedYAMLError, YAMLError

    path = Path(path)
    try:
        if path.stat().st_size > _MAX_BYTES:
            raise InputError(f"selection file larger than {_MAX_BYTES} bytes", file_pos(path))
        text = path.read_text(encoding="utf-8")
    except OSError as err:
        raise os_input_error(err, path, "read") from None
    except UnicodeDecodeError:
        raise InputError("file is not valid UTF-8", file_pos(path)) from None
    yaml = YAML(typ="rt")
    yaml.allow_duplicate_keys = False
    try:
        doc = yaml.load(text)
    except MarkedYAMLError as err:
        mark = err.problem_mark or err.context_mark
        where = SourcePos(file=str(path), line=mark.line + 1, col=mark.column + 1) if mark else None
        raise InputError(f"malformed YAML: {err.problem or err.context}", where) from None
    except YAMLError as err:  # errors without a mark, e.g. characters YAML does not allow
        raise InputError(f"malformed YAML: {err}", SourcePos(file=str(path), line=1, col=1)) from None
    return _Reader(str(path)).selection(doc)


class _Reader:
    """Turns the loaded YAML document into a Selection, keeping positions."""

    _KEYS = ("sra-selection", "domains", "classes", "kinds", "include", "exclude", "rules",
             "components", "connectors", "bridges", "signals", "bridge-hops")

    def __init__(self, file: str) -> None:
        self.file = file

    def _pos(self, node, key=None) -> SourcePos:
        lc = getattr(node, "lc", None)
        if lc is None:
            return SourcePos(file=self.file, line=1, col=1)
        if key is None:
            line, col = lc.line, lc.col
        elif isinstance(node, list):
            line, col = lc.item(key)
        else:
            line, col = lc.value(key)
        return SourcePos(file=self.file, line=line + 1, col=col + 1)

    def selection(self, doc) -> Selection:
        if not isinstance(doc, dict):
            raise InputError("a selection file is a mapping (see `sra augment --help`)", self._pos(doc))
        for key in doc:
            if key not in self._KEYS:
                raise InputError(f"unknown key {key!r} (known: {', '.join(self._KEYS)})", self._key_pos(doc, key))
        version = doc.get("sra-selection", SELECTION_VERSION)
        if version != SELECTION_VERSION:
            raise InputError(f"unknown selection format version {version!r}", self._pos(doc, "sra-selection"))
        opts: dict = {}
        if "domains" in doc:
            opts["domains"] = parse_domains(self._strings(doc, "domains"), self._pos(doc, "domains"))
        for key in ("classes", "kinds", "include", "exclude", "rules"):
            if key in doc:
                opts[key] = tuple(self._strings(doc, key))
        self._check_names(doc, "kinds", lambda name: check_kinds((name,)))
        self._check_names(doc, "rules", _check_rule)
        if "components" in doc:
            opts["components"] = self._targets(doc, "components")
        if "signals" in doc:
            opts["signals"] = self._targets(doc, "signals")
        if "connectors" in doc:
            conn = doc["connectors"]
            if not isinstance(conn, dict):
                raise InputError("connectors: expected a mapping with two-pin and one-pin", self._pos(doc, "connectors"))
            for key in conn:
                if key not in ("two-pin", "one-pin"):
                    raise InputError(f"connectors: unknown key {key!r} (known: two-pin, one-pin)", self._key_pos(conn, key))
            opts["two_pin"] = self._targets(conn, "two-pin") if "two-pin" in conn else ()
            opts["one_pin"] = self._targets(conn, "one-pin") if "one-pin" in conn else ()
        if "bridges" in doc:
            opts["bridges"] = self._pairs(doc, "bridges")
        if "bridge-hops" in doc:
            hops = doc["bridge-hops"]
            if not isinstance(hops, int) or isinstance(hops, bool):
                raise InputError("bridge-hops: expected an integer", self._pos(doc, "bridge-hops"))
            opts["bridge_hops"] = hops
        try:
            return Selection(**opts)
        except InputError as err:
            raise InputError(err.message, self._pos(doc)) from None

    def _check_names(self, doc, key, check: Callable[[str], None]) -> None:
        """Check each name of a list at its own position (a kind or rule the library lacks)."""
        if key not in doc:
            return
        items = self._list(doc, key)
        for i, name in enumerate(items):
            try:
                check(str(name))
            except InputError as err:
                pos = self._pos(items, i) if isinstance(doc[key], list) else self._pos(doc, key)
                raise InputError(err.message, pos) from None

    def _key_pos(self, node, key) -> SourcePos:
        line, col = node.lc.key(key)
        return SourcePos(file=self.file, line=line + 1, col=col + 1)

    def _list(self, node, key) -> list:
        value = node[key]
        if isinstance(value, str):
            return [value]
        if not isinstance(value, list):
            raise InputError(f"{key}: expected a list", self._pos(node, key))
        return value

    def _strings(self, node, key) -> list[str]:
        items = self._list(node, key)
        for i, item in enumerate(items):
            if not isinstance(item, str):
                raise InputError(f"{key}: expected a name, got {item!r}", self._pos(items, i))
        return [str(s) for s in items]

    def _targets(self, node, key) -> tuple[Target, ...]:
        items = self._list(node, key)
        out = []
        for i, item in enumerate(items):
            pos = self._pos(items, i) if isinstance(node[key], list) else self._pos(node, key)
            if not isinstance(item, str):
                raise InputError(f"{key}: expected a name or port reference, got {item!r}", pos)
            out.append(Target(str(item), pos))
        return tuple(out)

    def _pairs(self, node, key) -> tuple[Target, ...]:
        items = self._list(node, key)
        out = []
        for i, item in enumerate(items):
            pos = self._pos(items, i)
            if not (isinstance(item, list) and len(item) == 2 and all(isinstance(x, str) for x in item)):
                raise InputError(f"{key}: each entry is a pair [port, port], got {item!r}", pos)
            out.append(Target((str(item[0]), str(item[1])), pos))
        return tuple(out)


def _check_rule(name: str) -> None:
    from sra_aug.rules.pipeline import rule_names  # the pipeline registers the rules and imports this module

    rule_names(Selection(rules=(name,)))


# writing ----------------------------------------------------------------------------------------
def selection_document(selection: Selection) -> dict:
    """The selection as the mapping a selection file holds (what :func:`load_selection` reads).

    Only what differs from the defaults is written, so a saved file stays as short as one written
    by hand; explicit lists are written even when empty (an empty list selects nothing).
    """
    default = Selection()
    doc: dict = {"sra-selection": SELECTION_VERSION}
    for key in ("domains", "classes", "kinds", "include", "exclude", "rules"):
        value = getattr(selection, key)
        if value != getattr(default, key):
            doc[key] = list(value)
    for key, attr in (("components", "components"), ("signals", "signals")):
        if getattr(selection, attr) is not None:
            doc[key] = [t.value for t in getattr(selection, attr)]
    if selection.two_pin is not None or selection.one_pin is not None:
        doc["connectors"] = {"two-pin": [t.value for t in selection.two_pin or ()],
                             "one-pin": [t.value for t in selection.one_pin or ()]}
    if selection.bridges is not None:
        doc["bridges"] = [list(t.value) for t in selection.bridges]
    if selection.bridge_hops != default.bridge_hops:
        doc["bridge-hops"] = selection.bridge_hops
    return doc


def save_selection(selection: Selection, path: str | Path) -> None:
    """Write a selection file atomically (YAML, block style, lists of ports in flow style)."""
    import io

    from ruamel.yaml import YAML
    from ruamel.yaml.comments import CommentedSeq

    from sra_aug.atomic import atomic_write_text

    doc = selection_document(selection)
    if "bridges" in doc:
        doc["bridges"] = [_flow(CommentedSeq(pair)) for pair in doc["bridges"]]
    yaml = YAML()
    yaml.default_flow_style = None
    yaml.width = 4096  # one line per list: no wrapped names
    buf = io.StringIO()
    yaml.dump(doc, buf)
    atomic_write_text(Path(path), buf.getvalue())


def _flow(seq):
    """A pair written inline, ``[R1.p, C1.n]``, as in hand-written files."""
    seq.fa.set_flow_style()
    return seq
