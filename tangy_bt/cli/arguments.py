"""Argument types shared by the command groups: a bad value is one line naming it."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from tangy_bt.activity import Activity
    from tangy_bt.registry import PluginRegistry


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


def facility_activity(registry: PluginRegistry, name: str, facility: Path | None) -> Activity:
    """The activity as this facility has it: with the behaviors it created."""
    from tangy_bt.behaviors.library import facility_activity as of_facility

    return of_facility(registry, name, facility)
