"""One Markdown file with the study's tables, and a bar chart per questionnaire as PNG: what
a researcher pastes into a paper."""

from __future__ import annotations

import html
import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

from tangy_bt.atomic_files import write_text_atomic
from tangy_bt.study import charts, likert, measures, sus, tlx
from tangy_bt.study.correlate import Correlation


@dataclass
class StudyData:
    tlx: list[tlx.TlxScore] = field(default_factory=list)
    sus: list[sus.SusScore] = field(default_factory=list)
    likert: list[likert.StatementResult] = field(default_factory=list)
    teachers: list[measures.TeacherMeasures] = field(default_factory=list)
    games: list[measures.GameMeasures] = field(default_factory=list)
    correlations: list[Correlation] = field(default_factory=list)
    sd: str = "population"


#: Characters that would make a participant's id or a statement into Markdown markup (a link,
#: emphasis, a new table cell); HTML is escaped separately, so a name is never a tag.
_MARKUP = re.compile(r"([\\`*_\[\]|])")


def markdown_text(value: object) -> str:
    """User-provided text (participant ids, teachers, statements, file names) as it reads, on one
    line: never HTML, a link or an extra table column in the rendered report."""
    return _MARKUP.sub(r"\\\1", html.escape(" ".join(str(value).split())))


def _table(header: Sequence[str], rows: Sequence[Sequence[object]]) -> list[str]:
    return ["| " + " | ".join(map(markdown_text, header)) + " |", "|" + "---|" * len(header),
            *("| " + " | ".join(map(markdown_text, row)) + " |" for row in rows), ""]


def tlx_section(scores: list[tlx.TlxScore], sd: str) -> list[str]:
    summary = tlx.summary(scores, sd=sd)
    header = ["Workload factor", *(s.participant for s in scores),
              "Mean", "SD"]
    rows = [[name.capitalize(), *(f"{s.weights[name]:.2f} / {s.ratings[name]:g}" for s in scores),
             f"{summary['mean'][name]:.1f}", f"{summary['sd'][name]:.2f}"] for name in tlx.SUBSCALES]
    rows.append(["Overall workload", *(f"{s.overall:.2f}" for s in scores), f"{summary['mean']['overall']:.1f}",
                 f"{summary['sd']['overall']:.2f}"])
    return ["## NASA-TLX", "", f"Each cell: weight / rating. Standard deviations are {sd} (divide by "
            f"{'n' if sd == 'population' else 'n − 1'}).", "", *_table(header, rows), "![NASA-TLX](tlx.png)", ""]


def sus_section(scores: list[sus.SusScore], sd: str) -> list[str]:
    summary = sus.summary(scores, sd=sd)
    rows = [[s.participant, f"{s.score:.1f}", sus.adjective(s.score), sus.grade(s.score)] for s in scores]
    return ["## System Usability Scale", "",
            f"Mean {summary['mean']:.1f} ({summary['adjective']}, grade {summary['grade']}), median "
            f"{summary['median']:.1f}, SD {summary['sd']:.2f} ({sd}), range {summary['min']:g}–{summary['max']:g}.",
            "", *_table(["Participant", "SUS", "Adjective", "Grade"], rows), "![SUS](sus.png)", ""]


def likert_section(results: list[likert.StatementResult]) -> list[str]:
    points = range(1, likert.POINTS + 1)
    rows = [[r.statement, "–" if r.median is None else f"{r.median:g}", *(r.frequencies[a] for a in points), r.blank]
            for r in results]
    return ["## Questionnaire", "", *_table(["Statement", "Median", *map(str, points), "No answer"], rows),
            "![Questionnaire](likert.png)", ""]


def teachers_section(found: list[measures.TeacherMeasures]) -> list[str]:
    rows = [[t.teacher, t.pairs, t.behaviors_customised, t.objective_workload, t.sessions, f"{t.teaching_minutes:.1f}",
             "–" if t.pairs_per_minute is None else f"{t.pairs_per_minute:.1f}", t.supervised_picks] for t in found]
    return ["## Objective workload (from the demonstrations store)", "",
            *_table(["Teacher", "Pairs", "Behaviors customised", "Objective workload", "Sessions", "Minutes",
                     "Pairs/min", "Picks while supervising"], rows)]


def games_section(found: list[measures.GameMeasures]) -> list[str]:
    rows = []
    for g in found:
        wait = g.to_json()["help_wait_median_seconds"]
        rows.append([g.game, g.outcome, f"{g.minutes:.1f}", g.behaviors, _events(g.activity_events),
                     g.help_requests, "–" if wait is None else f"{wait:.1f}", g.redraws, g.safe_fallbacks,
                     g.interruptions])
    return ["## Games (from events files)", "",
            *_table(["Game", "Outcome", "Minutes", "Behaviors", "Activity events", "Help requests",
                     "Median wait for help (s)", "Redraws", "Safe fallbacks", "Interruptions"], rows)]


def _events(counts: dict[str, int]) -> str:
    return ", ".join(f"{kind} ×{n}" for kind, n in sorted(counts.items(), key=lambda kv: -kv[1])) or "–"


def correlations_section(found: list[Correlation]) -> list[str]:
    rows = [[c.x, c.y, c.n, f"{c.pearson_r:.3f}", f"{c.pearson_p:.3f}", f"{c.spearman_rho:.3f}",
             f"{c.spearman_p:.3f}"] for c in found]
    return ["## Correlations", "", *_table(["Measure", "against", "n", "Pearson r", "p", "Spearman ρ", "p"], rows)]


def charts_available() -> bool:
    import importlib.util

    return importlib.util.find_spec("matplotlib") is not None


def write(data: StudyData, out: Path, title: str = "Study report") -> Path:
    """Write ``out/report.md`` and, with matplotlib installed, the charts beside it; returns
    the Markdown file. Without matplotlib the tables are all there and the charts left out."""
    drawing = charts_available()
    lines = [f"# {markdown_text(title)}", ""]
    sections = [(data.tlx, lambda: tlx_section(data.tlx, data.sd), charts.tlx_chart, "tlx.png"),
                (data.sus, lambda: sus_section(data.sus, data.sd), charts.sus_chart, "sus.png"),
                (data.likert, lambda: likert_section(data.likert), charts.likert_chart, "likert.png")]
    for rows, section, chart, name in sections:
        if not rows:
            continue
        text = section()
        if drawing:
            chart(rows, out / name)
        else:
            text = [line for line in text if not line.startswith("![")]
        lines += text
    if data.teachers:
        lines += teachers_section(data.teachers)
    if data.games:
        lines += games_section(data.games)
    if data.correlations:
        lines += correlations_section(data.correlations)
    report = out / "report.md"
    write_text_atomic(report, "\n".join(lines))
    return report
