"""Plugins load through pluggy; a broken one is reported by name and the rest still load."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
import types
from pathlib import Path

import pytest

from tangy_bt.errors import PluginError
from tangy_bt.hookspecs import hookimpl
from tangy_bt.registry import load_plugins


def plugin(**hooks) -> types.SimpleNamespace:
    return types.SimpleNamespace(__name__="test_plugin", **{k: hookimpl(v) for k, v in hooks.items()})


def good_executors(register):
    register(modality="speech", name="quiet", factory=lambda robot: None)


def test_the_built_ins_register_through_the_entry_point_group(registry):
    registry.load_all()
    assert registry.failures == []
    assert registry.activity_names == ["bingo", "trivia"]
    slots = {(p.kind, p.slot) for p in registry.provided}
    for modality in ("speech", "gesture", "tablet", "navigation"):
        assert ("executor", modality) in slots
    for percept in ("robot_location", "help_requests", "user_view", "paddles", "console"):
        assert ("sensor", percept) in slots
    assert ("environment", "sim") in slots and ("tree", "activity") in slots and ("command", "cards") in slots
    assert ("command", "trivia") in slots
    assert all(p.origin.distribution.startswith("tangy-bt ") for p in registry.provided)


def test_a_misspelt_hook_is_reported_and_the_other_plugins_still_load():
    def tangy_register_activites(register):  # sic
        raise AssertionError("never called")

    registry = load_plugins(entry_points=False, extra=[
        ("typo", plugin(tangy_register_activites=tangy_register_activites)),
        ("good", plugin(tangy_register_executors=good_executors)),
    ])
    assert [f.plugin for f in registry.failures] == ["typo"]
    assert "unknown hook(s) tangy_register_activites" in registry.failures[0].reason
    assert [p.name for p in registry.of_kind("executor")] == ["quiet"]


def test_a_hook_with_wrong_arguments_is_reported():
    def tangy_register_executors(register, colour):
        pass

    registry = load_plugins(entry_points=False, extra=[("odd", plugin(tangy_register_executors=tangy_register_executors))])
    assert registry.failures[0].plugin == "odd"
    assert "colour" in registry.failures[0].reason


def test_a_hook_that_raises_is_reported_and_registers_nothing():
    def tangy_register_executors(register):
        register(modality="speech", name="half", factory=lambda robot: None)
        raise RuntimeError("no sound card")

    registry = load_plugins(entry_points=False, extra=[
        ("flaky", plugin(tangy_register_executors=tangy_register_executors)),
        ("good", plugin(tangy_register_executors=good_executors)),
    ])
    assert [p.name for p in registry.of_kind("executor")] == ["quiet"]  # hooks are called when asked for
    assert registry.failures[0].plugin == "flaky"
    assert "RuntimeError: no sound card" in registry.failures[0].reason
    assert [p.name for p in registry.of_kind("executor")] == ["quiet"]


def test_a_new_modality_is_accepted_and_a_malformed_one_refused():
    def tangy_register_executors(register):
        register(modality="buzzer_light", name="sim", factory=lambda robot: None)

    def tangy_register_executors_badly(register):
        register(modality="buzzer light", name="sim", factory=lambda robot: None)

    registry = load_plugins(entry_points=False, extra=[
        ("buzzer", plugin(tangy_register_executors=tangy_register_executors)),
        ("bad", plugin(tangy_register_executors=tangy_register_executors_badly))])
    assert [p.slot for p in registry.of_kind("executor")] == ["buzzer_light"]
    assert registry.failures[0].plugin == "bad"
    assert "a modality is a name like 'speech' or 'buzzer_light', not 'buzzer light'" in registry.failures[0].reason


def test_choosing_a_driver_that_does_not_exist_names_the_available_ones(registry):
    with pytest.raises(PluginError, match="no executor driver 'loud' for speech; available: ros, sim"):
        registry.driver("executor", "speech", "loud")


TINY_PLUGIN = '''
"""A third-party speech driver: writes what the robot says to a file."""
import os
from tangy_bt.hookspecs import hookimpl


class EchoSpeech:
    def __init__(self, robot):
        self.path = os.environ["TINY_ECHO_FILE"]

    def start(self, command):
        if command.speech:
            with open(self.path, "a", encoding="utf-8") as f:
                f.write(command.speech + "\\n")

    def busy(self):
        return False

    def cancel(self):
        pass


@hookimpl
def tangy_register_executors(register):
    register(modality="speech", name="echo", factory=EchoSpeech)
'''


@pytest.fixture
def tiny_plugin_path(tmp_path: Path) -> Path:
    """Lay a tiny out-of-tree plugin down as pip would: a module and its dist-info with entry
    points, plus one entry point whose module does not exist."""
    site = tmp_path / "site"
    site.mkdir()
    (site / "tiny_tangy_plugin.py").write_text(TINY_PLUGIN, encoding="utf-8")
    info = site / "tiny_tangy_plugin-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: tiny-tangy-plugin\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text(textwrap.dedent("""\
        [tangy_bt]
        tiny_echo = tiny_tangy_plugin
        tiny_broken = tiny_tangy_missing_module
        """))
    return site


def tangy(*args: str, site: Path, extra_env: dict[str, str] | None = None) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(site), os.environ.get("PYTHONPATH", "")]),
           **(extra_env or {})}
    return subprocess.run([sys.executable, "-m", "tangy_bt.cli", *args], capture_output=True, text=True,
                          env=env, timeout=120)


def test_an_installed_out_of_tree_plugin_is_listed_and_used(tiny_plugin_path, tmp_path):
    listing = tangy("plugins", site=tiny_plugin_path)
    assert listing.returncode == 0, listing.stderr
    assert "speech=echo" in listing.stdout
    assert "tiny_tangy_plugin (tiny-tangy-plugin 0.1)" in listing.stdout
    assert "tiny_broken: cannot import tiny_tangy_missing_module: ModuleNotFoundError" in listing.stdout
    assert "bingo" in listing.stdout  # the rest still loaded

    spoken = tmp_path / "spoken.txt"
    game = tangy("run", "bingo", "--quiet", "--driver", "speech=echo", site=tiny_plugin_path,
                 extra_env={"TINY_ECHO_FILE": str(spoken)})
    assert game.returncode == 0, game.stderr
    lines = spoken.read_text(encoding="utf-8").splitlines()
    assert lines[0].startswith("Hi! My name is Tangy")
    assert any(line.startswith("The next number is: ") for line in lines)
    assert "plugin 'tiny_broken' not loaded" in game.stderr


def test_activities_add_app_pages_and_a_page_name_that_is_no_address_is_refused(registry):
    pages = {p.value.path: p.value.title for p in registry.of_kind("app_page")}
    assert pages == {"/activity/bingo/cards": "Cards", "/activity/trivia/questions": "Questions"}

    def bad_page(register):
        register(name="My Page", title="Mine", activity="bingo", build=lambda context: None)

    loaded = load_plugins(entry_points=False, extra=[("mine", plugin(tangy_register_app_pages=bad_page))])
    assert loaded.of_kind("app_page") == []
    assert "lowercase letters, digits, - and _" in loaded.failures[0].reason
