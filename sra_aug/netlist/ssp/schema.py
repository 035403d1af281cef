"""Validation against the official SSP XML Schemas shipped in ``sra_aug/schemas/ssp/<version>/``.

The SSD schema admits the inline ``ssv:ParameterSet`` only through a lax wildcard (XML Schema
1.0 cannot say more), so validation uses a small wrapper schema that imports both the SSD and
the parameter-values schema: a lax wildcard is then checked wherever a declaration is known.
Errors name the line of the offending element.
"""

from __future__ import annotations

from functools import lru_cache

from lxml import etree

from sra_aug.errors import InputError
from sra_aug.netlist.model import SourcePos
from sra_aug.netlist.schema import SCHEMA_DIR as PACKAGE_SCHEMA_DIR
from sra_aug.netlist.ssp.mapping import SSD_NS, SSV_NS, VERSIONS

SCHEMA_DIR = PACKAGE_SCHEMA_DIR / "ssp"

#: At most this many schema errors are listed in one message.
_MAX_LISTED = 5


@lru_cache(maxsize=None)
def schema(version: str) -> etree.XMLSchema:
    """The compiled schema of one SSP version ('1.0' or '2.0')."""
    if version not in VERSIONS:
        raise ValueError(f"unknown SSP version {version!r}")
    folder = SCHEMA_DIR / version
    wrapper = (
        '<xs:schema xmlns:xs="http://www.w3.org/2001/XMLSchema">'
        f'<xs:import namespace="{SSD_NS}" schemaLocation="{(folder / "SystemStructureDescription.xsd").as_uri()}"/>'
        f'<xs:import namespace="{SSV_NS}" schemaLocation="{(folder / "SystemStructureParameterValues.xsd").as_uri()}"/>'
        "</xs:schema>"
    )
    parser = etree.XMLParser(resolve_entities=False, no_network=True, load_dtd=False)
    return etree.XMLSchema(etree.fromstring(wrapper.encode(), parser))


def schema_errors(root: etree._Element, version: str) -> list[tuple[int, str]]:
    """(line, message) of every schema violation of the document at ``root``."""
    checker = schema(version)
    if checker.validate(root):
        return []
    return [(e.line, e.message) for e in checker.error_log]


def validate(root: etree._Element, version: str, file: str) -> None:
    """Raise an InputError at the first schema violation, listing a few more."""
    errors = schema_errors(root, version)
    if not errors:
        return
    line, msg = errors[0]
    more = "; ".join(f"line {ln}: {m}" for ln, m in errors[1:_MAX_LISTED])
    extra = f" (also {more})" if more else ""
    if len(errors) > _MAX_LISTED:
        extra += f" and {len(errors) - _MAX_LISTED} more"
    raise InputError(f"not a valid SSP {version} SSD: {msg}{extra}", SourcePos(file=file, line=max(line, 1), col=1))
