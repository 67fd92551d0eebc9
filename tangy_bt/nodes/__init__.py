"""py_trees nodes of the runtime. Blackboard keys live under ``/tangy``.

``/tangy/percepts/<percept>`` is written by one sensor node per percept, ``/tangy/world`` (W),
``/tangy/state`` (its features) and ``/tangy/watch`` (what the game watches for, see
``Game.watch``) by the world-state node, ``/tangy/decision`` by the selector that chose the
current behavior.
"""

PERCEPTS = "/tangy/percepts"
WORLD = "/tangy/world"
STATE = "/tangy/state"
WATCH = "/tangy/watch"
DECISION = "/tangy/decision"


def percept_key(percept: str) -> str:
    return f"{PERCEPTS}/{percept}"


#: The facilitator's switches (``Console``: emergency stop, pause), a percept like any other.
CONSOLE = percept_key("console")
