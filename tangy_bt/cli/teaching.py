"""``tangy teach``, ``tangy demos`` and ``tangy coverage``: teaching from the command line."""

from __future__ import annotations

import argparse
import sys
import time
from collections import Counter
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

from tangy_bt.activity import Activity
from tangy_bt.cli import numbers
from tangy_bt.cli.arguments import add_driver, add_facility
from tangy_bt.cli.game_options import add_option_argument
from tangy_bt.cli.outputs import output_file, writing
from tangy_bt.cli.robot import add_robot_argument, ros_session_settings
from tangy_bt.cli.room import add_room_argument, game_room
from tangy_bt.cli.sessions import record_teach
from tangy_bt.errors import TangyError
from tangy_bt.facility import Facility
from tangy_bt.registry import PluginRegistry

if TYPE_CHECKING:
    from tangy_bt.learning.demonstrations import Demonstrations


#: Simulated games one command plays: about one a second on a care home's laptop, so the most
#: is about half an hour's run (Ctrl-C stops it, keeping what was done).
MAX_GAMES = 2000
GAMES = numbers.whole_number(1, MAX_GAMES)
EXIT_INTERRUPTED = 130
#: How often a long run says how far it is.
PROGRESS_SECONDS = 5.0
STORE_HELP = "a demonstrations store (.db) other than the facility's own (FACILITY/demonstrations.db)"


class GameProgress:
    """"game 120 of 500" on stderr every few seconds, so a long run is seen to be alive; knows
    how many games finished when Ctrl-C stops it."""

    def __init__(self, total: int, *, every: float = PROGRESS_SECONDS,
                 clock: Callable[[], float] = time.monotonic) -> None:
        self.total, self.every, self.clock = total, every, clock
        self.done = 0
        self._last = clock()

    def __call__(self, done: int) -> None:
        self.done = done
        now = self.clock()
        if now - self._last >= self.every:
            print(f"game {done} of {self.total}", file=sys.stderr, flush=True)
            self._last = now


def add_parsers(sub: argparse._SubParsersAction, parser_class: type) -> None:
    teach = sub.add_parser("teach", help="demonstrate an activity to the robot (at a prompt, or --auto)")
    teach.add_argument("activity")
    teach.add_argument("--store", type=Path, help=STORE_HELP)
    teach.add_argument("--teacher-id", default=None, help="who is teaching (recorded with every pair)")
    teach.add_argument("--players", type=numbers.players, default=None, help="players in the room")
    teach.add_argument("--seed", type=numbers.seed, default=0)
    add_option_argument(teach)
    teach.add_argument("--speed", type=numbers.finite_float(1.0, 3.0), default=1.0,
                       help="move faster while teaching (1 to 3)")
    teach.add_argument("--skip-motion", action="store_true", help="do not play arm gestures while teaching")
    teach.add_argument("--auto", action="store_true", help="let a scripted teacher demonstrate whole games")
    teach.add_argument("--teacher", type=Path,
                       help="with --auto: a teacher model file (JSON), or 'scripted' (the default) for the "
                            "activity's own")
    teach.add_argument("--games", type=GAMES, default=5,
                       help=f"with --auto: how many games (default 5, at most {MAX_GAMES})")
    teach.add_argument("--environment", default="sim",
                       help="where the robot is: sim (the simulated room, default) or ros (with --robot FILE)")
    add_robot_argument(teach)
    add_room_argument(teach)
    add_driver(teach)  # on a robot: one slot off it (--driver user_view=...)

    demos = sub.add_parser("demos", help="import, export, list, undo or relabel stored demonstrations")
    demos_sub = demos.add_subparsers(dest="demos_command", required=True, parser_class=parser_class, metavar="ACTION")
    importing = demos_sub.add_parser("import", help="add a .csv or .jsonl file's pairs (all or nothing)")
    importing.add_argument("activity")
    importing.add_argument("file", type=Path)
    importing.add_argument("--store", type=Path, help=STORE_HELP)
    export = demos_sub.add_parser("export", help="write the pairs to a .csv or .jsonl file")
    export.add_argument("activity")
    export.add_argument("--out", type=output_file, required=True, help="the .csv or .jsonl file to write")
    export.add_argument("--store", type=Path, help=STORE_HELP)
    export.add_argument("--teacher", action="append", metavar="NAME", help="only this teacher's pairs")
    starter = demos_sub.add_parser(
        "starter", help="an activity's starter demonstrations: its scripted teacher's seeded games, as counts")
    starter.add_argument("activity")
    starter.add_argument("--out", type=output_file, required=True, help="the .csv file to write")
    starter.add_argument("--teacher", type=Path, default=Path("scripted"),
                         help="a teacher model file (default: the activity's own scripted teacher)")
    starter.add_argument("--games", type=GAMES, default=200, help=f"how many games (default 200, at most {MAX_GAMES})")
    starter.add_argument("--players", type=numbers.players, default=6)
    starter.add_argument("--seed", type=numbers.seed, default=0)
    add_option_argument(starter)
    listing = demos_sub.add_parser("list", help="the pairs taught, grouped by world state")
    disagree = demos_sub.add_parser("disagreements", help="world states where teachers chose differently")
    undo = demos_sub.add_parser("undo", help="remove one pair by its number")
    relabel = demos_sub.add_parser("relabel", help="change the behavior a pair teaches")
    for action in (listing, disagree, undo, relabel):
        action.add_argument("activity")
        action.add_argument("--store", type=Path, help=STORE_HELP)
    listing.add_argument("--teacher", action="append", metavar="NAME")
    undo.add_argument("id", type=numbers.positive_int)
    relabel.add_argument("id", type=numbers.positive_int)
    relabel.add_argument("behavior")

    coverage = sub.add_parser("coverage", help="the reachable situations taught 0 or 1 times: what to teach next")
    coverage.add_argument("activity")
    coverage.add_argument("--demos", type=Path, help="a store (.db), .csv or .jsonl (default: the built-in ones)")
    coverage.add_argument("--games", type=GAMES, default=40,
                          help=f"simulated games to find reachable states (default 40, at most {MAX_GAMES})")
    coverage.add_argument("--seed", type=numbers.seed, default=0)
    add_option_argument(coverage)
    for parser in (teach, importing, export, starter, listing, disagree, undo, relabel, coverage):
        add_facility(parser)


