"""Every numeric flag of every command, found by walking the parser (so a flag added later is
checked too), refuses NaN, infinities, negatives, huge numbers and zero where zero makes no
sense: argparse's own one line, exit status 2, nothing run."""

from __future__ import annotations

import argparse
from collections.abc import Iterator

import pytest

from tangy_bt.cli.main import build_parser, main
from tangy_bt.cli.numbers import NumberType
from tangy_bt.registry import load_plugins


def _commands(parser: argparse.ArgumentParser, path: tuple[str, ...] = ()) -> Iterator[tuple[tuple[str, ...], argparse.ArgumentParser]]:
    yield path, parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in action.choices.items():
                yield from _commands(sub, (*path, name))


def _numeric_actions() -> list[tuple[tuple[str, ...], argparse.ArgumentParser, argparse.Action]]:
    found = []
    for path, parser in _commands(build_parser(load_plugins())):
        for action in parser._actions:
            numeric = isinstance(action.type, NumberType) or action.type in (int, float)
            if numeric and not action.choices:
                found.append((path, parser, action))
    return found


NUMERIC = _numeric_actions()


def _argv(path: tuple[str, ...], parser: argparse.ArgumentParser, action: argparse.Action, value: str) -> list[str]:
    """The command with ``value`` for the flag (or positional); other positionals get a word."""
    if isinstance(action.nargs, int) and action.nargs > 1:  # ``--front X Y HEADING``: the last one is bad
        return [*path, action.option_strings[0], *["0"] * (action.nargs - 1), value, *_required(parser, action)]
    if action.option_strings:
        return [*path, f"{action.option_strings[0]}={value}"]
    positionals = [a for a in parser._actions if not a.option_strings and not isinstance(a, argparse._SubParsersAction)]
    return [*path, "--", *(value if a is action else "x" for a in positionals)]  # "-inf" is not a flag


def _required(parser: argparse.ArgumentParser, action: argparse.Action) -> list[str]:
    """Good values for the command's other required options, so only ``action``'s is wrong."""
    return [token for other in parser._actions if other.required and other.option_strings and other is not action
            for token in (other.option_strings[0], *["0"] * (other.nargs if isinstance(other.nargs, int) else 1))]


def _name(item: tuple) -> str:
    path, _, action = item
    return " ".join([*path, action.option_strings[0] if action.option_strings else action.dest])


def test_the_walk_finds_the_numeric_flags_of_core_and_plugin_commands():
    names = {_name(item) for item in NUMERIC}
    assert {"run --seed", "run --players", "run --max-minutes", "run --min-support", "teach --speed",
            "teach --games", "coverage --games", "gesture learn --fps", "gesture learn --max-seconds",
            "room make --resolution", "demos undo id", "cards make --seed"} <= names


@pytest.mark.parametrize("item", NUMERIC, ids=_name)
def test_every_numeric_flag_uses_one_of_the_checked_number_types(item):
    assert isinstance(item[2].type, NumberType), f"{_name(item)} takes a bare {item[2].type.__name__}"


def _refused(item) -> list[str]:
    kind: NumberType = item[2].type
    huge = str(int(kind.maximum) + 1) if kind.parse is int else repr(kind.maximum * 2 + 1)
    values = ["nan", "NaN", "inf", "-inf", "1e400", "9" * 5000, huge, "", "lots", *(["-1"] if kind.minimum > -1 else [])]
    if kind.minimum > 0 or kind.above_minimum:
        values.append("0")
    return values


CASES = [pytest.param(item, value, id=f"{_name(item)}={value[:12]}")
         for item in NUMERIC if isinstance(item[2].type, NumberType) for value in _refused(item)]


@pytest.mark.parametrize("item, value", CASES)
def test_a_bad_number_is_argparses_one_line_and_exit_2(item, value, capsys):
    path, parser, action = item
    with pytest.raises(SystemExit) as stopped:
        main(_argv(path, parser, action, value))
    assert stopped.value.code == 2
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert captured.out == "" and len(lines) == 1, captured.err
    # a word such as "-inf" among several values reads as a flag to argparse: then it says so
    said = "expected" if isinstance(action.nargs, int) and value.startswith("-") and value[1:2].isalpha() else "must be"
    assert "error: argument" in lines[0] and said in lines[0] and len(lines[0]) < 300


@pytest.mark.parametrize("item", [i for i in NUMERIC if isinstance(i[2].type, NumberType)], ids=_name)
def test_the_bounds_themselves_are_accepted(item):
    kind: NumberType = item[2].type
    if not kind.above_minimum:
        assert kind(str(kind.minimum)) == kind.minimum
    assert kind(str(kind.maximum)) == kind.maximum


def test_the_largest_seed_numpy_and_scikit_learn_take_is_the_largest_accepted(capsys):
    with pytest.raises(SystemExit):
        main(["train", "bingo", "--out", "never.json", "--seed", "99999999999999"])
    assert "argument --seed: must be a whole number (a seed) from 0 to 4294967295, not '99999999999999'" \
        in capsys.readouterr().err
