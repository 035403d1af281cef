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
a name that does not exist in the model is reported at ``file:line:col``. The keys after
``rules`` belong to the rules: each rule's options class (:mod:`sra_aug.rules.base`) reads,
validates and writes its own, and the Selection holds one record per class.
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
    """What to augment: the part every rule reads, and each rule's own options.

    ``options`` holds one options record per rule options class (see :mod:`sra_aug.rules.base`);
    a class not in it has its defaults. Records equal to their defaults are dropped, so two
    selections that mean the same compare equal.
    """

    domains: tuple[str, ...] = tuple(DOMAINS)
    classes: tuple[str, ...] = FAULT_CLASSES
    kinds: tuple[str, ...] = ()
    include: tuple[str, ...] = ()
    exclude: tuple[str, ...] = ()
    rules: tuple[str, ...] = ()
    options: tuple[object, ...] = ()

    def __post_init__(self) -> None:
        for c in self.classes:
            if c not in FAULT_CLASSES:
                raise InputError(f"unknown fault class {c!r} (known: {', '.join(FAULT_CLASSES)})")
        kept = {type(o): o for o in self.options if o != type(o)()}
        object.__setattr__(self, "options", tuple(kept[c] for c in sorted(kept, key=lambda c: c.__qualname__)))

    def option(self, cls: type):
        """This selection's record of the options class ``cls`` (its defaults where none is given)."""
        return next((o for o in self.options if type(o) is cls), None) or cls()

    def with_rule_options(self, *records) -> Selection:
        """This selection with the given options records replacing those of their classes."""
        given = {type(r) for r in records}
        return replace(self, options=tuple(o for o in self.options if type(o) not in given) + records)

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
    return SelectionReader(str(path)).selection(doc)


class SelectionReader:
    """Turns the loaded YAML document into a Selection, keeping positions.

    The common keys it reads itself; each rule options class reads its own keys (``read``) with
    the helpers here, so every error stays located."""

    COMMON_KEYS = ("sra-selection", "domains", "classes", "kinds", "include", "exclude", "rules")

    def __init__(self, file: str) -> None:
        self.file = file

    def pos(self, node, key=None) -> SourcePos:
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
        option_classes = _option_classes()
        known = self.COMMON_KEYS + tuple(k for cls in option_classes for k in cls.KEYS)
        if not isinstance(doc, dict):
            raise InputError("a selection file is a mapping (see `sra augment --help`)", self.pos(doc))
        for key in doc:
            if key not in known:
                raise InputError(f"unknown key {key!r} (known: {', '.join(known)})", self.key_pos(doc, key))
        version = doc.get("sra-selection", SELECTION_VERSION)
        if version != SELECTION_VERSION:
            raise InputError(f"unknown selection format version {version!r}", self.pos(doc, "sra-selection"))
        opts: dict = {}
        if "domains" in doc:
            opts["domains"] = parse_domains(self.strings(doc, "domains"), self.pos(doc, "domains"))
        for key in ("classes", "kinds", "include", "exclude", "rules"):
            if key in doc:
                opts[key] = tuple(self.strings(doc, key))
        self._check_names(doc, "kinds", lambda name: check_kinds((name,)))
        self._check_names(doc, "rules", _check_rule)
        opts["options"] = tuple(cls.read(doc, self) for cls in option_classes)
        try:
            return Selection(**opts)
        except InputError as err:
            raise InputError(err.message, self.pos(doc)) from None

    def _check_names(self, doc, key, check: Callable[[str], None]) -> None:
        """Check each name of a list at its own position (a kind or rule the library lacks)."""
        if key not in doc:
            return
        items = self.list(doc, key)
        for i, name in enumerate(items):
            try:
                check(str(name))
            except InputError as err:
                pos = self.pos(items, i) if isinstance(doc[key], list) else self.pos(doc, key)
                raise InputError(err.message, pos) from None

    def key_pos(self, node, key) -> SourcePos:
        line, col = node.lc.key(key)
        return SourcePos(file=self.file, line=line + 1, col=col + 1)

    def list(self, node, key) -> list:
        value = node[key]
        if isinstance(value, str):
            return [value]
        if not isinstance(value, list):
            raise InputError(f"{key}: expected a list", self.pos(node, key))
        return value

    def strings(self, node, key) -> list[str]:
        items = self.list(node, key)
        for i, item in enumerate(items):
            if not isinstance(item, str):
                raise InputError(f"{key}: expected a name, got {item!r}", self.pos(items, i))
        return [str(s) for s in items]

    def targets(self, node, key) -> tuple[Target, ...]:
        """An explicit list of names or port references, each at its own position."""
        items = self.list(node, key)
        out = []
        for i, item in enumerate(items):
            pos = self.pos(items, i) if isinstance(node[key], list) else self.pos(node, key)
            if not isinstance(item, str):
                raise InputError(f"{key}: expected a name or port reference, got {item!r}", pos)
            out.append(Target(str(item), pos))
        return tuple(out)

    def pairs(self, node, key) -> tuple[Target, ...]:
        """An explicit list of port pairs ``[port, port]``, each at its own position."""
        items = self.list(node, key)
        out = []
        for i, item in enumerate(items):
            pos = self.pos(items, i)
            if not (isinstance(item, list) and len(item) == 2 and all(isinstance(x, str) for x in item)):
                raise InputError(f"{key}: each entry is a pair [port, port], got {item!r}", pos)
            out.append(Target((str(item[0]), str(item[1])), pos))
        return tuple(out)

    def integer(self, node, key) -> int:
        value = node[key]
        if not isinstance(value, int) or isinstance(value, bool):
            raise InputError(f"{key}: expected an integer", self.pos(node, key))
        return value


def _option_classes() -> tuple[type, ...]:
    from sra_aug.rules.pipeline import option_classes  # the pipeline registers the rules and imports this module

    return option_classes()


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
    for cls in _option_classes():
        doc.update(selection.option(cls).document())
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
