"""Silencing C code that greets the terminal (pybullet prints its build time on import), so
the greeting never reaches a caregiver's screen, a piped transcript or a log."""

from __future__ import annotations

import contextlib
import ctypes
import os
import sys
from collections.abc import Iterator


def _flush_c_stdout() -> None:
    try:
        ctypes.CDLL(None).fflush(None)
    except (OSError, AttributeError):
        pass


@contextlib.contextmanager
def silenced_output() -> Iterator[None]:
    """Standard output and error of this process (C code included) go nowhere meanwhile."""
    sys.stdout.flush()
    sys.stderr.flush()
    saved = [os.dup(1), os.dup(2)]
    try:
        with open(os.devnull, "w") as null:
            os.dup2(null.fileno(), 1)
            os.dup2(null.fileno(), 2)
            yield
    finally:
        _flush_c_stdout()  # C stdio buffers the text: flush it while it still goes nowhere
        for fd, copy in zip((1, 2), saved):
            os.dup2(copy, fd)
            os.close(copy)
