"""The netlist as XML: the same content as YAML, read and written with lxml.

The mapping is derived from the pydantic models (see docs/format.md): a model is an element,
its scalar fields are attributes, ``description``/``doc`` are text elements, a dictionary is a
list of ``<param name="R">1 kOhm</param>``-style entries (a dictionary of records: repeated
elements with a ``name`` attribute, ``<parameter name="c" unit="N/m"/>``), a list of models is
repeated child elements, a free-form dictionary (``before``, ``scale_method``) is JSON text. Scalars follow the
YAML 1.2 core rules of :mod:`sra_aug.netlist.scalars`, so YAML <-> XML is lossless.

Reading is hardened: any DOCTYPE is rejected before parsing, entities are never resolved,
nothing is fetched from the network, XInclude is never processed (its elements are errors).
"""

from __future__ import annotations

import json
import types
import typing
from dataclasses import dataclass
from typing import Any, Literal, Union

from lxml import etree
from pydantic import BaseModel

from sra_aug.errors import InputError
from sra_aug.netlist.model import (
    Change,
    Component,
    Experiment,
    Fault,
    Netlist,
    Profile,
    Requirement,
    SourceMap,
    SourcePos,
    Subsystem,
    TypeParameter,
    TypeVariable,
    UserType,
)
from sra_aug.netlist import yaml_io
from sra_aug.netlist.scalars import format_number, resolve_scalar

ROOT_TAG = "netlist"
TEXT_FIELDS = ("description", "doc")

#: Element tag of each model, and of the entries of each dict/list field.
MODEL_TAGS: dict[type[BaseModel], str] = {
    Netlist: ROOT_TAG, Component: "component", Experiment: "experiment", Subsystem: "subsystem",
    Fault: "fault", Profile: "profile", Requirement: "requirement", Change: "change",
    UserType: "type", TypeParameter: "parameter", TypeVariable: "variable",
}
ENTRY_TAGS: dict[str, str] = {
    "params": "param", "init": "init", "guess": "guess", "aliases": "alias", "expose": "expose", "coefficients": "coefficient",
    "outputs": "output", "assertions": "assert", "of": "of", "connections": "connect",
    "equations": "equation",
}
PORT_TAG = "port"
ROW_TAG = "row"
LIST_TAG = "list"


@dataclass(frozen=True)
class FieldForm:
    """How one model field appears in XML."""

    name: str  # the document key (the pydantic alias where there is one)
    kind: Literal["attr", "text", "dict", "strings", "connections", "models", "model", "json", "named"]
    tag: str | None = None  # child tag (entries, repeated models, text or json element)
    verbatim: bool = False  # attribute or entry text is a plain string, never resolved
    model: type[BaseModel] | None = None
    required: bool = False
    choices: tuple[str, ...] = ()


def _args(annotation: Any) -> tuple:
    return typing.get_args(annotation)


def _is_union(annotation: Any) -> bool:
    return typing.get_origin(annotation) in (Union, types.UnionType)


def _string_only(annotation: Any) -> tuple[bool, tuple[str, ...]]:
    """(True, choices) if the annotation admits only strings (str, Literal, optionally None)."""
    members = [a for a in _args(annotation) if a is not type(None)] if _is_union(annotation) else [annotation]
    choices: list[str] = []
    for m in members:
        if m is str:
            continue
        if typing.get_origin(m) is Literal and all(isinstance(x, str) for x in _args(m)):
            choices += _args(m)
            continue
        return False, ()
    return True, tuple(choices) if all(m is not str for m in members) else ()


