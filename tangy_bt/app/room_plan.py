"""The room seen from above, as the pages draw it: an SVG any browser shows and a screen reader
reads (its accessible name says where the robot is and who asks for help)."""

from __future__ import annotations

import html
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from tangy_bt.activity import Player


@dataclass
class RoomView:
    seats: list[tuple[str, str, tuple[float, float]]]  # (id, name, position)
    robot: tuple[float, float]
    asking: list[str]
    tablet: str
    #: Where the robot is, in words: "at the front", "at Dorothy's seat", "on its way".
    robot_at: str = "on its way"
    #: The room's tables as (centre, size) and its outline (origin, size), when a room file is used.
    tables: list[tuple[tuple[float, float], tuple[float, float]]] = field(default_factory=list)
    outline: tuple[tuple[float, float], tuple[float, float]] | None = None


def room_view(env: Any, players: Sequence[Player]) -> RoomView | None:
    """The room plan's data, from any environment that says where the robot is (the simulated
    room does; a hardware room without a position gives no plan)."""
    if not hasattr(env, "robot_position"):
        return None
    # the simulated room knows where the robot is; a robot over ROS reports it (None until heard)
    position = env.robot_position() if callable(env.robot_position) else env.robot_position
    if position is None:
        return None
    nobody = lambda _: None  # noqa: E731 - an environment that cannot say whose seat or which place
    beside = env.player_at_robot() if hasattr(env, "player_at_robot") else getattr(env, "player_at", nobody)(position)
    place = env.place_at_robot() if hasattr(env, "place_at_robot") else getattr(env, "place_at", nobody)(position)
    at = f"at {beside.name}'s seat" if beside else "at the front" if place == "front" else "on its way"
    plan = getattr(env, "plan", None)
    tables = [(t.centre, t.size) for t in plan.tables] if plan is not None else []
    return RoomView([(p.id, p.name, p.position) for p in players], tuple(position),
                    sorted(getattr(env, "help_since", {})), getattr(env, "tablet", ""), at, tables,
                    (plan.origin, plan.size) if plan is not None else None)


#: The plan's pixels per metre, and its labels' font size in those pixels.
SCALE, FONT = 60, 14
#: A label's width is estimated, not measured (the server draws no text): a generous average
#: glyph, so that labels whose estimated boxes keep apart keep apart on every screen.
GLYPH = 0.6 * FONT
#: A label's first baseline below its seat's centre (under the seat's circle), and the step to
#: the next line down when that place is taken.
FIRST_BASELINE, LINE = 34, FONT + 6
GAP = 4


def _overlap(a: tuple[float, float, float, float], b: tuple[float, float, float, float]) -> bool:
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def seat_labels(room: RoomView) -> dict[str, tuple[str, float, float]]:
    """Each seat's label (the resident's name, "(help)" when asking) and its centre and baseline in
    the plan's pixels before they are shifted into view: under the seat, or a line lower where it
    would run into a label placed before (neighbours one metre apart: "Margaret (help)" ran into
    "Harold"). Placed row by row, left to right, so the plan reads the same every time."""
    placed: dict[str, tuple[str, float, float]] = {}
    boxes: list[tuple[float, float, float, float]] = []
    for user, name, (x, y) in sorted(room.seats, key=lambda seat: (seat[2][1], seat[2][0])):
        text = f"{name} (help)" if user in room.asking else name
        half = len(text) * GLYPH / 2 + GAP
        centre, base = x * SCALE, y * SCALE + FIRST_BASELINE
        while any(_overlap((centre - half, base - FONT, centre + half, base + GAP), box) for box in boxes):
            base += LINE
        boxes.append((centre - half, base - FONT, centre + half, base + GAP))
        placed[user] = (text, centre, base)
    return placed


def room_svg(room: RoomView) -> str:
    """A plan of the room: its outline and tables when a room file is used, the front, the seats
    (a ring on those asking for help), the robot; wide enough for every label."""
    labels = seat_labels(room)
    xs = [p[0] for _, _, p in room.seats] + [room.robot[0], 0.0]
    ys = [p[1] for _, _, p in room.seats] + [room.robot[1], 0.0]
    x0, x1, y0, y1 = min(xs) - 1.0, max(xs) + 1.0, min(ys) - 0.8, max(ys) + 0.8
    if room.outline is not None:
        (ox, oy), (ow, od) = room.outline
        x0, x1, y0, y1 = ox, ox + ow, oy, oy + od
    for text, centre, base in labels.values():
        half = len(text) * GLYPH / 2 + GAP
        x0, x1 = min(x0, (centre - half) / SCALE), max(x1, (centre + half) / SCALE)
        y1 = max(y1, (base + 2 * GAP) / SCALE)
    width, height = (x1 - x0) * SCALE, (y1 - y0) * SCALE

    def at(x: float, y: float) -> tuple[float, float]:
        return (x - x0) * SCALE, (y - y0) * SCALE

    parts = [f'<svg role="img" style="width:100%;max-width:{width:.0f}px;height:auto" '
             f'viewBox="0 0 {width:.0f} {height:.0f}" '
             f'aria-label="Room plan: {len(room.seats)} seats, the robot is {html.escape(room.robot_at)}; '
             f'asking for help: '
             f'{html.escape(", ".join(n for i, n, _ in room.seats if i in room.asking) or "nobody")}">',
             f'<rect width="{width:.0f}" height="{height:.0f}" fill="#f4f1ea" stroke="#555"/>']
    for (cx, cy), (tw, td) in room.tables:
        tx, ty = at(cx - tw / 2, cy - td / 2)
        parts.append(f'<rect x="{tx:.0f}" y="{ty:.0f}" width="{tw * SCALE:.0f}" height="{td * SCALE:.0f}" '
                     f'fill="#8d6e63" stroke="#4e342e"/>')
    fx, fy = at(0.0, 0.0)
    parts.append(f'<text x="{fx:.0f}" y="{fy - 14:.0f}" font-size="{FONT}" text-anchor="middle" '
                 'fill="#222">front</text>')
    for user, _, (x, y) in room.seats:
        cx, cy = at(x, y)
        asking = user in room.asking
        text, centre, base = labels[user]
        parts.append(f'<circle cx="{cx:.0f}" cy="{cy:.0f}" r="16" fill="{"#ffd54f" if asking else "#90a4ae"}" '
                     f'stroke="{"#b00020" if asking else "#37474f"}" stroke-width="{4 if asking else 1}"/>')
        parts.append(f'<text x="{centre - x0 * SCALE:.0f}" y="{base - y0 * SCALE:.0f}" font-size="{FONT}" '
                     f'text-anchor="middle" fill="#111">{html.escape(text)}</text>')
    rx, ry = at(*room.robot)
    parts.append(f'<rect x="{rx - 14:.0f}" y="{ry - 14:.0f}" width="28" height="28" rx="6" fill="#283593"/>')
    parts.append(f'<text x="{rx:.0f}" y="{ry + 5:.0f}" font-size="13" text-anchor="middle" fill="#fff">T</text>')
    parts.append("</svg>")
    return "".join(parts)
