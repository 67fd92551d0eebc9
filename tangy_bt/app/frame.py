"""The frame every page of the app is drawn in: the style, the header with the pages (built
from one table, :data:`PAGES`, and the activities' own pages), and the emergency stop, on
every page, also on its key and through its own endpoint.

Each page is a module of its own that registers its route (``register``), the way NiceGUI's
modularization example lays an app out; :mod:`tangy_bt.app.server` registers them all.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from nicegui import ui

from tangy_bt.app.state import AppState, stop_message


@dataclass(frozen=True)
class Page:
    """A page of the app: its name in the header, its address, and its browser tab's title."""

    title: str
    path: str
    tab: str

    def register(self, build: Callable[[], None]) -> None:
        """Serve ``build`` at this page's address, inside the frame it draws for itself."""
        ui.page(self.path, title=self.tab)(build)


FACILITATE = Page("Facilitate", "/", "Tangy: facilitate")
TEACH = Page("Teach", "/teach", "Tangy: teach")
BEHAVIORS = Page("Behaviors", "/behaviors", "Tangy: behaviors")
LEARNED = Page("Learned", "/learned", "Tangy: what was learned")
HISTORY = Page("History", "/history", "Tangy: history")
STUDY = Page("Study", "/study", "Tangy: study")
#: The app's own pages in the header's order; the activities' pages go before Study.
PAGES = (FACILITATE, TEACH, BEHAVIORS, LEARNED, HISTORY, STUDY)


def navigation(state: AppState) -> list[Page]:
    """The header's pages: the app's, with each activity plugin's pages before Study."""
    plugins = [Page(p.title, p.path, f"Tangy: {p.title}") for p in state.app_pages()]
    return [*PAGES[:-1], *plugins, STUDY]


#: How often a page redraws from the shared state (the state is read, never copied).
REFRESH_SECONDS = 0.2
STYLE = """
body { font-size: 18px; }
.tangy-title { font-size: 1.6rem; font-weight: 700; }
.q-btn { min-height: 48px; min-width: 48px; font-size: 1rem; text-transform: none; }
.tangy-estop { font-size: 1.25rem !important; font-weight: 800; min-height: 64px; padding: 0 28px;
               border: 3px solid #fff; }
.tangy-card { width: 100%; }
.tangy-muted { color: #3b3b3b; }
.tangy-bar-label { min-width: 13rem; }
.tangy-panel { flex: 1 1 22rem; min-width: 20rem; }
.tangy-field { width: 100%; max-width: 24rem; }
.nicegui-log, .nicegui-log * { white-space: pre-wrap !important; word-break: break-word; }
.tangy-unconfirmed { color: #b00020 !important; font-weight: 800; }
.q-stepper__tab { color: #616161; }  /* a step's title: 6.2:1 (Quasar's grey is 2.7:1) */
.q-stepper__tab--active, .q-stepper__tab--done { color: var(--q-primary); }
.q-stepper__tab--error { color: var(--q-negative); }
.tangy-stopped { background: #8e0000; color: #fff; border: 4px solid #000; }
#tangy-stop-answer { padding: 6px 16px; font-size: 1.1rem; font-weight: 700; background: #fff; color: #1b5e20;
                     border: 2px solid currentColor; border-radius: 6px; }
.tangy-stop-slot:has(#tangy-stop-answer:empty) { display: none; }
#tangy-stop-answer.unconfirmed { color: #b00020; }
"""

#: The emergency stop's key (the button says it). Not Esc: that is how people close a drop-down
#: or a dialog, and a menu closed mid-game must not stop the robot. F2 is a single key next to
#: Esc that no menu, dialog or the browser uses (F1 opens the browser's help, F5 reloads).
STOP_KEY = "F2"
#: The emergency stop button's name: what it does and its key.
STOP_BUTTON = f"Emergency stop ({STOP_KEY})"
#: How often each page tells the stop endpoint it is there (the dead man's switch listens).
HEARTBEAT_MS = 1000

