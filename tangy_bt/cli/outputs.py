"""Files the command line writes. A folder given where a file is expected is refused while the
arguments are read, before a game is played or a forest trained; a write that fails later
(``/dev/full``, a read-only disk) is one line naming the file (:func:`writing`)."""

from __future__ import annotations

import argparse
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from tangy_bt.errors import TangyError


def output_file(text: str) -> Path:
    """An argparse type: the path of a file to write, never an existing folder."""
    path = Path(text)
    if path.is_dir():
        raise argparse.ArgumentTypeError(f"{text} is a folder; give the name of a file to write")
    return path


@contextmanager
def writing(path: Path) -> Iterator[None]:
    """Any OSError while writing ``path`` (full disk, no permission) becomes one line naming it."""
    try:
        yield
    except OSError as exc:
        raise TangyError(f"cannot write {path}: {exc.strerror or exc}") from None
