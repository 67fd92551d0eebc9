"""Argument types shared by the command groups: a bad value is one line naming it."""

from __future__ import annotations

import argparse
from pathlib import Path


def add_facility(parser: argparse.ArgumentParser) -> None:
    """``--facility``: whose behaviors (the ones it created join the activity's set)."""
    from tangy_bt.facility import FACILITY_HELP

    parser.add_argument("--facility", type=Path, help=FACILITY_HELP)