#: The emergency stop's own path (``tangy_bt.app.stop_server``): the button and the key call it
#: directly, besides the websocket, and each page sends its heartbeat there. The answer is shown
#: in the header, on a line of its own (laid over the header it hid its links on a tablet): green
#: when Tangy confirmed the stop, red while it has not (the robot retries).
STOP_SCRIPT = """
(() => {
  const base = `${location.protocol}//${location.hostname}:__PORT__`;
  const call = (path) => fetch(base + path, {method: 'POST', credentials: 'include', keepalive: true,
                                             cache: 'no-store'});
  const show = (answer) => {
    const el = document.getElementById('tangy-stop-answer');  // in the header, once the page is drawn
    if (!el) { setTimeout(() => show(answer), 100); return; }
    el.textContent = answer && answer.stopped ? answer.message : '';
    el.classList.toggle('unconfirmed', !!(answer && answer.stopped && !answer.confirmed));
  };
  let tries = 0;
  window.tangyStop = () => {
    window.tangyStoppedAt = Date.now();
    call('/stop').then(r => r.json()).then(a => { tries = 0; show(a); }).catch(() => {
      navigator.sendBeacon(base + '/stop');
      show({stopped: true, confirmed: false, message: 'Emergency stop sent, no answer yet: not confirmed, retrying'});
      if (++tries < 20) setTimeout(window.tangyStop, 500);
    });
  };
  document.addEventListener('click', e => { if (e.target.closest('.tangy-estop')) window.tangyStop(); }, true);
  document.addEventListener('keydown', e => { if (e.key === '__KEY__' && !e.repeat) window.tangyStop(); }, true);
  const beat = () => call('/contact').then(r => r.json()).then(a => show(a.stop)).catch(() => {});
  window.tangyBeat = beat;
  beat();
  setInterval(beat, __BEAT__);
})();
"""


#: Scroll to an element once it is shown (for up to 3 s): the page's refresh shows the live
#: view a moment after Start, and a hidden element does not scroll, which left a long form's
#: scroll position in the middle of the game. Below the header: the header sets the page's
#: scroll padding to its height.
SCROLL_WHEN_SHOWN = """
(function go(tries) {
  const el = document.getElementById('c__ID__');
  if (el && el.offsetParent !== null) el.scrollIntoView({block: 'start'});
  else if (tries > 0) setTimeout(() => go(tries - 1), 50);
})(60)
"""


def scroll_to(element: ui.element) -> None:
    """Bring ``element`` to the top of the window, below the header (once it is shown)."""
    ui.run_javascript(SCROLL_WHEN_SHOWN.replace("__ID__", str(element.id)))


#: Quasar's uploader button is an icon: give it the uploader's title as its accessible name.
LABEL_UPLOADERS = """
new MutationObserver(() => document.querySelectorAll('.q-uploader').forEach(u => {
  const title = u.querySelector('.q-uploader__title'), button = u.querySelector('.q-uploader__header .q-btn');
  if (title && button && !button.getAttribute('aria-label')) button.setAttribute('aria-label', title.textContent);
})).observe(document.documentElement, {childList: true, subtree: true});
"""


#: Where the stop's answer goes: in the header's flow, so the header grows around it (the page's
#: scroll padding with it) and it covers nothing. Drawn once; the stop script fills it in.
STOP_ANSWER = '<div id="tangy-stop-answer" role="status" aria-live="assertive"></div>'


def header(state: AppState, current: str) -> ui.header:
    """Title, the pages (the plugins' too), and the emergency stop: on every page, large, also on
    its key; sent both over the websocket and to the stop's own endpoint. Returned so a page can
    keep what must stay in sight whatever the scroll (the Facilitate page's stop banner) in it."""
    ui.add_css(STYLE)
    ui.add_head_html(f"<script>{LABEL_UPLOADERS}</script>")
    script = (STOP_SCRIPT.replace("__PORT__", str(state.settings.stop_port)).replace("__KEY__", STOP_KEY)
              .replace("__BEAT__", str(HEARTBEAT_MS)))
    ui.add_body_html(f"<script>{script}</script>")
    # white text on each: primary 8.3:1 (NiceGUI's default blue is 3:1, below WCAG AA), positive 7.9:1 (the
    # default green, #21BA45, is 2.6:1: the "Saved" notice); negative stays Quasar's #C10015 (6.4:1)
    ui.colors(primary="#1f4e8c", positive="#1b5e20")

    def stop() -> None:
        result = state.emergency_stop()
        if result is None:  # a stop's answer is shown at the top (STOP_SCRIPT), one message, gone on release
            ui.notify(stop_message(result), type="warning", actions=[{"label": "OK", "color": "dark"}])

    with ui.header().classes("items-center justify-between bg-indigo-10 q-px-md") as top:
        with ui.row().classes("items-center gap-x-2 gap-y-0"):
            ui.label("Tangy").classes("tangy-title q-pr-sm")
            for page in navigation(state):
                link = ui.link(page.title, page.path).classes("text-white text-lg q-px-sm")
                if page.title == current:
                    link.props('aria-current="page"').classes("underline")
        ui.button(STOP_BUTTON, on_click=stop).classes("tangy-estop").props(
            "unelevated color=red-10 text-color=white")
        ui.html(STOP_ANSWER, sanitize=False).classes("tangy-stop-slot w-full")
    ui.keyboard(on_key=lambda e: stop() if e.key == STOP_KEY and e.action.keydown else None, ignore=[])
    return top
