"""Argument types shared by the command groups: a bad value is one line naming it."""

from __future__ import annotations

import argparse
from pathlib import Path


def seed(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"the seed is a whole number, 0 or more, not {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"the seed is a whole number, 0 or more, not {value}")
    return value


def add_facility(parser: argparse.ArgumentParser) -> None:
    """``--facility``: whose behaviors (the ones it created join the activity's set)."""
    from tangy_bt.facility import FACILITY_HELP

    parser.add_argument("--facility", type=Path, help=FACILITY_HELP)
