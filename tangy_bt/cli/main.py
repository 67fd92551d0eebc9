"""The ``tangy`` command. Errors a user can fix are one line and exit status 2.

Start-up matters on a care home's laptop: this module and the parsers import nothing heavy.
Each command imports what it needs (scikit-learn to train, pybullet to plan a gesture, OpenCV
to read a card) when it runs, and plugins' hooks are called only for the kinds a command asks
for (``tangy --help`` asks only for the commands plugins add).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections.abc import Sequence
from contextlib import ExitStack
from pathlib import Path
from typing import TYPE_CHECKING, Any, NoReturn

from tangy_bt import __version__
from tangy_bt.atomic_files import write_text_atomic
from tangy_bt.cli import app as cli_app
from tangy_bt.cli import behaviors as cli_behaviors
from tangy_bt.cli import game_options, numbers
from tangy_bt.cli import new_activity as cli_new
from tangy_bt.cli import robot as cli_robot
from tangy_bt.cli import room as cli_room
from tangy_bt.cli import sessions as cli_sessions
from tangy_bt.cli import study as cli_study
from tangy_bt.cli import supervising as cli_supervising
from tangy_bt.cli import teaching as cli_teaching
from tangy_bt.cli.arguments import add_driver, add_facility
from tangy_bt.cli.outputs import output_file
from tangy_bt.errors import PluginFault, TangyError
from tangy_bt.facility import Facility
from tangy_bt.registry import PluginRegistry, load_plugins

if TYPE_CHECKING:
    from tangy_bt.activity import Activity
    from tangy_bt.events import JsonLinesSink, Sink

EXIT_USAGE = 2
EXIT_GAME_FAILED = 1
EXIT_INTERNAL = 3
DEBUG_ENV = "TANGY_DEBUG"
DEFAULT_MIN_SUPPORT = 1  # tangy_bt.learning.support_guard.DEFAULT_MIN_SUPPORT, without importing it
MAX_GAME_MINUTES = 24 * 60.0


class OneLineParser(argparse.ArgumentParser):
    """argparse, but a usage mistake is one line naming the problem, not a usage dump; no
    abbreviated flags, so an activity's own option flags are never mistaken for ours."""

    def __init__(self, *args: object, **kwargs: object) -> None:
        kwargs.setdefault("allow_abbrev", False)
        super().__init__(*args, **kwargs)  # type: ignore[arg-type]

    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message} (see '{self.prog} --help')\n")


