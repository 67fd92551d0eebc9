"""Shared fixtures. The py_trees blackboard is process-global: every test starts clean."""

from __future__ import annotations

import py_trees
import pytest

from tangy_bt.registry import load_plugins
from tangy_bt.runtime.session import default_policy


@pytest.fixture(autouse=True)
def clean_blackboard():
    py_trees.blackboard.Blackboard.clear()
    yield
    py_trees.blackboard.Blackboard.clear()


@pytest.fixture(scope="session")
def registry():
    return load_plugins()


@pytest.fixture(scope="session")
def bingo(registry):
    return registry.activity("bingo")


@pytest.fixture(scope="session")
def table3_policy(bingo):
    """The default policy: trained once, shared (training takes a third of a second)."""
    return default_policy(bingo)


@pytest.fixture(autouse=True)
def own_facility(tmp_path_factory, monkeypatch):
    """No test reads or writes the developer's own facility folder."""
    monkeypatch.setenv("TANGY_FACILITY", str(tmp_path_factory.mktemp("facility")))
