"""Where a command writes: a folder for a file, or a full disk, is one line naming the path and
exit status 2 (today's 'internal error' and tracebacks)."""

from __future__ import annotations

import pytest

from tangy_bt.cli.main import main

FULL = "/dev/full"  # every write fails with ENOSPC

WRITERS = [
    pytest.param(["run", "bingo", "--quiet", "--events"], id="run --events"),
    pytest.param(["run", "bingo", "--quiet", "--room", "default", "--trace"], id="run --trace"),
    pytest.param(["tree", "bingo", "--dot"], id="tree --dot"),
    pytest.param(["train", "bingo", "--out"], id="train --out"),
    pytest.param(["behavior", "preview", "greet", "--activity", "bingo", "--out"], id="behavior preview --out"),
    pytest.param(["room", "show", "--out"], id="room show --out"),
]


def _status(argv: list[str]) -> int:
    try:
        return main(argv)
    except SystemExit as stopped:
        return stopped.code


@pytest.mark.parametrize("command", WRITERS)
def test_a_full_disk_is_one_line_naming_the_file(command, capsys):
    assert _status([*command, FULL]) == 2
    errors = [line for line in capsys.readouterr().err.splitlines() if "error" in line]  # not espeak's notice
    assert len(errors) == 1 and errors[0].startswith(f"tangy: error: cannot write {FULL}"), errors


@pytest.mark.parametrize("command", [c for c in WRITERS if c.id != "room show --out"])
def test_a_folder_where_a_file_is_expected_is_refused_before_anything_runs(command, tmp_path, capsys):
    assert _status([*command, str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and f"{tmp_path} is a folder; give the name of a file to write" in err
    assert list(tmp_path.iterdir()) == []


@pytest.fixture
def store(tmp_path):
    from importlib import resources

    data = resources.files("tangy_plugins.activities.bingo") / "data" / "table3.csv"
    path = tmp_path / "home.db"
    assert main(["demos", "import", "bingo", str(data), "--store", str(path)]) == 0
    return path


@pytest.mark.parametrize("command", [["demos", "export", "bingo", "--store"],
                                     ["study", "objective", "--activity", "bingo", "--store"]])
def test_an_export_onto_a_full_disk_is_one_line_naming_the_file(store, command, capsys):
    capsys.readouterr()
    assert _status([*command, str(store), "--out", FULL]) == 2
    assert capsys.readouterr().err == f"tangy: error: cannot write {FULL}: it is not a regular file (a device or a pipe)\n"