def field_forms(model: type[BaseModel]) -> list[FieldForm]:
    """The XML form of each field of a model, in field order."""
    out = []
    for name, info in model.model_fields.items():
        key = info.alias or name
        ann = info.annotation
        origin = typing.get_origin(ann)
        required = info.is_required()
        if name in TEXT_FIELDS:
            out.append(FieldForm(key, "text", tag=key, required=required))
        elif isinstance(ann, type) and issubclass(ann, BaseModel):
            out.append(FieldForm(key, "model", tag=MODEL_TAGS[ann], model=ann, required=required))
        elif origin is dict and _args(ann)[1] is Any:
            out.append(FieldForm(key, "json", tag=key))
        elif _is_union(ann) and any(typing.get_origin(a) is dict for a in _args(ann)):
            out.append(FieldForm(key, "json", tag=key))
        elif origin is dict and isinstance(_args(ann)[1], type) and issubclass(_args(ann)[1], BaseModel):
            item = _args(ann)[1]  # named records: repeated elements with a name attribute
            out.append(FieldForm(key, "named", tag=MODEL_TAGS[item], model=item))
        elif origin is dict:
            verbatim, _ = _string_only(_args(ann)[1])
            out.append(FieldForm(key, "dict", tag=ENTRY_TAGS[name], verbatim=verbatim))
        elif origin is list:
            item = _args(ann)[0]
            if isinstance(item, type) and issubclass(item, BaseModel):
                out.append(FieldForm(key, "models", tag=MODEL_TAGS[item], model=item))
            elif typing.get_origin(item) is list:
                out.append(FieldForm(key, "connections", tag=ENTRY_TAGS[name]))
            else:
                out.append(FieldForm(key, "strings", tag=ENTRY_TAGS[name], verbatim=True))
        else:
            verbatim, choices = _string_only(ann)
            out.append(FieldForm(key, "attr", verbatim=verbatim, required=required, choices=choices))
    return out


_FORMS = {m: field_forms(m) for m in MODEL_TAGS}


# ---------------------------------------------------------------------------------------------
# writing

def _scalar_text(value: Any) -> str:
    if isinstance(value, (bool, int, float)):
        return format_number(value)
    text = str(value)
    if text.startswith("'") or not isinstance(resolve_scalar(text), str):
        return "'" + text.replace("'", "''") + "'"
    return text


def _set_value(el: etree._Element, value: Any, verbatim: bool) -> None:
    if isinstance(value, list):
        if value and all(isinstance(r, list) for r in value):
            for row in value:
                etree.SubElement(el, ROW_TAG).text = " ".join(format_number(x) for x in row)
        else:
            etree.SubElement(el, LIST_TAG).text = " ".join(format_number(x) for x in value)
    else:
        el.text = str(value) if verbatim else _scalar_text(value)


def _element(model: type[BaseModel], data: dict[str, Any]) -> etree._Element:
    el = etree.Element(MODEL_TAGS[model])
    _fill(el, model, data)
    return el


def _fill(el: etree._Element, model: type[BaseModel], data: dict[str, Any]) -> None:
    for form in _FORMS[model]:
        if form.name not in data:
            continue
        value = data[form.name]
        if form.kind == "attr":
            if value is not None:
                el.set(form.name, str(value) if form.verbatim else _scalar_text(value))
        elif form.kind == "text":
            if value is not None:
                etree.SubElement(el, form.tag).text = value
        elif form.kind == "json":
            if value is not None:
                etree.SubElement(el, form.tag).text = json.dumps(value, ensure_ascii=False)
        elif form.kind == "model":
            el.append(_element(form.model, value))
        elif form.kind == "models":
            for item in value:
                el.append(_element(form.model, item))
        elif form.kind == "named":
            for key, item in value.items():
                entry = etree.SubElement(el, form.tag, name=key)
                _fill(entry, form.model, item)
        elif form.kind == "dict":
            for key, v in value.items():
                entry = etree.SubElement(el, form.tag, name=key)
                _set_value(entry, v, form.verbatim)
        elif form.kind == "strings":
            for s in value:
                etree.SubElement(el, form.tag).text = s
        elif form.kind == "connections":
            for conn in value:
                c = etree.SubElement(el, form.tag)
                for ref in conn:
                    etree.SubElement(c, PORT_TAG).text = ref


def dump_xml(data: dict[str, Any]) -> str:
    """The XML document of a netlist dictionary (as from ``model_dump(by_alias=True)``)."""
    try:
        root = _element(Netlist, data)
    except ValueError as err:  # lxml refuses control characters, which XML 1.0 cannot hold
        raise InputError(f"cannot write as XML: {err}") from None
    return etree.tostring(root, pretty_print=True, xml_declaration=True, encoding="UTF-8").decode("utf-8")


