"""``tangy behavior`` and ``tangy gesture``: a facility's behaviors from the command line."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from tangy_bt.behaviors.library import BehaviorLibrary
from tangy_bt.facility import FACILITY_HELP
from tangy_bt.errors import TangyError
from tangy_bt.registry import PluginRegistry


def add_parsers(sub: argparse._SubParsersAction, parser_class: type) -> None:
    behavior = sub.add_parser("behavior", help="list, show, change or reset the robot's behaviors")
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
    preview = actions.add_parser("preview", help="render the robot performing the behavior, as a GIF")
    preview.add_argument("name")
    preview.add_argument("--out", type=Path, required=True, help="the .gif to write")

    gesture = sub.add_parser("gesture", help="teach a behavior's gesture from a recorded demonstration")
    gesture_actions = gesture.add_subparsers(dest="gesture_command", required=True, parser_class=parser_class,
                                             metavar="ACTION")
    learn = gesture_actions.add_parser("learn", help="retarget a recording (.bvh or .json) to Tangy's arms")
    learn.add_argument("file", type=Path)
    learn.add_argument("--behavior", required=True)
    learn.add_argument("--start", type=float, default=0.0, help="use the recording from this second")
    learn.add_argument("--end", type=float, help="... up to this second")
    learn.add_argument("--fps", type=float, help="the recording's real frame rate, if its header is wrong")
    learn.add_argument("--teacher", help="who demonstrated it (counted by 'tangy study objective')")
    for parser in (listing, show, speech, reset, preview, learn):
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
    return BehaviorLibrary(registry.activity(name), args.facility)


def cmd_behavior(args: argparse.Namespace, registry: PluginRegistry) -> int:
    library = _library(args, registry)
    action = args.behavior_command
    if action == "list":
        for name, spec in library.behaviors().items():
            mark = "*" if library.customised(name) else " "
            gesture = f" [{spec.gesture.name}]" if spec.gesture else ""
            print(f"{mark} {name:20} {spec.label}{gesture}")
        print("(* changed by this facility)")
        return 0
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
            "trajectory": None if trajectory is None else trajectory.to_json(),
        }))
        return 0
    print(f"{spec.name}: {spec.label}{' (changed by this facility)' if library.customised(spec.name) else ''}")
    print(f"  says:    {spec.speech or '(nothing)'}")
    if trajectory is not None and spec.gesture is not None:
        print(f"  gesture: {spec.gesture.name}, {len(spec.gesture.keyframes)} key poses, "
              f"{trajectory.duration:.1f} s at no more than 15 deg/s")
    if spec.location:
        print(f"  goes to: {'the player who asked' if spec.location == 'user' else 'the front of the room'}")
    return 0


def cmd_gesture(args: argparse.Namespace, registry: PluginRegistry) -> int:
    from tangy_bt.behaviors.editor import BehaviorEditor

    editor = BehaviorEditor(_library(args, registry))
    editor.select(args.behavior)
    editor.choose(speech=False, gesture=True)
    clip = registry.skeleton_reader(args.file)(args.file, args.fps)
    trajectory = editor.demonstrate(clip, start=args.start, end=args.end, label=f"learned from {args.file.name}")
    saved = editor.save(by=args.teacher)
    assert saved.gesture is not None
    print(f"{args.behavior} learned its gesture from {args.file.name}: {len(saved.gesture.keyframes)} key poses, "
          f"{trajectory.duration:.1f} s on Tangy (within 15 deg/s, joint limits, no self-collision)")
    return 0
