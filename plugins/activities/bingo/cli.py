"""``tangy cards``, which the Bingo plugin adds to the command line: printable Bingo cards, and
reading a photo of one. OpenCV is imported only when the command runs."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from tangy_bt.cli.numbers import seed
from tangy_bt.errors import TangyError
from tangy_bt.registry import PluginRegistry
from tangy_plugins.activities.bingo.patterns import PATTERNS


def configure(cards: argparse.ArgumentParser) -> None:
    actions = cards.add_subparsers(dest="cards_command", required=True, parser_class=type(cards), metavar="ACTION")
    make = actions.add_parser("make", help="one printable card per player (PNG, 200 dpi) and a registry")
    make.add_argument("--players", type=Path, required=True, help="a file of 'name,seat' lines")
    make.add_argument("--out", type=Path, required=True, help="the folder to write the cards to")
    make.add_argument("--seed", type=seed, default=0, help="seed for the cards' numbers")
    read = actions.add_parser("read", help="what a photo of a card shows: whose it is, what is marked, its state")
    read.add_argument("image", type=Path)
    read.add_argument("--registry", type=Path, required=True)
    read.add_argument("--called", default="", help="the numbers called so far, e.g. 5,12,33")
    read.add_argument("--pattern", default="line", help=f"one of {', '.join(PATTERNS)}")
    read.add_argument("--json", action="store_true")


def called_numbers(text: str) -> set[int]:
    """The numbers called so far, from "5, 12, 33" (the command line's --called, the Cards page)."""
    try:
        numbers = {int(n) for n in text.replace(" ", "").split(",") if n}
    except ValueError:
        raise TangyError(f"the numbers called are whole numbers separated by commas, e.g. 5,12,33; "
                         f"not {text!r}") from None
    bad = sorted(n for n in numbers if not 1 <= n <= 75)
    if bad:
        raise TangyError(f"{bad[0]} is not a Bingo number (1-75)")
    return numbers


def run(args: argparse.Namespace, registry: PluginRegistry) -> int:
    from tangy_bt.roster import read_roster
    from tangy_plugins.activities.bingo.card_reader import CardReader, Registry, load_image
    from tangy_plugins.activities.bingo.printed_cards import make_cards

    if args.cards_command == "make":
        players = read_roster(args.players)
        written = make_cards(players, args.out, seed=args.seed)
        print(f"{len(players)} cards written to {args.out} (print at 200 dpi: 6 x 7.5 inches); registry {written}")
        return 0
    if args.pattern not in PATTERNS:
        raise TangyError(f"unknown pattern {args.pattern!r}; choose one of: {', '.join(PATTERNS)}")
    reader = CardReader(Registry.load(args.registry))
    if not args.image.is_file():
        raise TangyError(f"cannot read {args.image}: no such file")
    image = load_image(args.image)
    view = reader.read(image, called_numbers(args.called), PATTERNS[args.pattern])
    if args.json:
        print(json.dumps(view.to_json()))
    else:
        shown = view.to_json()
        who = f"{view.player}'s card" if view.player else "the card"
        print(f"{who}: {view.state.replace('_', ' ')}" + (f" ({view.why})" if view.why else ""))
        for key in ("marked", "wrong", "missing"):
            if shown[key]:
                print(f"  {key}: {', '.join(shown[key])}")
    return 0
