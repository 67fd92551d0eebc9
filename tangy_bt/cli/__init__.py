"""The ``tangy`` command line: ``main`` parses and dispatches; each module owns a group of commands."""

from tangy_bt.cli.main import main

__all__ = ["main"]
