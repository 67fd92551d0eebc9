"""A drawn tree in a box it fits, with zoom and pan (the Learned page's Fig. 8).

Graphviz gives the SVG its natural size in points — a forest's tree is thousands of pixels
wide, so drawn as is its root lies off-screen and the box looks empty. Here the SVG keeps only
its viewBox and fills the box (the whole tree in view); the buttons zoom, and dragging or the
scroll bars pan.
"""

from __future__ import annotations

import html
import re

from nicegui import ui

TREE_STYLE = """
.tangy-tree-box { height: 34rem; overflow: auto; border: 1px solid #c8ced8; border-radius: 4px; cursor: grab;
                  --tangy-zoom: 1; }
.tangy-tree-box.dragging { cursor: grabbing; user-select: none; }
.tangy-tree-box svg { display: block; width: calc(var(--tangy-zoom) * 100%); height: calc(var(--tangy-zoom) * 100%); }
"""

#: Zoom by a factor, keeping the box's centre where it was; drag to pan (scroll the box).
TREE_SCRIPT = """
<script>
window.tangyZoom = function (id, factor) {
  const box = document.getElementById(id); if (!box) return;
  const old = parseFloat(box.style.getPropertyValue('--tangy-zoom') || '1');
  const zoom = factor === 0 ? 1 : Math.min(12, Math.max(1, old * factor));
  const cx = (box.scrollLeft + box.clientWidth / 2) / box.scrollWidth;
  const cy = (box.scrollTop + box.clientHeight / 2) / box.scrollHeight;
  box.style.setProperty('--tangy-zoom', zoom);
  box.scrollLeft = cx * box.scrollWidth - box.clientWidth / 2;
  box.scrollTop = cy * box.scrollHeight - box.clientHeight / 2;
};
document.addEventListener('pointerdown', (e) => {
  const box = e.target.closest && e.target.closest('.tangy-tree-box'); if (!box) return;
  const start = {x: e.clientX, y: e.clientY, left: box.scrollLeft, top: box.scrollTop};
  box.classList.add('dragging');
  const move = (m) => { box.scrollLeft = start.left - (m.clientX - start.x);
                        box.scrollTop = start.top - (m.clientY - start.y); };
  const up = () => { box.classList.remove('dragging'); document.removeEventListener('pointermove', move);
                     document.removeEventListener('pointerup', up); };
  document.addEventListener('pointermove', move); document.addEventListener('pointerup', up);
});
</script>
"""


def fitted_svg(svg: str) -> str:
    """Graphviz's SVG without its fixed width and height: its viewBox scales it to the box."""
    return re.sub(r'<svg width="[^"]*" height="[^"]*"', "<svg", svg, count=1)


def add_tree_picture_support() -> None:
    """The style and script :func:`tree_picture` needs: once, while the page is built."""
    ui.add_css(TREE_STYLE)
    ui.add_body_html(TREE_SCRIPT)


def tree_picture(svg: str, name: str) -> None:
    """``svg`` in a box of its own with Zoom in, Zoom out and Whole tree buttons."""
    box_id = f"tangy-tree-{abs(hash(name))}"
    with ui.row().classes("items-center gap-2"):
        for text, factor in (("Zoom in", 1.5), ("Zoom out", 1 / 1.5), ("Whole tree", 0)):
            ui.button(text, on_click=lambda f=factor: ui.run_javascript(f"tangyZoom('{box_id}', {f})")) \
                .props("outline")
        ui.label("Drag the picture to move around it.").classes("tangy-muted")
    ui.html(f'<div id="{box_id}" class="tangy-tree-box" role="img" aria-label="{html.escape(name)}">'
            f"{fitted_svg(svg)}</div>", sanitize=False).classes("w-full")
