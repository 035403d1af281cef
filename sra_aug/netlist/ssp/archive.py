"""``.ssp`` archives: a zip file whose ``SystemStructure.ssd`` is the default system structure.

Reading never unpacks anything to disk: only ``SystemStructure.ssd`` is read, into memory.
Still, an archive that could harm a tool that does unpack it is refused outright: a member
path that is absolute, has a drive, or climbs out with ``..`` (Zip Slip), a symbolic link,
too many members, too many bytes in all, or a member that inflates more than
:data:`MAX_RATIO` times its compressed size (a zip bomb). Sizes in the headers can lie, so
the SSD is read with a hard byte limit as well.
"""

from __future__ import annotations

import io
import posixpath
import stat
import zipfile

from sra_aug.errors import InputError
from sra_aug.netlist.model import SourcePos

SSD_MEMBER = "SystemStructure.ssd"
MAX_MEMBERS = 10_000
MAX_TOTAL_BYTES = 1 << 30  # 1 GiB of uncompressed content (FMUs inside can be large)
MAX_SSD_BYTES = 20 * 1024 * 1024  # as for any model file
MAX_RATIO = 100  # uncompressed / compressed size of one member
_RATIO_FLOOR = 1 << 16  # small members may compress well without harm


def _where(file: str) -> SourcePos:
    return SourcePos(file=file, line=1, col=1)


def unsafe_reason(info: zipfile.ZipInfo) -> str | None:
    """Why a member would be unsafe to unpack into a folder, or None."""
    name = info.filename
    if "\\" in name or name.startswith("/") or (len(name) > 1 and name[1] == ":"):
        return "an absolute path"
    if ".." in posixpath.normpath(name).split("/") or ".." in name.split("/"):
        return "a path that climbs out of the target folder"
    if stat.S_ISLNK(info.external_attr >> 16):
        return "a symbolic link"
    if info.file_size > _RATIO_FLOOR and info.file_size > MAX_RATIO * max(info.compress_size, 1):
        return f"a compression ratio over {MAX_RATIO} (a zip bomb?)"
    return None


def check_archive(zf: zipfile.ZipFile, file: str) -> None:
    """Refuse an archive with an unsafe member, too many members or too many bytes."""
    members = zf.infolist()
    if len(members) > MAX_MEMBERS:
        raise InputError(f"archive has {len(members)} members, more than the limit of {MAX_MEMBERS}", _where(file))
    total = 0
    for info in members:
        reason = unsafe_reason(info)
        if reason is not None:
            raise InputError(f"archive member {info.filename!r} is {reason}; refusing the archive", _where(file))
        total += info.file_size
        if total > MAX_TOTAL_BYTES:
            raise InputError(f"archive content is more than the limit of {MAX_TOTAL_BYTES} bytes", _where(file))


def read_ssd_member(data: bytes, file: str) -> bytes:
    """The bytes of ``SystemStructure.ssd`` of an .ssp archive, after the safety checks."""
    try:
        zf = zipfile.ZipFile(io.BytesIO(data))
    except (zipfile.BadZipFile, OSError) as err:
        raise InputError(f"not an .ssp archive (a zip file): {err}", _where(file)) from None
    with zf:
        check_archive(zf, file)
        try:
            info = zf.getinfo(SSD_MEMBER)
        except KeyError:
            raise InputError(f"archive has no {SSD_MEMBER}", _where(file)) from None
        try:
            with zf.open(info) as fh:
                content = fh.read(MAX_SSD_BYTES + 1)
        except (zipfile.BadZipFile, OSError, NotImplementedError) as err:
            raise InputError(f"cannot read {SSD_MEMBER} from the archive: {err}", _where(file)) from None
    if len(content) > MAX_SSD_BYTES:
        raise InputError(f"{SSD_MEMBER} is more than the limit of {MAX_SSD_BYTES} bytes", _where(file))
    return content


def ssp_bytes(ssd: bytes) -> bytes:
    """An .ssp archive holding one SSD; fixed timestamps make it the same bytes every time."""
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", compression=zipfile.ZIP_DEFLATED) as zf:
        info = zipfile.ZipInfo(SSD_MEMBER, date_time=(1980, 1, 1, 0, 0, 0))
        info.compress_type = zipfile.ZIP_DEFLATED
        info.external_attr = (stat.S_IFREG | 0o644) << 16
        zf.writestr(info, ssd)
    return buf.getvalue()
