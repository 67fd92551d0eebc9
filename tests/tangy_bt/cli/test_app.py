"""``tangy app``'s own flags: a bad value is one line and exit 2, before anything starts."""

from __future__ import annotations

import subprocess
import sys

import pytest


@pytest.mark.parametrize("port, says", [
    ("70000", "argument --port: must be a whole number from 1 to 65535, not '70000'"),
    ("-1", "argument --port: must be a whole number from 1 to 65535, not '-1'"),
    ("0", "argument --port: must be a whole number from 1 to 65535, not '0'"),
    ("abc", "argument --port: must be a whole number from 1 to 65535, not 'abc'"),
    ("80.5", "argument --port: must be a whole number from 1 to 65535, not '80.5'"),
])
def test_a_port_that_cannot_be_listened_on_is_one_line_exit_2(tmp_path, port, says):
    assert_one_line(tangy_app(f"--port={port}", "--facility", str(tmp_path)), says)


def test_a_store_or_facility_of_the_wrong_kind_is_one_line_exit_2(tmp_path):
    a_file = tmp_path / "notes.txt"
    a_file.write_text("not a folder")
    assert_one_line(tangy_app("--facility", str(a_file)), f"the facility folder {a_file} is a file, not a folder")
    assert_one_line(tangy_app("--facility", str(tmp_path), "--store", str(tmp_path)),
                    f"the store {tmp_path} is not a file: give a .db file with --store")
    assert a_file.read_text() == "not a folder"
    policy = tmp_path / "bingo.json"
    policy.write_text('{"format": "tangy_bt.policy"}')
    assert_one_line(tangy_app("--facility", str(tmp_path), "--store", str(policy)),
                    f"{policy} is not a demonstrations store (a policy or another file?)")
    assert policy.read_text() == '{"format": "tangy_bt.policy"}'


def test_on_every_address_the_app_prints_where_a_tablet_finds_it():
    from pathlib import Path

    from tangy_bt.app.server import network_addresses
    from tangy_bt.app.state import AppSettings

    settings = AppSettings(store=Path("s.db"), facility=Path("f"), host="0.0.0.0", port=8080, passphrase="x" * 12)
    found = network_addresses(settings)
    assert found and all(a.startswith("http://") and a.endswith(":8080/?key=xxxxxxxxxxxx") for a in found)
    assert not any("127.0.0.1" in a for a in found)
    assert network_addresses(AppSettings(store=Path("s.db"), facility=Path("f"), host="127.0.0.1", port=8080)) == []


@pytest.mark.parametrize("host", ["nohost.invalid", "192.0.2.1"])  # no such name; an address not this computer's
def test_an_address_this_computer_does_not_have_is_one_line_exit_2(tmp_path, host):
    done = tangy_app("--host", host, "--passphrase", "generate", "--facility", str(tmp_path))
    assert_one_line(done, f"cannot listen on {host}:8080")
    assert "check --host: it must be an address of this computer" in done.stderr


def tangy_app(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "tangy_bt.cli", "app", "--no-browser", *args], capture_output=True,
                          text=True, timeout=60)


def assert_one_line(done: subprocess.CompletedProcess, says: str) -> None:
    assert done.returncode == 2 and done.stdout == ""
    lines = done.stderr.splitlines()
    assert len(lines) == 1 and says in lines[0], done.stderr