# ---------------------------------------------------------------------------------------------
# reading

_XINCLUDE_NS = "http://www.w3.org/2001/XInclude"


#: Most elements plus attributes one XML file may have (as YAML's node ceiling, see yaml_io):
#: counted while parsing, so a 20 MB file of millions of elements stops early and small.
MAX_NODES = yaml_io.MAX_NODES
_FEED = 1 << 16


def _parse(data: bytes, file: str):
    """The root element, parsed in chunks with the element count checked after each chunk."""
    parser = etree.XMLPullParser(
        events=("start",), resolve_entities=False, no_network=True, load_dtd=False, dtd_validation=False,
        huge_tree=False, remove_comments=True, remove_pis=True, remove_blank_text=False,
    )
    n = 0
    for k in range(0, len(data), _FEED):
        parser.feed(data[k : k + _FEED])
        for _event, el in parser.read_events():
            n += 1 + len(el.attrib)
            if n > MAX_NODES:
                raise InputError(f"the file has more than {MAX_NODES} XML elements and attributes; a model is far "
                                 "smaller, so it is refused before it is read", SourcePos(file=file, line=el.sourceline or 1, col=1))
    return parser.close()


class _Reader:
    """Walks the element tree into the document dictionary, recording positions."""

    def __init__(self, file: str, text: str) -> None:
        self.file = file
        self.lines = text.splitlines()
        self.smap = SourceMap(file)

    def col(self, line: int, needle: str) -> int:
        if 1 <= line <= len(self.lines):
            found = self.lines[line - 1].find(needle)
            if found >= 0:
                return found + 1
        return 1

    def here(self, el: etree._Element) -> tuple[int, int]:
        line = el.sourceline or 1
        name = etree.QName(el).localname if isinstance(el.tag, str) else ""
        return line, self.col(line, f"<{el.prefix}:{name}" if el.prefix else f"<{name}")

    def error(self, msg: str, el: etree._Element) -> InputError:
        line, col = self.here(el)
        return InputError(msg, SourcePos(file=self.file, line=line, col=col))

    def mark(self, path: tuple, el: etree._Element) -> None:
        self.smap.positions[path] = self.here(el)
        self.smap.key_positions[path] = self.here(el)

    def check(self, el: Any) -> None:
        if not isinstance(el.tag, str):
            raise self.error("entity references are not supported", el.getparent())
        if el.tag.startswith("{"):
            what = "XInclude is not supported" if el.tag.startswith("{" + _XINCLUDE_NS) else "namespaced elements are not supported"
            raise self.error(what, el)

    def leaf(self, el: etree._Element) -> None:
        """An element that holds only text."""
        for c in el:
            self.check(c)
            raise self.error(f"<{el.tag}> holds only text, not <{c.tag}>", c)

    def scalar(self, text: str | None, verbatim: bool) -> Any:
        text = text or ""
        if verbatim:
            return text
        if len(text) >= 2 and text.startswith("'") and text.endswith("'"):
            return text[1:-1].replace("''", "'")
        value = resolve_scalar(text)
        return "" if value is None else value

    def entry_value(self, el: etree._Element, verbatim: bool) -> Any:
        children = list(el)
        for c in children:
            self.check(c)
            self.leaf(c)
        if not children:
            return self.scalar(el.text, verbatim)
        tags = {c.tag for c in children}
        if tags == {ROW_TAG}:
            return [self.numbers(c) for c in children]
        if tags == {LIST_TAG} and len(children) == 1:
            return self.numbers(children[0])
        raise self.error(f"<{el.tag}> holds a value, one <{LIST_TAG}> or <{ROW_TAG}> elements", children[0])

    def numbers(self, el: etree._Element) -> list[Any]:
        return [resolve_scalar(tok) for tok in (el.text or "").split()]

    def model(self, el: etree._Element, model: type[BaseModel], path: tuple) -> dict[str, Any]:
        self.mark(path, el)
        forms = _FORMS[model]
        by_attr = {f.name: f for f in forms if f.kind == "attr"}
        by_tag = {f.tag: f for f in forms if f.kind != "attr"}
        out: dict[str, Any] = {}
        line = el.sourceline or 1
        for name, text in el.attrib.items():
            form = by_attr.get(name)
            pos = (line, self.col(line, f"{name}="))
            self.smap.positions[path + (name,)] = pos
            self.smap.key_positions[path + (name,)] = pos
            out[name] = self.scalar(text, form.verbatim if form else True)
        counters: dict[str, int] = {}
        for child in el:
            self.check(child)
            form = by_tag.get(child.tag)
            if form is None:
                known = ", ".join(f"<{t}>" for t in by_tag) or "none"
                raise self.error(f"unknown element <{child.tag}> in <{el.tag}> (known: {known})", child)
            key = form.name
            if form.kind in ("text", "json", "strings"):
                self.leaf(child)
            if form.kind in ("text", "json", "model"):
                if key in out:
                    raise self.error(f"<{child.tag}> given twice", child)
                self.mark(path + (key,), child)
                if form.kind == "text":
                    out[key] = child.text or ""
                elif form.kind == "json":
                    try:
                        out[key] = json.loads(child.text or "null")
                    except json.JSONDecodeError as err:
                        raise self.error(f"<{child.tag}> must hold JSON: {err.msg}", child) from None
                else:
                    out[key] = self.model(child, form.model, path + (key,))
            elif form.kind == "models":
                i = counters.get(key, 0)
                counters[key] = i + 1
                out.setdefault(key, []).append(self.model(child, form.model, path + (key, i)))
            elif form.kind in ("named", "dict"):
                name = child.get("name")
                if name is None:
                    raise self.error(f"<{child.tag}> needs a name attribute", child)
                entries = out.setdefault(key, {})
                if name in entries:
                    raise self.error(f"duplicate key {name!r}", child)
                if form.kind == "named":  # a record with its name as an attribute
                    entries[name] = self.model(child, form.model, path + (key, name))
                    del entries[name]["name"]
                else:
                    self.mark(path + (key, name), child)
                    entries[name] = self.entry_value(child, form.verbatim)
            elif form.kind == "strings":
                items = out.setdefault(key, [])
                self.mark(path + (key, len(items)), child)
                items.append(child.text or "")
            else:  # connections
                conns = out.setdefault(key, [])
                cpath = path + (key, len(conns))
                self.mark(cpath, child)
                refs = []
                for k, port in enumerate(child):
                    self.check(port)
                    if port.tag != PORT_TAG:
                        raise self.error(f"<{child.tag}> holds only <{PORT_TAG}> elements", port)
                    self.leaf(port)
                    self.mark(cpath + (k,), port)
                    refs.append(port.text or "")
                conns.append(refs)
        return out


