""".ssp archives: round trip, and archives that would harm an unpacking tool are refused.

Zip Slip (absolute paths, '..', symbolic links), zip bombs (compression ratio), too many
members and an oversized SSD are refused with exit 2 and nothing written.
"""

from __future__ import annotations

import io
import stat
import zipfile
from pathlib import Path

import pytest
from typer.testing import CliRunner

from sra_aug.cli import app
from sra_aug.errors import InputError
from sra_aug.netlist.io import dumps, load, loads
from sra_aug.netlist.ssp import archive, dumps_bytes

runner = CliRunner()
EXAMPLE = Path(__file__).parents[1] / "examples" / "models" / "rc_lowpass.yaml"


def ssd() -> bytes:
    return dumps_bytes(load(EXAMPLE), "ssd")


def make_zip(members: list[tuple[zipfile.ZipInfo | str, bytes]]) -> bytes:
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", compression=zipfile.ZIP_DEFLATED) as zf:
        for info, data in members:
            zf.writestr(info, data)
    return buf.getvalue()


def test_archive_round_trip_through_the_cli(tmp_path):
    out = tmp_path / "rc.ssp"
    result = runner.invoke(app, ["convert", str(EXAMPLE), "-o", str(out)])
    assert result.exit_code == 0, result.stderr
    back = tmp_path / "rc.yaml"
    result = runner.invoke(app, ["convert", str(out), "-o", str(back)])
    assert result.exit_code == 0, result.stderr
    assert back.read_text() == dumps(load(EXAMPLE), "yaml")


def test_archive_with_resources_reads_its_ssd():
    data = make_zip([("SystemStructure.ssd", ssd()), ("resources/R.fmu", b"\x00" * 100)])
    assert loads(data, "ssp", "a.ssp").model == "rc_lowpass"


def _symlink(name: str) -> zipfile.ZipInfo:
    info = zipfile.ZipInfo(name)
    info.external_attr = (stat.S_IFLNK | 0o777) << 16
    return info


BOMB = b"\x00" * (4 << 20)  # deflates about 1000:1

HOSTILE = {
    "climbs out": ([("SystemStructure.ssd", ssd()), ("../../evil.sh", b"x")], "climbs out"),
    "climbs out inside": ([("SystemStructure.ssd", ssd()), ("resources/../../evil.sh", b"x")], "climbs out"),
    "absolute path": ([("SystemStructure.ssd", ssd()), ("/etc/evil", b"x")], "absolute path"),
    "drive letter": ([("SystemStructure.ssd", ssd()), ("C:/evil", b"x")], "absolute path"),
    "symbolic link": ([("SystemStructure.ssd", ssd()), (_symlink("resources/link"), b"/etc/passwd")], "symbolic link"),
    "zip bomb": ([("SystemStructure.ssd", ssd()), ("resources/big.bin", BOMB)], "compression ratio"),
    "no ssd": ([("resources/R.fmu", b"x")], "no SystemStructure.ssd"),
}


@pytest.mark.parametrize("case", list(HOSTILE))
def test_hostile_archive_is_refused(tmp_path, case):
    members, message = HOSTILE[case]
    path = tmp_path / "bad.ssp"
    path.write_bytes(make_zip(members))
    out = tmp_path / "out.yaml"
    result = runner.invoke(app, ["convert", str(path), "-o", str(out)])
    assert result.exit_code == 2 and result.stdout == ""
    assert result.stderr.startswith(f"{path}:1:1: ") and message in result.stderr, result.stderr
    assert not out.exists()


def test_member_limits(monkeypatch):
    data = make_zip([("SystemStructure.ssd", ssd())] + [(f"resources/{i}.txt", b"x") for i in range(5)])
    monkeypatch.setattr(archive, "MAX_MEMBERS", 5)
    with pytest.raises(InputError, match="6 members, more than the limit of 5"):
        loads(data, "ssp", "a.ssp")
    monkeypatch.setattr(archive, "MAX_MEMBERS", 10)
    monkeypatch.setattr(archive, "MAX_TOTAL_BYTES", 100)
    with pytest.raises(InputError, match="more than the limit of 100 bytes"):
        loads(data, "ssp", "a.ssp")


def test_ssd_read_is_bounded_even_if_the_header_lies(monkeypatch):
    monkeypatch.setattr(archive, "MAX_SSD_BYTES", 1000)
    with pytest.raises(InputError, match="SystemStructure.ssd is more than the limit of 1000 bytes"):
        loads(make_zip([("SystemStructure.ssd", ssd())]), "ssp", "a.ssp")


def test_not_a_zip():
    with pytest.raises(InputError, match="not an .ssp archive"):
        loads(b"PK\x03\x04 this is not a zip", "ssp", "a.ssp")


def test_errors_inside_the_archive_name_the_member():
    bad = ssd().replace(b'name="R1"', b'name="R 1"', 1)
    with pytest.raises(InputError) as err:
        loads(make_zip([("SystemStructure.ssd", bad)]), "ssp", "a.ssp")
    assert err.value.pos.file == "a.ssp!/SystemStructure.ssd" and err.value.pos.line > 1
