"""``tangy study``: score questionnaires, measure teaching and games, correlate, report."""

from __future__ import annotations

import argparse
import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from tangy_bt.cli.outputs import output_file, writing
from tangy_bt.facility import FACILITY_HELP, Facility
from tangy_bt.registry import PluginRegistry

SD_HELP = "the standard deviation reported: population (divide by n, as the paper's Table 2; default) or sample"


def add_parsers(sub: argparse._SubParsersAction, parser_class: type) -> None:
    study = sub.add_parser("study", help="score questionnaires (NASA-TLX, SUS, Likert), objective measures, report")
    actions = study.add_subparsers(dest="study_command", required=True, parser_class=parser_class, metavar="ACTION")

    def scored(name: str, help_text: str) -> argparse.ArgumentParser:
        parser = actions.add_parser(name, help=help_text)
        parser.add_argument("file", type=Path)
        parser.add_argument("--json", action="store_true")
        parser.add_argument("--sd", choices=("population", "sample"), default="population", help=SD_HELP)
        return parser

    tlx = scored("tlx", "NASA-TLX: participant, <subscale>_rating and <subscale>_tally for the six subscales")
    tlx.add_argument("--scale", type=int, choices=(20, 100), default=20, help="the ratings' scale (default 20)")
    scored("sus", "System Usability Scale: participant, q1 ... q10 (1-5)")
    likert = actions.add_parser("likert", help="a Likert questionnaire: participant and one column per statement")
    likert.add_argument("file", type=Path)
    likert.add_argument("--statements", type=Path, help="a 'column,statement' file with each statement's wording")
    likert.add_argument("--json", action="store_true")
    objective = actions.add_parser("objective", help="per teacher: pairs, behaviors customised, teaching time")
    objective.add_argument("--store", type=Path, help="the demonstrations store (default FACILITY/demonstrations.db)")
    objective.add_argument("--activity", required=True)
    objective.add_argument("--facility", type=Path, help=FACILITY_HELP)
    objective.add_argument("--json", action="store_true")
    objective.add_argument("--out", type=output_file, help="also write a CSV (participant = teacher) to correlate")
    games = actions.add_parser("games", help="per game, from events files of tangy run --events")
    games.add_argument("files", type=Path, nargs="+")
    games.add_argument("--json", action="store_true")
    correlate = actions.add_parser("correlate", help="Pearson and Spearman correlation of two measures")
    correlate.add_argument("first", metavar="X", help="FILE:MEASURE, e.g. tlx.csv:overall (a TLX file's workload)")
    correlate.add_argument("second", metavar="Y", help="FILE:MEASURE, e.g. objective.csv:objective_workload")
    correlate.add_argument("--json", action="store_true")
    report = actions.add_parser("report", help="one Markdown file with every table, and the charts as PNG")
    report.add_argument("--out", type=Path, required=True, help="the folder to write report.md and charts to")
    report.add_argument("--tlx", type=Path)
    report.add_argument("--scale", type=int, choices=(20, 100), default=20)
    report.add_argument("--sus", type=Path)
    report.add_argument("--likert", type=Path)
    report.add_argument("--statements", type=Path)
    report.add_argument("--store", type=Path)
    report.add_argument("--activity")
    report.add_argument("--facility", type=Path, help=FACILITY_HELP)
    report.add_argument("--games", type=Path, nargs="*", default=[])
    report.add_argument("--correlate", nargs=2, action="append", default=[], metavar=("X", "Y"))
    report.add_argument("--sd", choices=("population", "sample"), default="population", help=SD_HELP)
    report.add_argument("--title", default="Study report")


def _print(found: Any, as_json: bool, lines: Sequence[str]) -> int:
    print(json.dumps(found, indent=2) if as_json else "\n".join(lines))
    return 0


