"""Argument types shared by the command groups: a bad value is one line naming it."""

from __future__ import annotations

import argparse


def seed(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"the seed is a whole number, 0 or more, not {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"the seed is a whole number, 0 or more, not {value}")
    return value
