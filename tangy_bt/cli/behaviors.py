"""``tangy behavior`` and ``tangy gesture``: a facility's behaviors from the command line."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from tangy_bt.behaviors.library import BehaviorLibrary
from tangy_bt.cli import numbers
from tangy_bt.cli.outputs import output_file
from tangy_bt.errors import TangyError
from tangy_bt.facility import FACILITY_HELP, Facility
from tangy_bt.motion import bounds
from tangy_bt.registry import PluginRegistry


def add_parsers(sub: argparse._SubParsersAction, parser_class: type) -> None:
    behavior = sub.add_parser("behavior", help="list, show, create, change, reset or delete the robot's behaviors")
    actions = behavior.add_subparsers(dest="behavior_command", required=True, parser_class=parser_class,
                                      metavar="ACTION")
    listing = actions.add_parser("list", help="every behavior, and whether this facility changed it")
    show = actions.add_parser("show", help="one behavior: speech, gesture and the arm trajectory")
    show.add_argument("name")
    show.add_argument("--json", action="store_true", help="as JSON, with the trajectory at the control rate")
    speech = actions.add_parser("set-speech", help="change what the robot says")
    speech.add_argument("name")
    speech.add_argument("text")
    speech.add_argument("--teacher", help="who made the change (counted by 'tangy study objective')")
    reset = actions.add_parser("reset", help="back to the default speech and gesture")
    reset.add_argument("name")
    create = actions.add_parser("create", help="a new behavior for this facility: it gets a teach button and can "
                                               "be learned")
    create.add_argument("name", help="lowercase letters, digits and _, e.g. sing_a_song")
    create.add_argument("--label", required=True, help="what its button says, e.g. 'Sing a song'")
    create.add_argument("--speech", help="what the robot says ({name} is the player it is with)")
    create.add_argument("--location", choices=("front", "player"),
                        help="go to the front, or to the player (the one it is with, else the one asking for help); "
                             "default: stay")
    create.add_argument("--from", dest="source", metavar="EXISTING",
                        help="start from this behavior's speech, gesture and location")
    create.add_argument("--teacher", help="who created it (counted by 'tangy study objective')")
    delete = actions.add_parser("delete", help="remove a behavior this facility created")
    delete.add_argument("name")
    delete.add_argument("--store", type=Path,
                        help="the facility's demonstrations store (default FACILITY/demonstrations.db)")
    delete.add_argument("--with-demonstrations", action="store_true",
                        help="also delete the demonstrations that name it (else they stop the deletion)")
    preview = actions.add_parser("preview", help="render the robot performing the behavior, as a GIF")
    preview.add_argument("name")
    preview.add_argument("--out", type=output_file, required=True, help="the .gif to write")

    gesture = sub.add_parser("gesture", help="teach a behavior's gesture from a recorded demonstration")
    gesture_actions = gesture.add_subparsers(dest="gesture_command", required=True, parser_class=parser_class,
                                             metavar="ACTION")
    learn = gesture_actions.add_parser("learn", help="retarget a recording (.bvh or .json) to Tangy's arms")
    learn.add_argument("file", type=Path)
    learn.add_argument("--behavior", required=True)
    seconds = numbers.finite_float(0.0, bounds.MAX_FRAMES / bounds.MIN_FPS)
    learn.add_argument("--start", type=seconds, default=0.0, help="use the recording from this second")
    learn.add_argument("--end", type=seconds, help="... up to this second (at most "
                       f"{bounds.MAX_SEGMENT_SECONDS:g} s after the start)")
    learn.add_argument("--fps", type=numbers.finite_float(bounds.MIN_FPS, bounds.MAX_FPS),
                       help="the recording's real frame rate, if its header is wrong")
    learn.add_argument("--teacher", help="who demonstrated it (counted by 'tangy study objective')")
    learn.add_argument("--max-seconds", type=numbers.finite_float(bounds.MIN_GESTURE_SECONDS,
                                                                  bounds.MAX_GESTURE_SECONDS),
                       help="let the robot's gesture last this long (default: twice the demonstrated segment, or "
                            f"10 s if that is longer; {bounds.MIN_GESTURE_SECONDS:g} to "
                            f"{bounds.MAX_GESTURE_SECONDS:g} s)")
    for parser in (listing, show, speech, reset, preview, learn, create, delete):
        parser.add_argument("--activity", help="whose behaviors (default: the installed activity, if only one)")
        parser.add_argument("--facility", type=Path,
                            help=FACILITY_HELP)


def _library(args: argparse.Namespace, registry: PluginRegistry) -> BehaviorLibrary:
    name = args.activity
    if name is None:
        installed = registry.activity_names
        if len(installed) != 1:
            raise TangyError(f"several activities are installed ({', '.join(installed)}); "
                             "choose one with --activity")
        name = installed[0]
    return Facility(args.facility, registry).library(name)


def cmd_behavior(args: argparse.Namespace, registry: PluginRegistry) -> int:
    library = _library(args, registry)
    action = args.behavior_command
    if action == "list":
        for name, spec in library.behaviors().items():
            mark = "+" if library.is_created(name) else "*" if library.customised(name) else " "
            gesture = f" [{spec.gesture.name}]" if spec.gesture else ""
            print(f"{mark} {name:20} {spec.label}{gesture}")
        print("(* changed by this facility, + created by this facility)")
        return 0
    if action == "create":
        spec = library.create(args.name, args.label, speech=args.speech, location=args.location, source=args.source,
                              by=args.teacher)
        print(f"created {spec.name} ({spec.label}): it says {spec.speech or '(nothing yet)'!r}; teach it with its "
              f"button in 'tangy app', or 'do {spec.name}' in 'tangy teach'")
        return 0
    if action == "delete":
        return _delete(library, args, registry)
    if action == "set-speech":
        print(f"{args.name} now says: {library.save(args.name, speech=args.text, by=args.teacher).speech}")
        return 0
    if action == "reset":
        print(f"{args.name} is back to its default: {library.reset(args.name).speech or '(no speech)'}")
        return 0
    import numpy as np

    from tangy_bt.behavior import ARM_JOINTS
    from tangy_bt.motion import preview
    from tangy_bt.motion.body import planning_body
    from tangy_bt.motion.learn import gesture_trajectory
    from tangy_bt.motion.time_parameterisation import JointTrajectory

    spec = library.get(args.name)
    body = planning_body()
    trajectory = gesture_trajectory(spec.gesture, body) if spec.gesture is not None else None
    if action == "preview":
        if trajectory is None:
            trajectory = JointTrajectory(0.1, np.zeros((20, len(ARM_JOINTS))))  # it only speaks: arms at rest
        images = preview.frames(body, trajectory)
        preview.write_gif(images, args.out)
        print(f"{args.name}: {len(images)} frames ({trajectory.duration:.1f} s) written to {args.out}")
        return 0
    if args.json:
        print(json.dumps({
            "name": spec.name, "label": spec.label, "speech": spec.speech, "tablet": spec.tablet,
            "location": spec.location, "customised": library.customised(spec.name),
            "gesture": None if spec.gesture is None else spec.gesture.name,
            "gesture_by": spec.gesture_by, "gestures": {item: g.name for item, g in spec.gestures.items()},
            "trajectory": None if trajectory is None else trajectory.to_json(),
        }))
        return 0
    print(f"{spec.name}: {spec.label}{' (changed by this facility)' if library.customised(spec.name) else ''}")
    print(f"  says:    {spec.speech or '(nothing)'}")
    if trajectory is not None and spec.gesture is not None:
        print(f"  gesture: {spec.gesture.name}, {len(spec.gesture.keyframes)} key poses, "
              f"{trajectory.duration:.1f} s at no more than 15 deg/s")
    for item, move in spec.gestures.items():
        print(f"  for {spec.gesture_by} {item!r}: {move.name}, {len(move.keyframes)} key poses")
    if spec.location:
        print(f"  goes to: {'the player who asked' if spec.location == 'user' else 'the front of the room'}")
    return 0


def _delete(library: BehaviorLibrary, args: argparse.Namespace, registry: PluginRegistry) -> int:
    with Facility(library.facility, registry, store=args.store) as facility:
        forgotten = facility.delete_behavior(library.activity.name, args.name,
                                             with_demonstrations=args.with_demonstrations)
    also = f", and {forgotten} demonstrations naming it" if forgotten else ""
    print(f"deleted {args.name}{also}; policies trained with it must be trained again")
    return 0


def cmd_gesture(args: argparse.Namespace, registry: PluginRegistry) -> int:
    from tangy_bt.behaviors.editor import BehaviorEditor

    editor = BehaviorEditor(_library(args, registry))
    editor.select(args.behavior)
    editor.choose(speech=False, gesture=True)
    clip = registry.skeleton_reader(args.file)(args.file, args.fps)
    learned = editor.demonstrate(clip, start=args.start, end=args.end, label=f"learned from {args.file.name}",
                                 max_seconds=args.max_seconds)
    editor.save(by=args.teacher)
    print(f"{args.behavior} learned its gesture from {args.file.name}: {learned.summary()} "
          f"(within 15 deg/s, joint limits, no self-collision)")
    return 0
