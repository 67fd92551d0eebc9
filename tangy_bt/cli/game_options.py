"""An activity's declared options on every command that builds a game (run, teach, coverage,
demos starter).

``--option NAME=VALUE`` works for any activity; each declared option is also accepted as its
own flag (``--pattern line`` for Bingo), so the activity's words are on the command line
without the core naming them. Anything else unknown is a one-line error.
"""

from __future__ import annotations

import argparse

from tangy_bt.errors import TangyError
from tangy_bt.registry import PluginRegistry


def _pair(text: str) -> tuple[str, str]:
    name, sep, value = text.partition("=")
    if not sep or not name:
        raise argparse.ArgumentTypeError(f"--option takes NAME=VALUE (e.g. pattern=line), not {text!r}")
    return name, value


def add_option_argument(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--option", type=_pair, action="append", default=[], metavar="NAME=VALUE",
                        help="an option of the activity (see 'tangy schema ACTIVITY'); repeat for several")


def collect(args: argparse.Namespace, extra: list[str], registry: PluginRegistry) -> None:
    """Set ``args.activity_options`` from --option and the activity's own flags in ``extra``."""
    if not hasattr(args, "option"):  # a command that builds no game
        if extra:
            raise TangyError(f"unrecognized arguments: {' '.join(extra)}")
        return
    activity = registry.activity(args.activity)
    given: dict[str, str] = dict(args.option)
    rest = list(extra)
    while rest:
        flag = rest.pop(0)
        name, sep, value = flag[2:].partition("=") if flag.startswith("--") else ("", "", "")
        if not name:
            raise TangyError(f"unrecognized argument {flag!r}")
        option = activity.option(name.replace("-", "_"))
        if not sep:
            if not rest:
                raise TangyError(f"--{name} needs a value ({option.allowed()})")
            value = rest.pop(0)
        given[option.name] = value
    for name in given:
        activity.option(name)  # an unknown --option name is refused here, naming the choices
    args.activity_options = given
