"""Every file the project writes appears whole or not at all.

A file written in place is destroyed by a full disk, a kill or a power cut halfway through
(a policy file cut to a 12 288-byte fragment, a 0-byte file after SIGKILL). So each writer
here writes a temporary file beside the target (the same folder, hence the same file system,
so the rename is atomic), flushes and fsyncs it, renames it over the target with
:func:`os.replace`, then fsyncs the folder so the rename itself survives a power cut. On any
failure the temporary file is removed and the previous file is untouched; only a process
killed outright can leave its ``.NAME.*.tmp`` beside the target, never in its place.

Targets that are not regular files (a folder, a device such as ``/dev/full``, a pipe) are
refused: renaming over them would replace the device node or fail obscurely. So is a SQLite
database (the demonstrations store): nothing written here is one, so replacing it is a slip. A symbolic link
is followed, so the link stays and its target gets the new contents. A failure is one
:class:`WriteError` line naming the file; a read-only (or not permitted) folder says so.

The atomicwrites package did the same but is archived by its author; this is the small part
of it the project needs, with the folder fsync it lacked.
"""

from __future__ import annotations

import errno
import os
import stat
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import IO, Any

from tangy_bt.errors import TangyError

#: Read once: new files get the permissions a plain ``open(path, "w")`` would give them.
_UMASK = os.umask(0)
os.umask(_UMASK)
_READ_ONLY = (errno.EROFS, errno.EACCES, errno.EPERM)
_SQLITE = b"SQLite format 3\x00"


class WriteError(TangyError):
    """A file could not be written; the previous one, if any, is intact."""


def _existing(folder: Path) -> Path:
    """The folder that refused: the first one on the way up that exists."""
    while not folder.exists() and folder != folder.parent:
        folder = folder.parent
    return folder


def refuses_writes(folder: Path) -> OSError | None:
    """Why a new file cannot be made in ``folder`` (read-only, say), or None. For writers the
    project does not control, such as SQLite, whose own error ("unable to open database file")
    does not say why."""
    try:
        with tempfile.TemporaryFile(dir=_existing(Path(folder))):
            return None
    except OSError as exc:
        return exc


def write_error(path: Path, exc: OSError) -> WriteError:
    """One line a person can act on, for any failure to write ``path``."""
    if exc.errno in _READ_ONLY:
        return WriteError(f"the folder {_existing(path.parent)} is read-only: {path} cannot be saved "
                          f"({exc.strerror})")
    if exc.errno == errno.ENOSPC:
        return WriteError(f"cannot write {path}: the disk is full; the previous file, if any, is unchanged")
    return WriteError(f"cannot write {path}: {exc.strerror or exc}")


def check_target(path: Path) -> Path:
    """The file to replace (a link's target), refusing anything that is not a regular file."""
    path = Path(path)
    if path.is_symlink():
        path = path.resolve()
    try:
        mode = path.stat().st_mode
    except FileNotFoundError:
        return path
    except OSError as exc:
        raise write_error(path, exc) from None
    if stat.S_ISDIR(mode):
        raise WriteError(f"cannot write {path}: it is a folder; give a file name")
    if not stat.S_ISREG(mode):
        raise WriteError(f"cannot write {path}: it is not a regular file (a device or a pipe)")
    if is_sqlite(path):
        raise WriteError(f"will not write over {path}: it is a SQLite database (a demonstrations store, say); "
                         f"give another file name")
    return path


def is_sqlite(path: Path) -> bool:
    """Whether ``path`` is an SQLite database (a demonstrations store). No file the project writes
    this way is one: replacing one is always a mistake."""
    try:
        with open(path, "rb") as existing:
            return existing.read(len(_SQLITE)) == _SQLITE
    except OSError:
        return False


def _permissions(target: Path) -> int:
    try:
        return stat.S_IMODE(target.stat().st_mode)  # a replaced file keeps its permissions
    except FileNotFoundError:
        return 0o666 & ~_UMASK


def _fsync_folder(folder: Path) -> None:
    """Make the rename durable. Best effort: some file systems cannot fsync a folder, and the
    new file is already complete and in place when this runs."""
    try:
        handle = os.open(folder, os.O_RDONLY | getattr(os, "O_DIRECTORY", 0))
    except OSError:
        return
    try:
        os.fsync(handle)
    except OSError:
        pass
    finally:
        os.close(handle)


