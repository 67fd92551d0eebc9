"""The Bingo activity plugin (paper Sect. 4): 75 balls, seeded cards, configurable patterns,
Table 1's behaviors, Table 3's demonstrations and simulated residents."""

from collections.abc import Callable
from typing import Any

from tangy_bt.hookspecs import hookimpl
from tangy_plugins.activities.bingo.activity import BingoActivity


@hookimpl
def tangy_register_activities(register: Callable[[Any], None]) -> None:
    register(BingoActivity())
