"""Bar charts for the report, drawn with matplotlib (the ``study`` extra) off screen."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from tangy_bt.atomic_files import atomic_writer
from tangy_bt.errors import TangyError
from tangy_bt.study import likert, sus, tlx

MISSING = "the report's charts need matplotlib: pip install 'tangy_bt[study]'"


def _pyplot():  # noqa: ANN202 - matplotlib's module
    try:
        import matplotlib
    except ImportError:
        raise TangyError(MISSING) from None
    matplotlib.use("Agg")  # no screen
    import matplotlib.pyplot as plt

    return plt


def tlx_chart(scores: Sequence[tlx.TlxScore], out: Path) -> Path:
    """Each participant's rating per subscale (the paper's Fig. 6), overall workload in the legend."""
    plt = _pyplot()
    figure, axes = plt.subplots(figsize=(8, 4.5), dpi=150)
    width = 0.8 / len(scores)
    for i, s in enumerate(scores):
        positions = [k + (i - (len(scores) - 1) / 2) * width for k in range(len(tlx.SUBSCALES))]
        axes.bar(positions, [s.ratings[name] for name in tlx.SUBSCALES], width,
                 label=f"{s.participant} (overall {s.overall:.1f})")
    axes.set_xticks(range(len(tlx.SUBSCALES)), [name.capitalize() for name in tlx.SUBSCALES])
    return _finish(plt, figure, axes, out, "Rating", "NASA-TLX ratings per participant")


def sus_chart(scores: Sequence[sus.SusScore], out: Path) -> Path:
    plt = _pyplot()
    figure, axes = plt.subplots(figsize=(7, 4), dpi=150)
    axes.bar([s.participant for s in scores], [s.score for s in scores], color="#1f4e8c")
    axes.axhline(68, color="#888", linestyle="--", linewidth=1, label="68: the usual average")
    axes.set_ylim(0, 100)
    return _finish(plt, figure, axes, out, "SUS score", "System Usability Scale per participant")


def likert_chart(results: Sequence[likert.StatementResult], out: Path) -> Path:
    """One stacked bar per statement: how many gave each answer (Table 4 as a picture)."""
    plt = _pyplot()
    figure, axes = plt.subplots(figsize=(9, 0.5 * len(results) + 1.5), dpi=150)
    colours = ["#b2182b", "#ef8a62", "#cccccc", "#67a9cf", "#2166ac"]
    labels = [r.statement if len(r.statement) <= 60 else r.statement[:57] + "..." for r in results]
    left = [0] * len(results)
    for answer in range(1, likert.POINTS + 1):
        counts = [r.frequencies.get(answer, 0) for r in results]
        axes.barh(labels, counts, left=left, color=colours[(answer - 1) % len(colours)], label=str(answer))
        left = [a + b for a, b in zip(left, counts)]
    axes.invert_yaxis()
    axes.set_xlabel("Residents")
    axes.legend(title="Answer", ncols=likert.POINTS, fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.12))
    axes.xaxis.get_major_locator().set_params(integer=True)
    axes.tick_params(axis="y", labelsize=7)
    return _save(plt, figure, out)


def _finish(plt, figure, axes, out: Path, ylabel: str, title: str) -> Path:  # noqa: ANN001 - matplotlib's
    axes.set_ylabel(ylabel)
    axes.set_title(title)
    axes.legend(fontsize=7)
    return _save(plt, figure, out)


def _save(plt, figure, out: Path) -> Path:  # noqa: ANN001 - matplotlib's module and figure
    figure.tight_layout()
    with atomic_writer(out, "wb") as handle:
        figure.savefig(handle, format=out.suffix.lstrip(".") or "png")
    plt.close(figure)
    return out