class _Written:
    """What both kinds of file share: ``file`` is written, then made durable on :meth:`commit`
    (flushed, synced, closed; the folder synced) or forgotten on :meth:`discard`."""

    target: Path
    file: IO[Any]

    def _on_disk(self) -> Path:
        """The file being written (removed by :meth:`discard`)."""
        raise NotImplementedError

    def _put_in_place(self) -> None:
        """After the contents are durable: make them the target's."""

    def commit(self) -> None:
        """Make the written contents the target's, durably; on failure the target is unchanged."""
        try:
            self.file.flush()
            os.fsync(self.file.fileno())
            self.file.close()
            self._put_in_place()
        except OSError as exc:
            self.discard()
            raise write_error(self.target, exc) from None
        _fsync_folder(self.target.parent)

    def discard(self) -> None:
        """Forget what was written: the target stays as it was and nothing half-written is left."""
        try:
            self.file.close()
        except OSError:
            pass  # closing flushes; a full disk refuses that too, and the file goes anyway
        self._on_disk().unlink(missing_ok=True)


class AtomicFile(_Written):
    """A temporary file beside ``path`` that replaces it on :meth:`commit`, or vanishes on
    :meth:`discard`. For writers that stay open a while (a game's events); others use
    :func:`atomic_writer`."""

    def __init__(self, path: Path | str, mode: str = "w", *, encoding: str | None = "utf-8",
                 newline: str | None = None) -> None:
        if mode not in ("w", "wb"):
            raise ValueError(f"atomic files are written whole: mode 'w' or 'wb', not {mode!r}")
        self.target = check_target(Path(path))
        try:
            self.target.parent.mkdir(parents=True, exist_ok=True)
            handle, temporary = tempfile.mkstemp(dir=self.target.parent, prefix=f".{self.target.name}.",
                                                 suffix=".tmp")
        except OSError as exc:
            raise write_error(self.target, exc) from None
        self.temporary = Path(temporary)
        try:
            os.fchmod(handle, _permissions(self.target))
            text = mode == "w"
            self.file: IO[Any] = os.fdopen(handle, mode, encoding=encoding if text else None,
                                           newline=newline if text else None)
        except OSError as exc:
            os.close(handle)
            self.temporary.unlink(missing_ok=True)
            raise write_error(self.target, exc) from None

    def _on_disk(self) -> Path:
        return self.temporary

    def _put_in_place(self) -> None:
        os.replace(self.temporary, self.target)


class NewFile(_Written):
    """A file that did not exist, written in place so it can be followed while it grows (a
    game's events): made exclusively (``O_EXCL``), so nothing anyone else wrote is replaced.
    Same interface as :class:`AtomicFile`; :meth:`discard` removes what was begun."""

    def __init__(self, path: Path | str) -> None:
        self.target = Path(path)
        try:
            self.target.parent.mkdir(parents=True, exist_ok=True)
            self.file: IO[Any] = open(self.target, "x", encoding="utf-8", newline="")  # noqa: SIM115 - closed by commit or discard
        except OSError as exc:
            raise write_error(self.target, exc) from None

    def _on_disk(self) -> Path:
        return self.target


@contextmanager
def atomic_writer(path: Path | str, mode: str = "w", *, encoding: str | None = "utf-8",
                  newline: str | None = None) -> Iterator[IO[Any]]:
    """A file handle whose contents replace ``path`` only when the ``with`` block ends without
    an exception (csv.writer, PIL's ``save``, ``json.dump`` write into it). ``mode`` is ``"w"``
    or ``"wb"``; missing folders are created."""
    out = AtomicFile(path, mode, encoding=encoding, newline=newline)
    try:
        yield out.file
    except OSError as exc:
        out.discard()
        raise write_error(out.target, exc) from None
    except BaseException:
        out.discard()
        raise
    out.commit()


@contextmanager
def atomic_path(path: Path | str) -> Iterator[Path]:
    """A temporary file's name, for a program that writes by name (espeak-ng's ``-w``); what it
    wrote replaces ``path`` when the block ends without an exception. The name is unique, so
    two processes making the same file never write into each other's."""
    out = AtomicFile(path, "wb")
    try:
        yield out.temporary
    except BaseException:
        out.discard()
        raise
    out.commit()  # the program wrote the same inode the handle holds: its fsync covers it


def write_text_atomic(path: Path | str, text: str, *, encoding: str = "utf-8") -> None:
    """Replace ``path`` with ``text`` in one step."""
    with atomic_writer(path, "w", encoding=encoding, newline="") as out:
        out.write(text)


def write_bytes_atomic(path: Path | str, data: bytes) -> None:
    """Replace ``path`` with ``data`` in one step."""
    with atomic_writer(path, "wb") as out:
        out.write(data)


def write_image_atomic(path: Path | str, image: Any, params: tuple[int, ...] = ()) -> None:
    """``cv2.imwrite``, atomically: the image is encoded in memory (the format from the file's
    suffix), then written in one step."""
    import cv2  # only the writers of pictures pay for OpenCV

    path = Path(path)
    try:
        encoded, data = cv2.imencode(path.suffix or ".png", image, list(params))
    except cv2.error:
        encoded = False
    if not encoded:
        raise WriteError(f"cannot write {path}: give a .png (or another picture) file name")
    write_bytes_atomic(path, data.tobytes())
