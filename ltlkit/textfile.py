"""Read input files as UTF-8 text, with one clear error for every way that fails.

A missing or unreadable file, a file over :data:`ltlkit.limits.MAX_FILE_BYTES`,
a binary file, UTF-16 or UTF-32 text and invalid UTF-8 each raise the
caller's error class (a :class:`~ltlkit.errors.LtlkitError`) with the file's
name and, where there is one, the line and column of the problem.  A UTF-8
byte-order mark is accepted and dropped (``utf-8-sig``), as spreadsheet
programs write one.

Examples
--------
>>> from ltlkit.textfile import decode_text
>>> decode_text(b"\\xef\\xbb\\xbft,x,y\\n", "run.csv")
't,x,y\\n'
>>> decode_text(b"a U b\\n\\xff\\n", "f.ltl")
Traceback (most recent call last):
...
ltlkit.errors.LtlkitError: f.ltl: line 2, column 1: not UTF-8 text (byte 0xff); ltlkit reads UTF-8 files
"""

from __future__ import annotations

import codecs
from pathlib import Path
from typing import Callable

from .errors import LtlkitError
from .limits import MAX_FILE_BYTES

__all__ = ["read_text", "decode_text"]

_WIDE_BOMS = ((codecs.BOM_UTF32_LE, "UTF-32"), (codecs.BOM_UTF32_BE, "UTF-32"),
              (codecs.BOM_UTF16_LE, "UTF-16"), (codecs.BOM_UTF16_BE, "UTF-16"))


def _position(data: bytes, offset: int) -> str:
    line = data.count(b"\n", 0, offset) + 1
    column = offset - (data.rfind(b"\n", 0, offset) + 1) + 1
    return f"line {line}, column {column}"


def decode_text(data: bytes, where: str, *, error: Callable[[str], Exception] = LtlkitError) -> str:
    """Decode the bytes of file ``where`` as UTF-8 text.

    Parameters
    ----------
    data : bytes
        The file's content.
    where : str
        The file's name, which starts every message.
    error : callable, optional
        Builds the exception from its message (an :class:`~ltlkit.errors.LtlkitError`
        subclass such as :class:`~ltlkit.errors.TraceError`).

    Returns
    -------
    str
        The text, without a leading UTF-8 byte-order mark.

    Raises
    ------
    LtlkitError
        (of the class ``error`` builds) for UTF-16/UTF-32 text, a binary file
        (a NUL byte) or invalid UTF-8, with the line and column of the first bad byte.
    """
    for bom, name in _WIDE_BOMS:
        if data.startswith(bom):
            raise error(f"{where}: the file is {name} text; ltlkit reads UTF-8 "
                        f"(convert it, e.g. iconv -f {name} -t UTF-8)")
    nul = data.find(b"\x00")
    if nul >= 0:
        raise error(f"{where}: {_position(data, nul)}: a NUL byte: this is a binary file "
                    "(or UTF-16 text), not UTF-8 text")
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        start = e.start + (3 if data.startswith(codecs.BOM_UTF8) else 0)
        raise error(f"{where}: {_position(data, start)}: not UTF-8 text (byte 0x{data[start]:02x}); "
                    "ltlkit reads UTF-8 files") from None


def read_text(path: str | Path, *, what: str = "file",
              error: Callable[[str], Exception] = LtlkitError) -> str:
    """Read a UTF-8 text file of at most :data:`~ltlkit.limits.MAX_FILE_BYTES` bytes.

    Parameters
    ----------
    path : str or Path
        The file.
    what : str, optional
        What the file holds ("trace", "HOA file", ...), for the messages.
    error : callable, optional
        Builds the exception from its message.

    Returns
    -------
    str

    Raises
    ------
    LtlkitError
        ``PATH: problem`` for a missing or unreadable file, one over the size
        limit (checked before it is read), or one that is not UTF-8 text
        (see :func:`decode_text`).
    """
    p = Path(path)
    try:
        size = p.stat().st_size
        if size > MAX_FILE_BYTES:
            raise error(f"{p}: the {what} has {size} bytes, more than the limit of {MAX_FILE_BYTES} "
                        "(ltlkit.limits.MAX_FILE_BYTES)")
        with open(p, "rb") as fh:
            data = fh.read(MAX_FILE_BYTES + 1)
    except OSError as e:
        raise error(f"{p}: cannot read the {what}: {e.strerror or e}") from None
    if len(data) > MAX_FILE_BYTES:  # a file that grew, or a pipe
        raise error(f"{p}: the {what} is larger than the limit of {MAX_FILE_BYTES} bytes "
                    "(ltlkit.limits.MAX_FILE_BYTES)")
    return decode_text(data, str(p), error=error)
