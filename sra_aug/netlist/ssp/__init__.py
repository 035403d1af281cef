"""SSP interchange: System Structure Descriptions (``.ssd``) and ``.ssp`` archives.

``loads(data, "ssd"|"ssp", file)`` reads a model, ``dumps_bytes(netlist, "ssd"|"ssp")`` writes
one; :mod:`sra_aug.netlist.io` dispatches to them by suffix, so ``sra convert`` handles both.
See docs/ssp.md for the mapping.
"""

from __future__ import annotations

from sra_aug.netlist.model import Netlist
from sra_aug.netlist.ssp.archive import read_ssd_member, ssp_bytes
from sra_aug.netlist.ssp.reader import SspSkipped, read_ssd
from sra_aug.netlist.ssp.writer import ssd_bytes

DEFAULT_VERSION = "1.0"

__all__ = ["SspSkipped", "dumps_bytes", "loads", "read_ssd", "ssd_bytes"]


def loads(data: bytes, fmt: str, file: str) -> Netlist:
    """A netlist from the bytes of an .ssd file or an .ssp archive."""
    if fmt == "ssp":
        return read_ssd(read_ssd_member(data, file), f"{file}!/SystemStructure.ssd")
    return read_ssd(data, file)


def dumps_bytes(netlist: Netlist, fmt: str, version: str = DEFAULT_VERSION) -> bytes:
    """The bytes of an .ssd file or an .ssp archive for a netlist (SSP ``version``)."""
    ssd = ssd_bytes(netlist, version)
    return ssp_bytes(ssd) if fmt == "ssp" else ssd
