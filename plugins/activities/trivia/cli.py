"""``tangy trivia``, which the Trivia plugin adds to the command line: the facility's questions
(import, list), printable answer paddles, and reading a photo of paddles held up."""

from __future__ import annotations

import argparse
import json
from collections import Counter
from pathlib import Path

from tangy_bt.errors import TangyError
from tangy_bt.facility import FACILITY_HELP
from tangy_bt.registry import PluginRegistry


def configure(trivia: argparse.ArgumentParser) -> None:
    parser_class = type(trivia)
    parts = trivia.add_subparsers(dest="trivia_command", required=True, parser_class=parser_class, metavar="PART")
    questions = parts.add_parser("questions", help="the questions Tangy can ask: import your own, list them")
    actions = questions.add_subparsers(dest="questions_command", required=True, parser_class=parser_class,
                                       metavar="ACTION")
    importing = actions.add_parser("import", help="add a CSV file's questions to the facility's (all or nothing)")
    importing.add_argument("file", type=Path,
                           help="CSV with columns id, category, question, a, b, c, d, correct, hint")
    listing = actions.add_parser("list", help="how many questions each category has, or one category's questions")
    listing.add_argument("--category", help="show this category's questions")
    listing.add_argument("--json", action="store_true")
    for action in (importing, listing):
        action.add_argument("--facility", type=Path, help=FACILITY_HELP)

    paddles = parts.add_parser("paddles", help="print answer paddles A-D for each player, or read a photo of them")
    paddle_actions = paddles.add_subparsers(dest="paddles_command", required=True, parser_class=parser_class,
                                            metavar="ACTION")
    make = paddle_actions.add_parser("make", help="four printable paddles per player (A3 PNG, 150 dpi) and a registry")
    make.add_argument("--players", type=Path, required=True, help="a file of 'name,seat' lines")
    make.add_argument("--out", type=Path, required=True, help="the folder to write the paddles to")
    read = paddle_actions.add_parser("read", help="which paddles a photo shows held up, and whose")
    read.add_argument("image", type=Path)
    read.add_argument("--registry", type=Path, required=True, help="the registry.json 'paddles make' wrote")
    read.add_argument("--json", action="store_true")


def run(args: argparse.Namespace, registry: PluginRegistry) -> int:
    if args.trivia_command == "questions":
        return _questions(args)
    return _paddles(args)


def _questions(args: argparse.Namespace) -> int:
    from tangy_bt.facility import default_facility
    from tangy_plugins.activities.trivia import questions as bank

    facility = args.facility or default_facility()
    if args.questions_command == "import":
        added = bank.import_file(args.file, facility)
        own = [q for q in bank.bank(facility) if q.source == "facility"]
        counts = Counter(q.category for q in added)
        print(f"imported {len(added)} questions ({', '.join(f'{c}: {n}' for c, n in sorted(counts.items()))}); "
              f"the facility now has {len(own)} of its own, in {bank.facility_file(facility)}")
        return 0
    questions = bank.bank(facility)
    if args.category is not None:
        chosen = [q for q in questions if q.category == args.category]
        if not chosen:
            known = ", ".join(bank.categories(questions))
            raise TangyError(f"no trivia category {args.category!r}; categories: {known}")
        if args.json:
            print(json.dumps([{"id": q.id, "category": q.category, "question": q.text, "answers": list(q.answers),
                               "correct": q.correct, "hint": q.hint, "source": q.source} for q in chosen], indent=1))
        else:
            for q in chosen:
                print(f"{q.id} ({q.source}): {q.text}  [{q.correct}: {q.correct_answer}]")
        return 0
    counts = Counter((q.category, q.source) for q in questions)
    if args.json:
        print(json.dumps({c: {s: n for (cat, s), n in counts.items() if cat == c} for c in bank.categories(questions)}))
        return 0
    print(f"{len(questions)} questions:")
    for category in bank.categories(questions):
        built, own = counts.get((category, "built-in"), 0), counts.get((category, "facility"), 0)
        print(f"  {category:<14} {built + own:4d}" + (f"  ({own} imported by this facility)" if own else ""))
    return 0


def _paddles(args: argparse.Namespace) -> int:
    from tangy_bt.roster import read_roster
    from tangy_plugins.activities.trivia.paddles import load_registry, make_paddles

    if args.paddles_command == "make":
        players = read_roster(args.players)
        written = make_paddles(players, args.out)
        print(f"{4 * len(players)} paddles for {len(players)} players written to {args.out} "
              f"(print on A3 at 150 dpi); registry {written}")
        return 0
    import cv2
    import numpy as np

    from tangy_plugins.activities.trivia.paddle_reader import PaddleReader

    reader = PaddleReader(load_registry(args.registry))
    try:
        data = np.fromfile(args.image, dtype=np.uint8)
    except OSError as exc:
        raise TangyError(f"cannot read {args.image}: {exc.strerror}") from None
    image = cv2.imdecode(data, cv2.IMREAD_COLOR) if data.size else None
    if image is None:
        raise TangyError(f"{args.image} is not an image OpenCV can read (PNG, JPEG, ...)")
    view = reader.view(image)
    if args.json:
        print(json.dumps({"answers": view.answers, "ambiguous": list(view.ambiguous), "unknown": list(view.unknown)}))
        return 0
    if not view.answers and not view.ambiguous:
        print("no paddle of this registry is held up in the photo")
    for player, letter in sorted(view.answers.items()):
        print(f"{player}: {letter}")
    for player in view.ambiguous:
        print(f"{player}: holds up more than one letter (not counted)")
    return 0