def refuse_doctype(data: bytes, file: str) -> None:
    """InputError at the first DOCTYPE or entity declaration: no entity expansion, no external fetches."""
    for marker in (b"<!DOCTYPE", b"<!ENTITY"):
        at = data.find(marker)
        if at >= 0:
            line = data[:at].count(b"\n") + 1
            col = at - data.rfind(b"\n", 0, at)
            raise InputError("a DOCTYPE or entity declaration is not allowed", SourcePos(file=file, line=line, col=col))


def read_xml(data: bytes, file: str) -> tuple[dict[str, Any], SourceMap]:
    """Parse our XML form into the document dictionary and its SourceMap."""
    refuse_doctype(data, file)
    try:
        root = _parse(data, file)
    except etree.XMLSyntaxError as err:
        line, col = err.position if err.position else (1, 1)
        raise InputError(f"malformed XML: {err.msg}", SourcePos(file=file, line=line or 1, col=max(col, 1))) from None
    text = data.decode("utf-8", errors="replace")
    reader = _Reader(file, text)
    if root.getroottree().docinfo.doctype:
        raise reader.error("a DOCTYPE is not allowed", root)
    reader.check(root)
    if root.tag != ROOT_TAG:
        raise reader.error(f"the root element must be <{ROOT_TAG}>, not <{root.tag}>", root)
    return reader.model(root, Netlist, ()), reader.smap
