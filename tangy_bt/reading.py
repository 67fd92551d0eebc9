"""Reading the files people hand the project: bounded in size, strict UTF-8, JSON bounded in depth.

Any file we read may be hand-edited, cut short, in another encoding or not a file at all
(``/dev/zero`` given as a policy reads until memory runs out). Every reader goes through here so
that each of those is one line naming the file — a :class:`TangyError` — never a MemoryError,
a RecursionError or a UnicodeDecodeError, and never a hang.

JSON is parsed by orjson (already installed with the app): strict UTF-8, no ``NaN`` or
``Infinity``, numbers too large for a double refused rather than grown into 5000-digit integers,
and nesting limited in C, so parsing itself cannot recurse out of the interpreter's stack. The
structure it returns is then held to :data:`MAX_DEPTH`, shallow enough for any code that walks it.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path
from typing import Any

import orjson

from tangy_bt.errors import TangyError

MB = 2**20
#: Far beyond any policy, behavior, roster or demonstrations file a facility writes.
MAX_BYTES = 64 * MB
#: Far deeper than any file of ours nests (a policy file: 4 levels).
MAX_DEPTH = 32


def read_bytes(path: Path, *, what: str, max_bytes: int = MAX_BYTES,
               error: type[TangyError] = TangyError) -> bytes:
    """The file's bytes, refusing what is not a regular file or is larger than ``max_bytes``."""
    try:
        if not stat.S_ISREG(os.stat(path).st_mode):
            raise error(f"{what} {path} is not a regular file")
        with open(path, "rb") as handle:
            data = handle.read(max_bytes + 1)
    except OSError as exc:
        raise error(f"cannot read {what} {path}: {exc.strerror}") from None
    if len(data) > max_bytes:
        raise error(f"{what} {path} is larger than {max_bytes // MB} MB; no {what} is that large")
    return data


def decode(data: bytes, *, where: str, error: type[TangyError] = TangyError, bom: bool = False) -> str:
    """``data`` as UTF-8 (after a byte-order mark if ``bom``, as spreadsheets write), or one line
    naming the first byte that is not."""
    try:
        return data.decode("utf-8-sig" if bom else "utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        column = exc.start - (data.rfind(b"\n", 0, exc.start) + 1) + 1
        raise error(f"{where}, line {line}, column {column}: not UTF-8 text (byte {exc.start} is "
                    f"0x{data[exc.start]:02x}); save it as UTF-8") from None


def read_text(path: Path, *, what: str, max_bytes: int = MAX_BYTES, error: type[TangyError] = TangyError,
              bom: bool = False) -> str:
    """A bounded UTF-8 text file."""
    return decode(read_bytes(path, what=what, max_bytes=max_bytes, error=error), where=str(path), error=error,
                  bom=bom)


def parse_json(data: bytes | str, *, where: str, max_depth: int = MAX_DEPTH,
               error: type[TangyError] = TangyError) -> Any:
    """One JSON document, no deeper than ``max_depth``, or one line saying why not."""
    try:
        document = orjson.loads(data)
    except orjson.JSONDecodeError as exc:
        raise error(f"{where} is not valid JSON ({exc.msg}, line {exc.lineno}); fix or delete it") from None
    check_depth(document, where=where, max_depth=max_depth, error=error)
    return document


def check_depth(document: Any, *, where: str, max_depth: int = MAX_DEPTH,
                error: type[TangyError] = TangyError) -> None:
    """Refuse a document nested deeper than ``max_depth`` in one line naming ``where``: a crafted
    file must not exhaust the stack of whoever walks it later."""
    if _depth_exceeds(document, max_depth):
        raise error(f"{where} nests deeper than {max_depth} levels; no file of ours does")


def read_json(path: Path, *, what: str, max_bytes: int = MAX_BYTES, max_depth: int = MAX_DEPTH,
              error: type[TangyError] = TangyError) -> Any:
    """A bounded JSON file: size, UTF-8 and depth checked."""
    return parse_json(read_bytes(path, what=what, max_bytes=max_bytes, error=error), where=str(path),
                      max_depth=max_depth, error=error)


def _depth_exceeds(document: Any, limit: int) -> bool:
    """Walked with a stack of our own, not recursion: the document may be 1000 levels deep."""
    stack = [(document, 1)]
    while stack:
        value, depth = stack.pop()
        children = value.values() if isinstance(value, dict) else value if isinstance(value, list) else ()
        for child in children:
            if isinstance(child, (dict, list)):
                if depth + 1 > limit:
                    return True
                stack.append((child, depth + 1))
    return False
