"""Tree definitions: the same tree teaches and facilitates, only the deciding node differs.

The package is a plugin (entry point ``activity_tree``); py_trees and the tree module are
imported only when a command needs a tree.
"""

from collections.abc import Callable
from typing import Any

from tangy_bt.hookspecs import hookimpl


@hookimpl
def tangy_register_trees(register: Callable[..., Any]) -> None:
    from tangy_trees.activity_tree import create_facilitation_root, create_root

    register(name="activity", create_root=create_root, create_facilitation_root=create_facilitation_root)