def demonstrations_arg(activity: Activity, path: Path | None, teachers: list[str] | None = None) -> Demonstrations:
    """The demonstrations a --demos option names, or the activity's built-in ones."""
    from tangy_bt.learning.store import load_demonstrations

    if path is None:
        return activity.default_demonstrations()
    return load_demonstrations(path, activity.schema, teachers=teachers)


def _teacher_model_path(activity: Activity, given: Path) -> Path:
    """A teacher model file, or ``scripted``: the one the activity ships."""
    if str(given) == "scripted" and not given.exists():
        shipped = activity.scripted_teacher()
        if shipped is None:
            raise TangyError(f"{activity.title} ships no scripted teacher: give --auto one with --teacher FILE "
                             f"(a teacher model)")
        return shipped
    return given


def _situation(state: dict[str, str]) -> str:
    return ", ".join(f"{k}={v}" for k, v in state.items())


def cmd_teach(args: argparse.Namespace, registry: PluginRegistry) -> int:
    from tangy_bt.teaching.prompt import TeachPrompt
    from tangy_bt.teaching.scripted import demonstrate_games
    from tangy_bt.teaching.session import TeachingSession, TeachingSettings
    from tangy_bt.teaching.teacher_model import TeacherModel

    with Facility(args.facility, registry, store=args.store) as facility:
        activity = facility.activity(args.activity)
        options = activity.resolve_options(args.activity_options)
        store = facility.store
        if args.auto:
            model = TeacherModel.load(_teacher_model_path(activity, args.teacher or Path("scripted")), activity.schema)
            finished: list[int] = []

            def on_game(index: int, pairs: int) -> None:
                finished.append(pairs)
                print(f"game {index}/{args.games}: {pairs} demonstrations", file=sys.stderr)
            try:
                stored = demonstrate_games(
                    activity, registry, store, model, games=args.games, seed=args.seed,
                    players=args.players or 6, teacher=args.teacher_id, options=options, on_game=on_game,
                    keep=lambda i, settings: record_teach(facility.root, activity.name, settings,
                                                          args.teacher_id or model.name,
                                                          teacher_model=str(args.teacher), game=i + 1))
            except KeyboardInterrupt:
                print(f"tangy: stopped after {len(finished)} of {args.games} games; their {sum(finished)} pairs "
                      f"are kept in {facility.store_path}", file=sys.stderr)
                return EXIT_INTERRUPTED
            games = "1 game" if args.games == 1 else f"{args.games} games"
            print(f"{model.name} demonstrated {games}: {stored} pairs stored in {facility.store_path}")
            print(f"each game is kept as a teaching session in {facility.folder.sessions} "
                  "(tangy sessions list; tangy sessions prune to forget them)")
            return 0
        if args.driver and args.environment != "ros":
            raise TangyError("teach --driver goes with --environment ros: it swaps one slot off the robot")
        chosen = {**dict(args.driver), **({"gesture": "none"} if args.skip_motion else {})}  # no arm: no [gesture]
        on_robot = ros_session_settings(activity, args.robot, args.environment, chosen)
        if on_robot and args.speed != 1.0:
            raise TangyError("--speed is for the simulated room: a real robot keeps to its own limits")
        settings = TeachingSettings(players=args.players or 4, seed=args.seed, options=options,
                                    speed_factor=args.speed, skip_motion=args.skip_motion,
                                    facility=facility.root, environment=args.environment,
                                    room=game_room(args.room, args.environment), **on_robot)
        kept = record_teach(facility.root, activity.name, settings, args.teacher_id)
        try:
            with TeachingSession(activity, registry, store, teacher=args.teacher_id or "teacher", settings=settings,
                                 sinks=[kept] if kept else None) as session:
                if kept is not None:
                    kept.attach(session.parts)
                TeachPrompt(session).cmdloop()
        finally:
            if kept is not None:
                kept.close()
    return 0


