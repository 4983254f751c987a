"""The text of a file coroute reads: UTF-8, of bounded size, with a clear error for anything else.

Every reader of the project's files (state, live state, action plans, plan files, bench results
and baselines) goes through :func:`read_text`, so that a binary file, a UTF-16 export or a
stray byte is named with its line instead of surfacing as a ``UnicodeDecodeError``.
"""

from __future__ import annotations

import codecs
import os

from .errors import MissionFileError

#: Largest file read, in bytes (and largest document parsed, in characters): mission files
#: with ten thousand nodes are a few megabytes.
MAX_DOCUMENT_CHARS = 64 * 2**20
_CHUNK = 2**20


def read_text(path: str | os.PathLike) -> str:
    """The text of a mission file: at most :data:`MAX_DOCUMENT_CHARS` bytes of UTF-8.

    Reads no more than the limit (and one byte), so that a huge or endless file
    (``/dev/zero``) is refused without filling memory.

    Raises
    ------
    MissionFileError
        When the file is too large or not UTF-8 text (see :func:`decode_text`).
    OSError
        When the file cannot be read.
    """
    source = os.fspath(path)
    try:
        with open(path, "rb") as handle:
            data = _read_at_most(handle, MAX_DOCUMENT_CHARS + 1)
    except ValueError as exc:  # "embedded null byte": a path no file system accepts
        raise MissionFileError(source, "", None, f"cannot be opened: {exc}") from None
    if len(data) > MAX_DOCUMENT_CHARS:
        raise MissionFileError(source, "", None, f"is larger than {MAX_DOCUMENT_CHARS // 2**20} MiB, the most "
                                                 "coroute reads (is it the right file?)")
    return decode_text(data, source)


def _read_at_most(handle, limit: int) -> bytes:
    """Up to ``limit`` bytes of ``handle``, in chunks: ``handle.read(limit)`` would allocate the
    whole limit (64 MiB) up front for every file, however small."""
    chunks, size = [], 0
    while size < limit:
        chunk = handle.read(min(_CHUNK, limit - size))
        if not chunk:
            break
        chunks.append(chunk)
        size += len(chunk)
    return b"".join(chunks)


def decode_text(data: bytes, source: str | os.PathLike = "<bytes>") -> str:
    """``data`` as UTF-8 text (a leading byte-order mark dropped).

    Raises
    ------
    MissionFileError
        For UTF-16 or UTF-32 text, a binary file, or a byte that is not UTF-8 (with its
        line and column).
    """
    source = os.fspath(source)
    for bom, name in ((codecs.BOM_UTF32_LE, "UTF-32"), (codecs.BOM_UTF32_BE, "UTF-32"),
                      (codecs.BOM_UTF16_LE, "UTF-16"), (codecs.BOM_UTF16_BE, "UTF-16")):
        if data.startswith(bom):
            raise MissionFileError(source, "", 1, f"is {name} text; coroute reads UTF-8 (save it as UTF-8)")
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        if b"\0" in data[:8192]:
            raise MissionFileError(source, "", None, "is a binary file, not YAML text") from None
        line_start = data.rfind(b"\n", 0, exc.start) + 1
        line = data.count(b"\n", 0, exc.start) + 1
        column = len(data[line_start:exc.start].decode("utf-8", "replace")) + 1
        raise MissionFileError(source, "", line, f"is not UTF-8 text: byte 0x{data[exc.start]:02x} at column "
                                                 f"{column} (save the file as UTF-8)") from None
