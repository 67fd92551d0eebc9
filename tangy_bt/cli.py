"""The ``tangy`` command. Errors a user can fix are one line and exit status 2."""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import NoReturn

import numpy as np
import py_trees

from tangy_bt import __version__, cli_behaviors, cli_cards, cli_teaching, inspect_policy, policy_file
from tangy_bt.behavior_library import default_facility
from tangy_bt.errors import TangyError
from tangy_bt.events import JsonLinesSink, Sink, TranscriptSink
from tangy_bt.plugins import PluginRegistry, load_plugins
from tangy_bt.policy import ActivityPolicy
from tangy_bt.runtime import Session, SessionSettings, load_policy
from tangy_bt.unsure import DEFAULT_MIN_SUPPORT
from tangy_trees.activity_tree import create_facilitation_root

TEACHING_COMMANDS = {
    "teach": cli_teaching.cmd_teach, "demos": cli_teaching.cmd_demos, "coverage": cli_teaching.cmd_coverage,
    "behavior": cli_behaviors.cmd_behavior, "gesture": cli_behaviors.cmd_gesture, "cards": cli_cards.cmd_cards,
}
EXIT_USAGE = 2
EXIT_GAME_FAILED = 1
EXIT_INTERNAL = 3
DEBUG_ENV = "TANGY_DEBUG"


class OneLineParser(argparse.ArgumentParser):
    """argparse, but a usage mistake is one line naming the problem, not a usage dump."""

    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message} (see '{self.prog} --help')\n")


def _players(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"players must be a whole number from 1 to 12, not {text!r}") from None
    if not 1 <= value <= 12:
        raise argparse.ArgumentTypeError(f"players must be from 1 to 12, not {value}")
    return value


def _driver(text: str) -> tuple[str, str]:
    slot, sep, name = text.partition("=")
    if not sep or not slot or not name:
        raise argparse.ArgumentTypeError(f"--driver takes SLOT=NAME (e.g. speech=sim), not {text!r}")
    return slot, name


