"""Writing a file so that readers see the old content or the new, never half of either."""

from __future__ import annotations

import errno
import os
import stat
import tempfile
from collections.abc import Mapping
from pathlib import Path


def atomic_write_text(path: str | os.PathLike, text: str, *, encoding: str = "utf-8") -> Path:
    """Write ``text`` to ``path`` atomically (see :func:`atomic_write_bytes`).

    Parameters
    ----------
    path
        The file to (over)write.
    text
        Its new content, written as given (``\n`` line ends stay ``\n``).
    encoding
        Text encoding.

    Returns
    -------
    Path
        ``path``.
    """
    if not isinstance(text, str):
        raise TypeError(f"atomic_write_text writes str, not {type(text).__name__}")
    return atomic_write_bytes(path, text.encode(encoding))


def atomic_write_bytes(path: str | os.PathLike, data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically.

    The data go to a temporary file in the same directory (so the final rename never
    crosses a file system), are flushed and fsynced, and then replace ``path`` with
    ``os.replace``. If anything fails on the way, ``path`` keeps its old content and the
    temporary file is removed. Missing parent directories are created; a replaced file
    keeps its permissions.

    Returns
    -------
    Path
        ``path``.

    Raises
    ------
    OSError
        When the file cannot be written (a read-only folder, a full disk, a parent that
        is a file, a name too long), naming ``path`` rather than the temporary file.
    """
    return atomic_write_files({path: data})[0]


def atomic_write_files(files: Mapping[str | os.PathLike, bytes | str], *, encoding: str = "utf-8") -> list[Path]:
    """Write several files so that none is replaced unless every one could be written.

    Each file's content goes to a temporary file beside it first; only when all are
    written and fsynced are they renamed into place, one by one. A failure before that
    (a full disk, a read-only folder) leaves every old file as it was and no temporary
    file behind; a rename failing part way, which needs the file system itself to fail,
    can leave the first files new and the rest old, each of them whole.

    Parameters
    ----------
    files
        ``path -> content``; ``str`` content is encoded with ``encoding``.

    Returns
    -------
    list of Path
        The paths, in the order given.
    """
    written: list[tuple[Path, str]] = []
    try:
        for path, data in files.items():
            path = Path(path)
            if isinstance(data, str):
                data = data.encode(encoding)
            written.append((path, _write_temporary(path, data)))
        for path, tmp in written:
            os.replace(tmp, path)
    except BaseException:
        for _, tmp in written:
            try:
                os.unlink(tmp)
            except FileNotFoundError:
                pass
        raise
    for directory in {path.parent for path, _ in written}:
        _fsync_directory(directory)
    return [path for path, _ in written]


def _write_temporary(path: Path, data: bytes) -> str:
    """``data`` in a new temporary file beside ``path``, fsynced and with ``path``'s mode; its name."""
    try:
        if not stat.S_ISREG(os.stat(path).st_mode):
            # Renaming over a device, pipe or socket would replace it, not write to it.
            raise OSError(errno.EINVAL, "not a regular file (a device, pipe or socket); coroute writes files only",
                          str(path))
    except (FileNotFoundError, NotADirectoryError):
        pass  # a new file (a parent that is a file is reported below)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except FileExistsError as exc:  # a parent is a file
        raise NotADirectoryError(errno.ENOTDIR, os.strerror(errno.ENOTDIR), exc.filename) from None
    try:
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name[:200]}.", suffix=".tmp")
    except OSError as exc:
        if exc.errno is None:
            raise
        # Name the file the caller asked for, not the temporary one or a parent.
        raise OSError(exc.errno, exc.strerror, str(path)) from None
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
            handle.flush()
            os.fsync(handle.fileno())
        # mkstemp makes the file private (0600); give it the mode the old file had, or
        # the usual one for a new file, so that replacing a file does not change who may read it.
        try:
            mode = path.stat().st_mode & 0o777
        except FileNotFoundError:
            mode = 0o644
        os.chmod(tmp, mode)
    except BaseException as exc:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        if isinstance(exc, OSError) and exc.errno is not None:
            raise OSError(exc.errno, exc.strerror, str(path)) from None
        raise
    return tmp


def _fsync_directory(directory: Path) -> None:
    """Make the rename itself durable where the platform allows it (POSIX)."""
    try:
        fd = os.open(directory, os.O_RDONLY)
    except OSError:  # e.g. Windows cannot open a directory
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)
