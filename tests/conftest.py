"""Shared fixtures. The py_trees blackboard is process-global: every test starts clean."""

from __future__ import annotations

import itertools
import os
import shutil
import socket
import subprocess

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


#: Below the kernel's ephemeral range (32768 and up), where no server asking for port 0 lands.
FIRST_TEST_PORT, PORTS_PER_WORKER = 20000, 400


@pytest.fixture(scope="session")
def free_port():
    """Ports for servers a test starts as another process. A port the kernel handed out and was
    given back is a race under pytest-xdist: another worker's app can be given it for its
    emergency stop (port 0) before ours binds it, and the test then talks to someone else's
    app. Each worker takes its own band below the ephemeral range instead."""
    worker = int(os.environ.get("PYTEST_XDIST_WORKER", "gw0").removeprefix("gw") or 0)
    first = FIRST_TEST_PORT + (worker % 30) * PORTS_PER_WORKER
    band = itertools.cycle(range(first, first + PORTS_PER_WORKER))

    def take() -> int:
        for _ in range(PORTS_PER_WORKER):
            port = next(band)
            with socket.socket() as probe:
                try:
                    probe.bind(("127.0.0.1", port))
                except OSError:
                    continue
            return port
        raise RuntimeError(f"no free port in {first}-{first + PORTS_PER_WORKER - 1}")

    return take


@pytest.fixture(autouse=True)
def own_facility(tmp_path_factory, monkeypatch):
    """No test reads or writes the developer's own facility folder."""
    monkeypatch.setenv("TANGY_FACILITY", str(tmp_path_factory.mktemp("facility")))


def _mount_tmpfs(folder, options: str) -> bool:
    folder.mkdir(parents=True, exist_ok=True)
    return subprocess.run(["mount", "-t", "tmpfs", "-o", options, "tmpfs", str(folder)],
                          capture_output=True).returncode == 0


def _unmount(folder) -> None:
    subprocess.run(["umount", "-l", str(folder)], capture_output=True)


@pytest.fixture
def small_disk(tmp_path):
    """A real 256 KiB file system, to fill up: a full disk as it happens (needs mount rights)."""
    folder = tmp_path / "small-disk"
    if not _mount_tmpfs(folder, "size=256k"):
        pytest.skip("cannot mount a small tmpfs here (not root)")
    yield folder
    _unmount(folder)


@pytest.fixture
def make_read_only(tmp_path):
    """Turns a folder read-only, as a read-only mount or a folder without write permission is:
    a real read-only tmpfs copy when root (who ignores permission bits), else ``chmod 555``."""
    mounted = []

    def folders(top):
        return [top, *[p for p in top.rglob("*") if p.is_dir()]]

    def make(folder):
        folder.mkdir(parents=True, exist_ok=True)
        if os.geteuid() != 0:
            for inside in folders(folder):
                inside.chmod(0o555)
            mounted.append(("chmod", folder))
            return folder
        keep = tmp_path / f"{folder.name}-contents"
        shutil.copytree(folder, keep)
        if not _mount_tmpfs(folder, "size=64m"):
            pytest.skip("cannot make a read-only folder here")
        shutil.copytree(keep, folder, dirs_exist_ok=True)
        subprocess.run(["mount", "-o", "remount,ro", str(folder)], check=True)
        mounted.append(("mount", folder))
        return folder

    yield make
    for kind, folder in mounted:
        if kind == "mount":
            _unmount(folder)
        else:
            for inside in folders(folder):
                inside.chmod(0o755)
