"""Argument types shared by the command groups: a bad value is one line naming it."""

from __future__ import annotations

import argparse
from pathlib import Path


def add_facility(parser: argparse.ArgumentParser) -> None:
    """``--facility``: whose behaviors (the ones it created join the activity's set)."""
    from tangy_bt.facility import FACILITY_HELP

    parser.add_argument("--facility", type=Path, help=FACILITY_HELP)


def _driver(text: str) -> tuple[str, str]:
    slot, sep, name = text.partition("=")
    if not sep or not slot or not name:
        raise argparse.ArgumentTypeError(f"--driver takes SLOT=NAME (e.g. speech=sim), not {text!r}")
    return slot, name


def add_driver(parser: argparse.ArgumentParser) -> None:
    """``--driver SLOT=NAME``: another driver for one modality or percept (on a robot, one slot
    off the robot: its profile need not map it)."""
    parser.add_argument("--driver", type=_driver, action="append", default=[], metavar="SLOT=NAME",
                        help="use a named driver for a modality or percept (see 'tangy plugins')")