def build_parser(registry: PluginRegistry | None = None) -> argparse.ArgumentParser:
    parser = OneLineParser(prog="tangy", description=(
        "Teach Tangy a group activity by demonstration and let it facilitate the activity. "
        "Start with: tangy app (in a browser), or tangy run ACTIVITY (tangy plugins lists the activities)"))
    parser.add_argument("--version", action="version", version=f"tangy_bt {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=OneLineParser, metavar="COMMAND")

    run = sub.add_parser("run", help="facilitate a simulated game from the learned policy",
                         epilog="An activity's own options also work as flags, e.g. --pattern x for "
                                "bingo; 'tangy schema ACTIVITY' lists them.")
    run.add_argument("activity", help="the activity to play, e.g. bingo")
    run.add_argument("--players", type=numbers.players, default=6, help="residents at the tables (1-12, default 6)")
    run.add_argument("--residents", metavar="FILE",
                     help="who takes part: a 'name,seat' file, or 'facility' for the residents saved in the app "
                          "(default: --players residents with default names)")
    cli_room.add_room_argument(run)
    run.add_argument("--seed", type=numbers.seed, default=0, help="seed for residents, cards and the robot's draws")
    game_options.add_option_argument(run)
    run.add_argument("--policy", type=Path,
                     help="a policy file, or 'current' for the facility's current one ('tangy policy list') "
                          "(default: learn from the built-in demonstrations)")
    run.add_argument("--events", type=output_file, help="write every behavior and game event to this JSON Lines file")
    run.add_argument("--trace", type=output_file,
                     help="with --room: write the base's true and estimated pose at 10 Hz while it moves (JSON Lines)")
    run.add_argument("--realtime", action="store_true", help="run on the wall clock instead of simulated time")
    run.add_argument("--max-minutes", type=numbers.finite_float(0.0, MAX_GAME_MINUTES, above_minimum=True),
                     default=180.0, help=f"give up after this much game time (default 180, at most {MAX_GAME_MINUTES})")
    add_driver(run)
    run.add_argument("--environment", default="sim",
                     help="where the game runs: sim (the simulated room, default), ros (a robot over ROS, with "
                          "--robot FILE), or another installed one")
    cli_robot.add_robot_argument(run)
    run.add_argument("--min-support", type=numbers.non_negative_int, default=DEFAULT_MIN_SUPPORT, metavar="N",
                     help="in a state demonstrated fewer than N times, take the safe behavior instead of "
                          f"the forest's guess (default {DEFAULT_MIN_SUPPORT}; 0 trusts the forest everywhere)")
    add_facility(run)
    run.add_argument("--vision", action="store_true",
                     help="perceive with the real detectors (drivers named 'vision') on rendered camera frames")
    run.add_argument("--quiet", action="store_true", help="print only the outcome, not the transcript")
    cli_sessions.add_foxglove_argument(run)
    cli_supervising.add_arguments(run)

    sub.add_parser("plugins", help="list loaded activities, behavior executors and sensors, and where they came from")

    schema = sub.add_parser("schema", help="print an activity's world-state schema, percepts and options")
    schema.add_argument("activity")
    schema.add_argument("--json", action="store_true", help="as JSON")
    add_facility(schema)

    tree = sub.add_parser("tree", help="print the behavior tree that facilitates an activity")
    tree.add_argument("activity")
    tree.add_argument("--dot", type=output_file, metavar="FILE", help="also write the tree as Graphviz DOT to FILE")
    add_facility(tree)

    policy_cmd = sub.add_parser("policy", help="the facility's trained policies; what a policy learned, or its "
                                               "answer in one state")
    policy_sub = policy_cmd.add_subparsers(dest="policy_command", required=True, parser_class=OneLineParser,
                                           metavar="ACTION")
    show = policy_sub.add_parser("show", help="every demonstrated state with its support and distribution")
    show.add_argument("policy", type=Path)
    show.add_argument("--tree", type=numbers.non_negative_int, metavar="K",
                      help="draw decision tree K of the forest instead")
    show.add_argument("--dot", type=output_file, metavar="FILE", help="with --tree: also write that tree as DOT")
    query = policy_sub.add_parser("query", help="the distribution and support for one state")
    query.add_argument("policy", type=Path)
    query.add_argument("--state", nargs="+", required=True, metavar="FEATURE=VALUE")
    query.add_argument("--json", action="store_true", help="as JSON")
    listing = policy_sub.add_parser("list", help="the activity's trained policies, newest first, and the current one")
    listing.add_argument("activity")
    listing.add_argument("--json", action="store_true", help="as JSON")
    use = policy_sub.add_parser("use", help="make a trained policy the one the facility plays")
    use.add_argument("activity")
    use.add_argument("name", help="the policy's file name, as 'tangy policy list' shows it")
    for action in (show, query, listing, use):
        add_facility(action)

    train_cmd = sub.add_parser("train", help="learn a policy from demonstrations, kept in the facility as its "
                                             "current one")
    train_cmd.add_argument("activity")
    train_cmd.add_argument("--demos", type=Path,
                           help="a store (.db) or a .csv / .jsonl file of demonstrations (default: the built-in ones)")
    train_cmd.add_argument("--teacher", action="append", metavar="NAME",
                           help="learn only from this teacher's demonstrations (repeat to pool several)")
    train_cmd.add_argument("--out", type=output_file,
                           help="write the policy to this file instead of keeping it in the facility")
    train_cmd.add_argument("--seed", type=numbers.seed, default=0, help="the forest's seed (default 0)")
    add_facility(train_cmd)
    cli_teaching.add_parsers(sub, OneLineParser)
    cli_behaviors.add_parsers(sub, OneLineParser)
    cli_new.add_parsers(sub, OneLineParser)
    cli_app.add_parser(sub)
    cli_study.add_parsers(sub, OneLineParser)
    cli_room.add_parsers(sub, OneLineParser)
    cli_robot.add_parsers(sub, OneLineParser)
    cli_sessions.add_parsers(sub, OneLineParser)
    if registry is not None:
        for provided in registry.of_kind("command"):
            spec = provided.value
            spec.configure(sub.add_parser(spec.name, help=f"{spec.help} (from plugin {provided.origin.plugin!r})"))
    return parser


def _vision_drivers(registry: PluginRegistry, activity: Activity) -> dict[str, str]:
    """``--vision``'s drivers, saying in one line which percepts have none and stay simulated."""
    drivers = registry.vision_drivers(activity)
    simulated = [p for p in activity.percepts if p not in drivers]
    if simulated:
        print(f"--vision: no vision driver for {', '.join(simulated)}; simulated instead", file=sys.stderr)
    return drivers


def cmd_run(args: argparse.Namespace, registry: PluginRegistry) -> int:
    from tangy_bt.events import JsonLinesSink
    from tangy_bt.runtime.session import Session, SessionSettings, load_policy

    cli_supervising.check_arguments(args)
    facility = Facility(args.facility, registry, store=args.store)  # --store: only with --supervise
    activity = facility.activity(args.activity)
    options = activity.resolve_options(args.activity_options)  # refused before anything is trained
    args.policy = facility.policy_file(activity.name, args.policy)  # the session record names the file
    policy = load_policy(activity, args.policy)
    sinks: list[Sink] = [] if args.quiet else [cli_supervising.transcript(args, activity)]
    on_robot = cli_robot.ros_session_settings(activity, args.robot, args.environment,  # checked before anything moves
                                              dict(args.driver))
    room = cli_room.game_room(args.room, args.environment)
    drivers = {**on_robot.pop("drivers", {}), **(_vision_drivers(registry, activity) if args.vision else {}),
               **dict(args.driver)}
    realtime = args.realtime or on_robot.pop("realtime", False) or args.supervise is not None
    settings = SessionSettings(players=args.players, seed=args.seed, options=options, realtime=realtime,
                               max_minutes=args.max_minutes, drivers=drivers, environment=args.environment,
                               min_support=args.min_support, facility=facility.root,
                               residents=facility.residents_named(args.residents), room=room, **on_robot)
    if args.trace is not None and room is None:
        raise TangyError("--trace records the base moving in a room: give --room FILE or --room default, not plain")
    with ExitStack() as records:  # each record is put in place when the game ends, however it ends
        if args.events is not None:
            sinks.append(records.enter_context(JsonLinesSink(args.events)))
        trace = records.enter_context(JsonLinesSink(args.trace, "the trace")) if args.trace is not None else None
        recorder = cli_sessions.record_run(args, activity, settings, policy, sinks)  # once the outputs are open
        if recorder is not None:
            records.callback(recorder.close)
        game = recorder.header.id if recorder is not None else f"run-seed-{args.seed}"
        supervised = cli_supervising.supervised_game(args, facility, activity, policy, records, game)
        review = supervised.review if supervised is not None else None
        if supervised is not None:
            policy = supervised.starting_policy(policy)
        with Session(activity, policy, registry, settings, sinks, review=review) as session:
            prompt = None
            if supervised is not None:
                prompt = cli_supervising.Prompt(activity, supervised.attach(session),
                                                running=lambda: not session.events.of_type("end"))
                prompt.start()
            if trace is not None:
                session.env.trace = _trace_writer(trace)
            if args.environment != "sim":
                cli_robot.console_controls(session)
            if recorder is not None:
                recorder.attach(session.parts)
            succeeded = session.run()
            message = session.events.of_type("end")[-1]["message"]
            if supervised is not None and prompt is not None:
                supervised.close()  # every verdict kept; the transcript ends with the tally
                prompt.join()
                if args.quiet:
                    print(f"Supervised by {supervised.caregiver}: {supervised.supervisor.summary()}")
    if succeeded:
        if args.quiet:  # otherwise the transcript's last line already said it
            print(f"Game over: {message.rstrip('.')}.")
        return 0
    print(f"tangy: the game did not reach its goal: {message}", file=sys.stderr)
    return EXIT_GAME_FAILED


def _trace_writer(out: JsonLinesSink) -> Any:
    """One JSON line per base sample: t, the true pose and the particle filter's (radians)."""
    def write(t: float, truth: tuple[float, float, float], estimate: tuple[float, float, float] | None) -> None:
        est = estimate or truth
        out({"t": round(t, 6), "x": round(truth[0], 6), "y": round(truth[1], 6), "theta": round(truth[2], 6),
             "est_x": round(est[0], 6), "est_y": round(est[1], 6), "est_theta": round(est[2], 6)})
    return write


def cmd_plugins(registry: PluginRegistry) -> int:
    registry.load_all()
    sections = (("activity", "Activities"), ("executor", "Behavior executors"), ("sensor", "Sensors"),
                ("skeleton", "Skeleton sources"), ("environment", "Environments"), ("command", "Commands"),
                ("tree", "Trees"), ("app_page", "App pages"))
    for kind, title in sections:
        print(f"{title}:")
        for p in registry.of_kind(kind):
            slot = (p.value.path if kind == "app_page" else p.name
                    if kind in ("activity", "environment", "command", "tree") else f"{p.slot}={p.name}")
            print(f"  {slot:28} plugin {p.origin.plugin!r} from {p.origin.describe()}")
    if registry.failures:
        print("Failed to load:")
        for failure in registry.failures:
            print(f"  {failure.plugin}: {failure.reason}")
    return 0


def cmd_schema(args: argparse.Namespace, registry: PluginRegistry) -> int:
    from tangy_bt.activity import CORE_PERCEPTS

    activity = Facility(args.facility, registry).activity(args.activity)
    schema = activity.schema
    if args.json:
        print(json.dumps({**schema.to_dict(), "percepts": list(activity.percepts),
                          "options": [o.describe() for o in activity.options]}, indent=2))
        return 0
    print(f"{schema.activity} world-state schema, version {schema.version}")
    for feature in schema.features:
        print(f"  {feature.name}: {' | '.join(feature.values)}")
        if feature.description:
            print(f"      {feature.description}")
    print(f"behaviors: {', '.join(schema.behaviors)}")
    print(f"percepts: {', '.join([*CORE_PERCEPTS, *activity.percepts])}")
    for option in activity.options:
        print(f"option --{option.name} (default {option.default}; {option.allowed()}): {option.help}")
    return 0


def cmd_tree(args: argparse.Namespace, registry: PluginRegistry) -> int:
    import numpy as np
    import py_trees

    activity = Facility(args.facility, registry).activity(args.activity)
    uniform = 1.0 / len(activity.schema.behaviors)
    root = registry.trees().create_facilitation_root(
        activity, policy=lambda state: {b: uniform for b in activity.schema.behaviors}, rng=np.random.default_rng(0))
    print(py_trees.display.unicode_tree(root))
    if args.dot is not None:
        write_text_atomic(args.dot, py_trees.display.dot_tree(root).to_string())
        print(f"DOT written to {args.dot}")
    return 0


def cmd_policy(args: argparse.Namespace, registry: PluginRegistry) -> int:
    from tangy_bt.learning import inspection, policy_file

    facility = Facility(args.facility, registry)
    if args.policy_command in ("list", "use"):
        return _policies(args, facility)
    activity = facility.activity(policy_file.activity_of(args.policy))
    policy = policy_file.load(args.policy, activity.schema)
    if args.policy_command == "query":
        state = inspection.parse_state(args.state, policy)
        probabilities, support = policy.distribution(state), policy.support(state)
        if args.json:
            print(json.dumps({"probabilities": probabilities, "support": support}, indent=2))
        else:
            print(f"support {support}: {inspection.format_distribution(probabilities)}")
        return 0
    if args.tree is not None:
        print(inspection.tree_text(policy, args.tree))
        if args.dot is not None:
            write_text_atomic(args.dot, inspection.tree_dot(policy, args.tree))
            print(f"DOT written to {args.dot}")
        return 0
    labels = {b.name: b.label for b in activity.behaviors()}
    forest = policy.trained
    print(f"{policy.schema.activity} policy: {len(forest.demonstrations_)} demonstrations, "
          f"{forest.n_estimators} trees, seed {forest.random_state}")
    for state, support, distribution in inspection.demonstrated_states(policy):
        print(f"  [{support:3d}] {policy.schema.sentence(state)}\n"
              f"        -> {inspection.format_distribution(distribution, labels=labels)}")
    return 0


def _policies(args: argparse.Namespace, facility: Facility) -> int:
    """``tangy policy list|use``: the facility's trained policies of one activity."""
    activity = facility.activity(args.activity)
    if args.policy_command == "use":
        chosen = facility.use_policy(activity.name, args.name)
        print(f"{activity.title} now plays {chosen.name}: {chosen.describe()}")
        return 0
    kept = facility.policies(activity.name)
    if args.json:
        print(json.dumps([{**p.to_json(), "current": p.current} for p in kept], indent=2))
        return 0
    if not kept:
        print(f"no {activity.title} policy trained in this facility yet: games use the built-in demonstrations "
              f"('tangy train {activity.name}')")
    for p in kept:
        print(f"{'*' if p.current else ' '} {p.name:24} {p.describe()}")
    return 0


def _progress_bar():  # noqa: ANN202 - a Progress callback, or None when nobody watches
    if not sys.stderr.isatty():
        return None

    def show(done: int, total: int) -> None:
        filled = 30 * done // total
        print(f"\rtraining [{'#' * filled}{'.' * (30 - filled)}] {done}/{total} trees", end="", file=sys.stderr,
              flush=True)

    return show


def cmd_train(args: argparse.Namespace, registry: PluginRegistry) -> int:
    facility = Facility(args.facility, registry)
    activity = facility.activity(args.activity)
    demos, teachers, source = facility.training_data(activity, args.demos, args.teacher)
    _, kept = facility.train(demos, teachers=teachers, source=source, seed=args.seed, progress=_progress_bar(),
                             out=args.out)
    if sys.stderr.isatty():
        print(file=sys.stderr)
    where = f"written to {args.out}" if kept is None else f"kept in the facility as {kept.name}, now the current one"
    print(f"Learned a {activity.title} policy from {len(demos)} demonstrations "
          f"({len(demos.by_state())} world states); {where}")
    return 0


COMMANDS = {
    "run": cmd_run, "schema": cmd_schema, "tree": cmd_tree, "policy": cmd_policy, "train": cmd_train,
    "teach": cli_teaching.cmd_teach, "demos": cli_teaching.cmd_demos, "coverage": cli_teaching.cmd_coverage,
    "new": cli_new.cmd_new, "app": cli_app.cmd_app, "study": cli_study.cmd_study, "room": cli_room.cmd_room,
    "robot": cli_robot.cmd_robot,
    "behavior": cli_behaviors.cmd_behavior, "gesture": cli_behaviors.cmd_gesture,
    "sessions": cli_sessions.cmd_sessions,
}


def _dispatch(args: argparse.Namespace, registry: PluginRegistry) -> int:
    for failure in registry.failures:
        print(f"tangy: warning: plugin {failure.plugin!r} not loaded: {failure.reason}", file=sys.stderr)
    if args.command == "plugins":
        return cmd_plugins(registry)
    if args.command in COMMANDS:
        return COMMANDS[args.command](args, registry)
    return next(p.value for p in registry.of_kind("command") if p.name == args.command).run(args, registry)


def _plugin_fault(exc: PluginFault, registry: PluginRegistry) -> str:
    origin = None
    try:
        origin = registry.origin_of(registry.activity(exc.activity))
    except TangyError:
        pass
    where = f"plugin {origin.plugin!r} ({origin.describe()})" if origin else f"the {exc.activity!r} activity plugin"
    return f"tangy: {where} is at fault, not your input: {exc}; please report it to the plugin's authors"


def _bug(exc: Exception, registry: PluginRegistry) -> str:
    """One line for a bug: the plugin whose code raised, when it is a plugin's, else the core's."""
    what = f"{type(exc).__name__}: {exc}".rstrip(": ")
    found = registry.origin_in_traceback(exc.__traceback__)
    if found is None:
        return f"tangy: internal error: {what} (set {DEBUG_ENV}=1 to see details)"
    origin, where = found
    return (f"tangy: plugin {origin.plugin!r} ({origin.describe()}) failed at {where}: {what}; "
            f"please report it to the plugin's authors (set {DEBUG_ENV}=1 to see details)")


def main(argv: Sequence[str] | None = None) -> int:
    registry = load_plugins()
    argv = list(sys.argv[1:] if argv is None else argv)
    args, extra = build_parser(registry).parse_known_args(argv)
    try:
        game_options.collect(args, extra, registry)
        return _dispatch(args, registry)
    except TangyError as exc:
        print(f"tangy: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except PluginFault as exc:
        print(_plugin_fault(exc, registry), file=sys.stderr)
        return EXIT_INTERNAL
    except KeyboardInterrupt:
        print("tangy: stopped", file=sys.stderr)
        return 130
    except BrokenPipeError:  # the reader (e.g. head) went away: not an error worth a word
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141
    except OSError as exc:  # a file a command could not read or write, not wrapped where it was used
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"tangy: error: {where}{exc.strerror or exc}", file=sys.stderr)
        return EXIT_USAGE
    except Exception as exc:  # a bug, not the user's doing: still no traceback on their screen
        if os.environ.get(DEBUG_ENV):
            raise
        print(_bug(exc, registry), file=sys.stderr)
        return EXIT_INTERNAL


if __name__ == "__main__":
    sys.exit(main())
