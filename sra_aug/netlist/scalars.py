"""Scalar text <-> value under the YAML 1.2 core schema, shared by the YAML and XML formats.

Both formats write a scalar as text and read it back by the same rule, so a string that looks
like a number ('10', 'true') must be quoted: YAML gets a double-quoted scalar, XML single quotes
(``'10'``, a quote inside doubled). This one rule is what makes YAML <-> XML lossless.
"""

from __future__ import annotations

import json
import math
import re

_INT = re.compile(r"[-+]?[0-9][0-9_]*|0o[0-7_]+|0x[0-9a-fA-F_]+")
_FLOAT = re.compile(r"[-+]?(?:\.[0-9][0-9_]*|[0-9][0-9_]*(?:\.[0-9_]*)?)(?:[eE][-+]?[0-9]+)?")
_INF = re.compile(r"[-+]?\.(?:inf|Inf|INF)")
_NAN = re.compile(r"\.(?:nan|NaN|NAN)")
_TRUE = ("true", "True", "TRUE")
_FALSE = ("false", "False", "FALSE")
_NULL = ("", "~", "null", "Null", "NULL")
#: every int, float, inf and nan of the core schema starts with one of these
_NUMBER_START = frozenset("-+.0123456789")


def int_from_text(text: str) -> int:
    """An integer written as YAML 1.2 allows it (decimal, 0o, 0x, with '_' separators)."""
    t = text.replace("_", "")
    if t.startswith("0o"):
        return int(t[2:], 8)
    if t.startswith("0x"):
        return int(t[2:], 16)
    return int(t, 10)


def float_from_text(text: str) -> float:
    """A float written as YAML 1.2 allows it, including .inf and .nan."""
    if _INF.fullmatch(text):
        return -math.inf if text.startswith("-") else math.inf
    if _NAN.fullmatch(text):
        return math.nan
    return float(text.replace("_", ""))


def resolve_scalar(text: str) -> bool | int | float | str | None:
    """The value of an unquoted scalar: bool, int, float, None, or the text itself."""
    if text in _TRUE:
        return True
    if text in _FALSE:
        return False
    if text in _NULL:
        return None
    if text[0] not in _NUMBER_START:  # a name: no pattern below can match (most scalars of a model)
        return text
    if _INT.fullmatch(text):
        try:
            return int_from_text(text)
        except ValueError:  # more decimal digits than Python converts to int: far beyond any float
            return float(text.replace("_", ""))
    if _FLOAT.fullmatch(text) or _INF.fullmatch(text) or _NAN.fullmatch(text):
        return float_from_text(text)
    return text


def format_number(value: bool | int | float) -> str:
    """Canonical text of a number or boolean ('1.0' stays a float, '1' an int)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if math.isnan(value):
        return ".nan"
    if math.isinf(value):
        return ".inf" if value > 0 else "-.inf"
    return repr(float(value))


def json_quote(text: str) -> str:
    """A double-quoted scalar valid in YAML: JSON escapes plus escapes of unprintable characters."""
    quoted = json.dumps(text, ensure_ascii=False)
    return "".join(c if c.isprintable() else _escape(c) for c in quoted)


def _escape(c: str) -> str:
    code = ord(c)
    return f"\\u{code:04x}" if code <= 0xFFFF else f"\\U{code:08x}"