def cmd_demos(args: argparse.Namespace, registry: PluginRegistry) -> int:
    from tangy_bt.learning.disagreements import disagreements
    from tangy_bt.learning.inspection import format_distribution

    if args.demos_command == "starter":  # the scripted teacher's games: no store to open
        return _starter(Facility(args.facility, registry).activity(args.activity), args, registry)
    facility = Facility(args.facility, registry, store=args.store)
    activity = facility.activity(args.activity)
    schema = activity.schema
    with facility:
        store = facility.store
        action = args.demos_command
        if action == "import":
            print(f"imported {store.import_file(schema, args.file)} pairs into {facility.store_path}")
        elif action == "export":
            with writing(args.out):
                exported = store.export_file(schema, args.out, teachers=args.teacher)
            print(f"exported {exported} pairs to {args.out}")
        elif action == "undo":
            pair = facility.undo(activity.name, args.id)
            print(f"removed #{pair.id} ({pair.behavior} by {pair.teacher})")
        elif action == "relabel":
            pair = facility.relabel(schema, args.id, args.behavior)
            print(f"#{pair.id} now teaches {pair.behavior}")
        elif action == "list":
            demos = store.demonstrations(schema, teachers=args.teacher)
            teachers = ", ".join(store.teachers(activity.name)) or "nobody yet"
            print(f"{len(demos)} {activity.title} demonstrations by {teachers}")
            for key, counts in sorted(demos.by_state().items(), key=lambda kv: -sum(kv[1].values())):
                total = sum(counts.values())
                print(f"  [{total:3d}] {_situation(dict(zip(schema.feature_names, key)))}")
                print(f"        -> {format_distribution({b: n / total for b, n in counts.items()})}")
        else:
            found = disagreements(store, schema)
            if not found:
                print("no world state where teachers chose differently")
            for d in found:
                print(f"  {_situation(d.state)}")
                for teacher, shares in d.by_teacher.items():
                    print(f"      {teacher} ({d.counts[teacher]}): {format_distribution(shares)}")
    return 0


def _starter(activity: Activity, args: argparse.Namespace, registry: PluginRegistry) -> int:
    from tangy_bt.learning.files import write_counts
    from tangy_bt.teaching.scripted import starter_demonstrations
    from tangy_bt.teaching.teacher_model import TeacherModel

    if args.out.suffix != ".csv":
        raise TangyError(f"starter demonstrations are written as .csv, not {args.out.name}")
    model = TeacherModel.load(_teacher_model_path(activity, args.teacher), activity.schema)
    demos = starter_demonstrations(
        activity, registry, model, games=args.games, seed=args.seed, players=args.players,
        options=activity.resolve_options(args.activity_options),
        on_game=lambda i, n: print(f"game {i}/{args.games}: {n} demonstrations", file=sys.stderr))
    with writing(args.out):
        pairs = write_counts(args.out, schema=activity.schema, counts=demos.canonical(),
                             teacher=f"{model.name} (project)")
    print(f"{model.name} demonstrated {args.games} games: {pairs} pairs in {len(demos.by_state())} world states "
          f"written to {args.out}")
    return 0


def cmd_coverage(args: argparse.Namespace, registry: PluginRegistry) -> int:
    from tangy_bt.teaching.coverage import gaps, reachable_states

    activity = Facility(args.facility, registry).activity(args.activity)
    options = activity.resolve_options(args.activity_options)
    demos = demonstrations_arg(activity, args.demos)
    reachable: Counter[tuple[str, ...]] = Counter()
    progress = GameProgress(args.games)
    try:
        reachable_states(activity, registry, demos, games=args.games, seed=args.seed, options=options,
                         seen=reachable, on_game=progress)
        played, status = args.games, 0
    except KeyboardInterrupt:
        played, status = progress.done, EXIT_INTERRUPTED
        print(f"tangy: stopped after {played} of {args.games} games; what they found is below", file=sys.stderr)
    missing = gaps(demos, reachable)
    print(f"{len(reachable)} world states came up in {played} simulated games; "
          f"{len(missing)} of them were demonstrated fewer than twice. Teach these next, most likely first:")
    for gap in missing:
        print(f"  {gap.share:6.1%} of decisions, taught {gap.support}x: {_situation(gap.state)}")
    return status
