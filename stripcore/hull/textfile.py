"""The rules of a text offsets file: UTF-8 (a byte-order mark skipped), text not binary, comma separated.

Shared by the long-format CSV reader (:mod:`.readers`) and the Series 60
fractional-table reader (:mod:`.series60`). Each refusal is an
:class:`~stripcore.errors.OffsetsError` naming the file and the line.
"""
from __future__ import annotations

import os
import re

from ..errors import OffsetsError


def read_text(path, file=None):
    """The text of an offsets file: UTF-8, a leading byte-order mark skipped.

    Parameters
    ----------
    path : str, path-like or file-like
        A file name, or an open file (text or binary) whose ``read()`` gives its content.
    file : str, optional
        Name used in messages; default the base name of ``path``.

    Raises
    ------
    OffsetsError
        The file cannot be read (rule ``unreadable``), holds binary data (``binary-file``), is UTF-16/32
        text (``encoding``) or bytes that are not UTF-8 (``not-utf8``, e.g. a Latin-1 or Windows-1252
        export), each naming the file and the line.
    """
    if file is None:
        file = os.path.basename(str(getattr(path, "name", path)))
    if hasattr(path, "read"):
        data = path.read()
    else:
        try:
            with open(path, "rb") as fh:
                data = fh.read()
        except OSError as e:
            raise OffsetsError(f"cannot read the file: {e.strerror or e}", "unreadable", file=file) from None
    if isinstance(data, str):
        return data[1:] if data.startswith("\ufeff") else data
    return decode_text(data, file)


#: Byte-order marks of encodings other than UTF-8 (UTF-32 first: its LE mark starts with UTF-16's).
_OTHER_BOMS = ((b"\xff\xfe\x00\x00", "UTF-32"), (b"\x00\x00\xfe\xff", "UTF-32"),
               (b"\xff\xfe", "UTF-16"), (b"\xfe\xff", "UTF-16"))
_SAVE_AS_UTF8 = "save it as UTF-8 (Excel: 'CSV UTF-8 (comma delimited)')"


def decode_text(data: bytes, file=None) -> str:
    """``data`` decoded as UTF-8 text (a leading byte-order mark dropped), or :class:`OffsetsError`.

    Binary content (a NUL byte or another control character than tab, line feed, form feed and
    carriage return), a UTF-16/32 byte-order mark and bytes that are not valid UTF-8 are refused,
    naming the line and the byte (see :func:`read_text`).
    """
    for bom, enc in _OTHER_BOMS:
        if data.startswith(bom):
            raise OffsetsError(f"{enc} text (byte-order mark {bom.hex(' ').upper()}); the reader needs UTF-8: "
                               f"{_SAVE_AS_UTF8}", "encoding", file=file, line=1)
    ctrl = re.search(rb"[\x00-\x08\x0b\x0e-\x1f\x7f]", data)
    if ctrl:
        pos = ctrl.start()
        raise OffsetsError(f"binary data, not a text file: byte 0x{data[pos]:02X} at offset {pos} (a spreadsheet "
                           "workbook or another binary format? export it as CSV)", "binary-file", file=file,
                           line=data.count(b"\n", 0, pos) + 1)
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        pos = e.start
        line = data.count(b"\n", 0, pos) + 1
        col = pos - (data.rfind(b"\n", 0, pos) + 1) + 1
        guess = data[pos:pos + 1].decode("cp1252", errors="replace")
        raise OffsetsError(f"byte 0x{data[pos]:02X} at column {col} is not UTF-8 (Latin-1/Windows-1252 text, "
                           f"{guess!r}?); {_SAVE_AS_UTF8}", "not-utf8", file=file, line=line) from None


def check_separator(header, file, line):
    """:class:`OffsetsError` (rule ``separator``) if the header line ``header`` is not comma separated.

    A header whose first field (up to the first comma) holds ``;`` or a tab is a semicolon- or
    tab-separated export (the decimal comma usually comes with the semicolon, so commas may be there
    too); the message says what was found.
    """
    first = header.split(",", 1)[0]
    for sep, what in ((";", "';' separated fields"), ("\t", "tab-separated fields")):
        if sep in first:
            raise OffsetsError(f"{what} — the reader needs comma-separated values with '.' as decimal point "
                               "(in a spreadsheet: save as 'CSV UTF-8 (comma delimited)' with '.' as the decimal "
                               "separator)", "separator", file=file, line=line)


__all__ = ["read_text", "decode_text", "check_separator"]