def cmd_study(args: argparse.Namespace, registry: PluginRegistry) -> int:
    from tangy_bt.study import likert, measures, sus, tlx
    from tangy_bt.study.correlate import correlate

    command = args.study_command
    if command == "tlx":
        summary = tlx.summary(tlx.read(args.file, scale=args.scale), sd=args.sd)
        lines = [f"{p['participant']:>14}  overall {p['overall']:6.2f}  weights "
                 + " ".join(f"{s[:4]} {p['weights'][s]:.2f}" for s in tlx.SUBSCALES) for p in summary["participants"]]
        lines.append(f"{'mean (sd)':>14}  overall {summary['mean']['overall']:6.2f} ({summary['sd']['overall']:.2f}, "
                     f"{args.sd} standard deviation)")
        return _print(summary, args.json, lines)
    if command == "sus":
        summary = sus.summary(sus.read(args.file), sd=args.sd)
        lines = [f"{p['participant']:>14}  {p['score']:5.1f}  {p['adjective']}, grade {p['grade']}"
                 for p in summary["participants"]]
        lines.append(f"{'mean':>14}  {summary['mean']:5.1f}  {summary['adjective']}, grade {summary['grade']} "
                     f"(median {summary['median']:g}, sd {summary['sd']:.2f} {args.sd})")
        return _print(summary, args.json, lines)
    if command == "likert":
        results = likert.read(args.file, likert.read_statements(args.statements) if args.statements else None)
        lines = [f"median {'-' if r.median is None else f'{r.median:g}':>4}  "
                 + " ".join(f"{a}:{n:<3}" for a, n in r.frequencies.items()) + f" blank:{r.blank:<3} {r.statement}"
                 for r in results]
        return _print([r.to_json() for r in results], args.json, lines)
    if command == "objective":
        found = _teachers(args, registry)
        if args.out:
            with writing(args.out):
                _write_objective_csv(found, args.out)
        lines = [f"{t.teacher:>14}  {t.pairs:4d} pairs, {t.behaviors_customised} behaviors customised "
                 f"(objective workload {t.objective_workload}), {t.sessions} sessions, {t.teaching_minutes:.1f} min"
                 for t in found]
        return _print([{**t.__dict__, "objective_workload": t.objective_workload} for t in found], args.json, lines)
    if command == "games":
        found = [measures.game(path.name, measures.read_events(path)) for path in args.files]
        lines = [f"{g.game}: {g.outcome}, {g.minutes:.1f} min, {g.behaviors} behaviors, "
                 + "".join(f"{n} {kind}, " for kind, n in g.activity_events.items())
                 + f"{g.help_requests} help requests, {g.redraws} redraws, "
                 f"{g.safe_fallbacks} safe fallbacks, {g.interruptions} interruptions" for g in found]
        return _print([g.to_json() for g in found], args.json, lines)
    if command == "correlate":
        c = correlate(args.first, args.second)
        lines = [f"n = {c.n}", f"Pearson r = {c.pearson_r:.3f}, p = {c.pearson_p:.3f}",
                 f"Spearman rho = {c.spearman_rho:.3f}, p = {c.spearman_p:.3f}"]
        return _print(c.to_json(), args.json, lines)
    return _report(args, registry)


def _teachers(args: argparse.Namespace, registry: PluginRegistry) -> list[Any]:
    with Facility(args.facility, registry, store=args.store) as facility:
        return facility.teacher_measures(args.activity)


def _write_objective_csv(found: list[Any], out: Path) -> None:
    from tangy_bt import csv_cells
    from tangy_bt.atomic_files import atomic_writer

    with atomic_writer(out, newline="") as handle:
        writer = csv_cells.writer(handle)
        writer.writerow(["participant", "pairs", "behaviors_customised", "objective_workload", "teaching_minutes"])
        for t in found:
            writer.writerow([t.teacher, t.pairs, t.behaviors_customised, t.objective_workload, t.teaching_minutes])


def _report(args: argparse.Namespace, registry: PluginRegistry) -> int:
    from tangy_bt.errors import TangyError
    from tangy_bt.study import likert, measures, report, sus, tlx
    from tangy_bt.study.correlate import correlate

    data = report.StudyData(sd=args.sd)
    if args.tlx:
        data.tlx = tlx.read(args.tlx, scale=args.scale)
    if args.sus:
        data.sus = sus.read(args.sus)
    if args.likert:
        data.likert = likert.read(args.likert, likert.read_statements(args.statements) if args.statements else None)
    if args.store or args.activity:
        if not args.activity:
            raise TangyError("--store needs --activity: whose demonstrations to measure")
        data.teachers = _teachers(args, registry)
    data.games = [measures.game(path.name, measures.read_events(path)) for path in args.games]
    data.correlations = [correlate(x, y) for x, y in args.correlate]
    if not any((data.tlx, data.sus, data.likert, data.teachers, data.games, data.correlations)):
        raise TangyError("give at least one of --tlx, --sus, --likert, --store, --games, --correlate")
    written = report.write(data, args.out, args.title)
    from tangy_bt.study.charts import MISSING

    drawn = report.charts_available() or not (data.tlx or data.sus or data.likert)
    print(f"Wrote {written}" + (" and its charts" if drawn else f" without charts ({MISSING})"))
    return 0