def build_parser() -> argparse.ArgumentParser:
    parser = OneLineParser(prog="tangy", description=(
        "Teach Tangy a group activity by demonstration and let it facilitate the activity. "
        "Start with: tangy run bingo"))
    parser.add_argument("--version", action="version", version=f"tangy_bt {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=OneLineParser, metavar="COMMAND")

    run = sub.add_parser("run", help="facilitate a simulated game from the learned policy")
    run.add_argument("activity", help="the activity to play, e.g. bingo")
    run.add_argument("--players", type=_players, default=6, help="residents at the tables (1-12, default 6)")
    run.add_argument("--seed", type=int, default=0, help="seed for residents, cards and the robot's draws")
    run.add_argument("--pattern", help="winning pattern (bingo: line, four_corners, x, blackout; default line)")
    run.add_argument("--policy", type=Path,
                     help="a policy file from 'tangy train' (default: learn from the built-in demonstrations)")
    run.add_argument("--events", type=Path, help="write every behavior and game event to this JSON Lines file")
    run.add_argument("--realtime", action="store_true", help="run on the wall clock instead of simulated time")
    run.add_argument("--max-minutes", type=float, default=180.0, help="give up after this much game time (default 180)")
    run.add_argument("--driver", type=_driver, action="append", default=[], metavar="SLOT=NAME",
                     help="use a named driver for a modality or percept (see 'tangy plugins')")
    run.add_argument("--min-support", type=int, default=DEFAULT_MIN_SUPPORT, metavar="N",
                     help="in a state demonstrated fewer than N times, take the safe behavior instead of "
                          f"the forest's guess (default {DEFAULT_MIN_SUPPORT}; 0 trusts the forest everywhere)")
    run.add_argument("--facility", type=Path,
                     help="the facility folder whose customised behaviors to use (default $TANGY_FACILITY "
                          "or ~/.local/share/tangy_bt/facility)")
    run.add_argument("--vision", action="store_true",
                     help="perceive cards and help requests with the real detectors on rendered camera frames")
    run.add_argument("--quiet", action="store_true", help="print only the outcome, not the transcript")

    sub.add_parser("plugins", help="list loaded activities, behavior executors and sensors, and where they came from")

    schema = sub.add_parser("schema", help="print an activity's world-state schema")
    schema.add_argument("activity")
    schema.add_argument("--json", action="store_true", help="as JSON")

    tree = sub.add_parser("tree", help="print the behavior tree that facilitates an activity")
    tree.add_argument("activity")
    tree.add_argument("--dot", type=Path, metavar="FILE", help="also write the tree as Graphviz DOT to FILE")

    policy_cmd = sub.add_parser("policy", help="show what a policy file learned, or ask it about one state")
    policy_sub = policy_cmd.add_subparsers(dest="policy_command", required=True, parser_class=OneLineParser,
                                           metavar="ACTION")
    show = policy_sub.add_parser("show", help="every demonstrated state with its support and distribution")
    show.add_argument("policy", type=Path)
    show.add_argument("--tree", type=int, metavar="K", help="draw decision tree K of the forest instead")
    show.add_argument("--dot", type=Path, metavar="FILE", help="with --tree: also write that tree as DOT")
    query = policy_sub.add_parser("query", help="the distribution and support for one state")
    query.add_argument("policy", type=Path)
    query.add_argument("--state", nargs="+", required=True, metavar="FEATURE=VALUE")
    query.add_argument("--json", action="store_true", help="as JSON")

    train_cmd = sub.add_parser("train", help="learn a policy file from demonstrations")
    train_cmd.add_argument("activity")
    train_cmd.add_argument("--demos", type=Path,
                           help="a store (.db) or a .csv / .jsonl file of demonstrations (default: the built-in ones)")
    train_cmd.add_argument("--teacher", action="append", metavar="NAME",
                           help="learn only from this teacher's demonstrations (repeat to pool several)")
    train_cmd.add_argument("--out", type=Path, required=True, help="where to write the policy file")
    train_cmd.add_argument("--seed", type=int, default=0, help="the forest's seed (default 0)")
    cli_teaching.add_parsers(sub, OneLineParser)
    cli_behaviors.add_parsers(sub, OneLineParser)
    cli_cards.add_parsers(sub, OneLineParser)
    return parser


def cmd_run(args: argparse.Namespace, registry: PluginRegistry) -> int:
    activity = registry.activity(args.activity)
    options = {"pattern": args.pattern} if args.pattern is not None else {}
    activity.resolve_options(options)  # a bad pattern is refused before anything is trained
    policy = load_policy(activity, args.policy)
    sinks: list[Sink] = [] if args.quiet else [TranscriptSink(sys.stdout)]
    jsonl = None
    if args.events is not None:
        try:
            jsonl = JsonLinesSink(args.events)
        except OSError as exc:
            raise TangyError(f"cannot write events to {args.events}: {exc.strerror}") from None
        sinks.append(jsonl)
    drivers = {**({"user_view": "vision", "help_requests": "vision"} if args.vision else {}), **dict(args.driver)}
    settings = SessionSettings(players=args.players, seed=args.seed, options=options, realtime=args.realtime,
                               max_minutes=args.max_minutes, drivers=drivers,
                               min_support=max(0, args.min_support), facility=args.facility or default_facility())
    try:
        session = Session(activity, policy, registry, settings, sinks)
        succeeded = session.run()
    finally:
        if jsonl is not None:
            jsonl.close()
    end = session.events.of_type("end")
    message = end[-1]["message"] if end else session.game.outcome
    if succeeded:
        if args.quiet:  # otherwise the transcript's last line already said it
            print(f"Game over: {message}.")
        return 0
    print(f"tangy: the game did not end with a celebrated win: {message}", file=sys.stderr)
    return EXIT_GAME_FAILED


def cmd_plugins(registry: PluginRegistry) -> int:
    sections = (("activity", "Activities"), ("executor", "Behavior executors"), ("sensor", "Sensors"),
                ("skeleton", "Skeleton sources"))
    for kind, title in sections:
        print(f"{title}:")
        for p in registry.of_kind(kind):
            slot = p.name if kind == "activity" else f"{p.slot}={p.name}"
            print(f"  {slot:28} plugin {p.origin.plugin!r} from {p.origin.describe()}")
    if registry.failures:
        print("Failed to load:")
        for failure in registry.failures:
            print(f"  {failure.plugin}: {failure.reason}")
    return 0


def cmd_schema(args: argparse.Namespace, registry: PluginRegistry) -> int:
    schema = registry.activity(args.activity).schema
    if args.json:
        print(json.dumps(schema.to_dict(), indent=2))
        return 0
    print(f"{schema.activity} world-state schema, version {schema.version}")
    for feature in schema.features:
        print(f"  {feature.name}: {' | '.join(feature.values)}")
        if feature.description:
            print(f"      {feature.description}")
    print(f"behaviors: {', '.join(schema.behaviors)}")
    return 0


def cmd_tree(args: argparse.Namespace, registry: PluginRegistry) -> int:
    activity = registry.activity(args.activity)
    uniform = 1.0 / len(activity.schema.behaviors)
    root = create_facilitation_root(activity, policy=lambda state: {b: uniform for b in activity.schema.behaviors},
                                    rng=np.random.default_rng(0))
    print(py_trees.display.unicode_tree(root))
    if args.dot is not None:
        _write(args.dot, py_trees.display.dot_tree(root).to_string())
        print(f"DOT written to {args.dot}")
    return 0


def _policy_from_file(path: Path, registry: PluginRegistry) -> ActivityPolicy:
    return policy_file.load(path, registry.activity(policy_file.activity_of(path)).schema)


def cmd_policy(args: argparse.Namespace, registry: PluginRegistry) -> int:
    policy = _policy_from_file(args.policy, registry)
    if args.policy_command == "query":
        state = inspect_policy.parse_state(args.state, policy)
        probabilities, support = policy.distribution(state), policy.support(state)
        if args.json:
            print(json.dumps({"probabilities": probabilities, "support": support}, indent=2))
        else:
            print(f"support {support}: {inspect_policy.format_distribution(probabilities)}")
        return 0
    if args.tree is not None:
        print(inspect_policy.tree_text(policy, args.tree))
        if args.dot is not None:
            _write(args.dot, inspect_policy.tree_dot(policy, args.tree))
            print(f"DOT written to {args.dot}")
        return 0
    names = policy.schema.feature_names
    print(f"{policy.schema.activity} policy: {len(policy.demonstrations_)} demonstrations, "
          f"{policy.n_estimators} trees, seed {policy.random_state}")
    for state, support, distribution in inspect_policy.demonstrated_states(policy):
        situation = ", ".join(f"{n}={state[n]}" for n in names)
        print(f"  [{support:3d}] {situation}\n        -> {inspect_policy.format_distribution(distribution)}")
    return 0


def _write(path: Path, text: str) -> None:
    try:
        path.write_text(text, encoding="utf-8")
    except OSError as exc:
        raise TangyError(f"cannot write {path}: {exc.strerror}") from None


def _progress_bar():  # noqa: ANN202 - a Progress callback, or None when nobody watches
    if not sys.stderr.isatty():
        return None

    def show(done: int, total: int) -> None:
        filled = 30 * done // total
        print(f"\rtraining [{'#' * filled}{'.' * (30 - filled)}] {done}/{total} trees", end="", file=sys.stderr,
              flush=True)

    return show


def cmd_train(args: argparse.Namespace, registry: PluginRegistry) -> int:
    activity = registry.activity(args.activity)
    demos = cli_teaching.demonstrations_arg(activity, args.demos, args.teacher)
    policy = ActivityPolicy(activity.schema, random_state=args.seed).fit(demos, progress=_progress_bar())
    if sys.stderr.isatty():
        print(file=sys.stderr)
    try:
        policy_file.save(policy, args.out)
    except OSError as exc:
        raise TangyError(f"cannot write {args.out}: {exc.strerror}") from None
    print(f"Learned a {activity.title} policy from {len(demos)} demonstrations "
          f"({len(demos.by_state())} world states); written to {args.out}")
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        registry = load_plugins()
        for failure in registry.failures:
            print(f"tangy: warning: plugin {failure.plugin!r} not loaded: {failure.reason}", file=sys.stderr)
        if args.command == "run":
            return cmd_run(args, registry)
        if args.command == "plugins":
            return cmd_plugins(registry)
        if args.command == "schema":
            return cmd_schema(args, registry)
        if args.command == "tree":
            return cmd_tree(args, registry)
        if args.command == "policy":
            return cmd_policy(args, registry)
        if args.command in TEACHING_COMMANDS:
            return TEACHING_COMMANDS[args.command](args, registry)
        return cmd_train(args, registry)
    except TangyError as exc:
        print(f"tangy: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print("tangy: stopped", file=sys.stderr)
        return 130
    except BrokenPipeError:  # the reader (e.g. head) went away: not an error worth a word
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141
    except Exception as exc:  # a bug, not the user's doing: still no traceback on their screen
        if os.environ.get(DEBUG_ENV):
            raise
        print(f"tangy: internal error: {type(exc).__name__}: {exc} (set {DEBUG_ENV}=1 to see details)",
              file=sys.stderr)
        return EXIT_INTERNAL


if __name__ == "__main__":
    sys.exit(main())
