"""Reading what ``tree.setup(robot=..., game=..., events=..., created=...)`` hands to each node."""

from __future__ import annotations

from typing import Any


def require(kwargs: dict[str, Any], key: str, node: str) -> Any:
    """The setup argument ``key``, or a clear error naming the node that needed it."""
    try:
        return kwargs[key]
    except KeyError:
        raise KeyError(f"node '{node}' needs tree.setup({key}=...)") from None
