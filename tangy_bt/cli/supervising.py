"""``tangy run --supervise NAME``: supervising a game at the terminal's prompt.

The game runs on the wall clock; a thread of this module watches the supervisor and, when a
draw waits, prints it with why the robot asks and reads one line: Enter lets it go, ``s``
skips it, a behavior's name (or its number from the list) starts that one instead. Nothing
typed before the countdown ends: it goes by itself (an untaught situation: the safe behavior).
Draws the robot is sure of print one line and run at once. The game's tally is printed at the
end: "asked 31 times, 24 let go, 5 skipped, 2 replaced".
"""

from __future__ import annotations

import argparse
import os
import select
import sys
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import IO, Any

from tangy_bt.activity import Activity
from tangy_bt.errors import TangyError
from tangy_bt.events import Event, TranscriptSink
from tangy_bt.learning.decision import DecisionSource
from tangy_bt.runtime.autonomy import UNSURE_RULE, Autonomy
from tangy_bt.runtime.supervision import Notice, Proposal, Supervisor

#: How often the prompt looks for a new proposal or a typed line.
POLL_SECONDS = 0.1


def add_arguments(run: argparse.ArgumentParser) -> None:
    run.add_argument("--supervise", metavar="NAME",
                     help="supervise the game at this prompt as NAME: each draw waits for you to let it go, "
                          "skip it or pick another, and the robot learns from every answer (wall clock)")
    run.add_argument("--autonomy", type=_autonomy, default=Autonomy.ASK_ALL, metavar="MODE",
                     help="with --supervise: ask-all (every draw, default), ask-when-unsure, or dont-ask. "
                          + UNSURE_RULE.replace("%", "%%"))
    run.add_argument("--store", type=Path,
                     help="with --supervise: the demonstrations store (.db) that keeps your picks and verdicts and "
                          "the earlier games' verdicts (default: the facility's store)")


def _autonomy(word: str) -> Autonomy:
    try:
        return Autonomy.named(word)
    except TangyError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def check_arguments(args: argparse.Namespace) -> None:
    if args.supervise is None and (args.store is not None or args.autonomy is not Autonomy.ASK_ALL):
        raise TangyError("--autonomy and --store are for a supervised game: add --supervise NAME")
    if args.supervise is not None and not args.supervise.strip():
        raise TangyError("--supervise needs the caregiver's name: every pick is saved with it")
    if args.supervise is not None and args.environment != "sim":
        raise TangyError(f"--supervise answers at this prompt, which the {args.environment} robot's console already "
                         f"reads: supervise a robot's game from the app (tangy app)")
    if args.store is not None and args.store.suffix != ".db":
        raise TangyError(f"a demonstrations store is a .db file, not {args.store.name}")


class Prompt:
    """The terminal side of a :class:`Supervisor`: prints proposals and notices, reads answers."""

    def __init__(self, activity: Activity, supervisor: Supervisor, *, stdin: IO[str] = sys.stdin,
                 out: IO[str] = sys.stdout, running: Callable[[], bool]) -> None:
        self.activity, self.supervisor = activity, supervisor
        self.stdin, self.out, self.running = stdin, out, running
        self.behaviors = [b.name for b in activity.behaviors()]
        self.labels = behavior_labels(activity)
        self._typed: list[str] = []
        self._partial, self._ended = "", False
        self._thread = threading.Thread(target=self._watch, name="tangy-prompt", daemon=True)

    def start(self) -> None:
        self._thread.start()

    def join(self) -> None:
        self._thread.join(2 * POLL_SECONDS)

    def _say(self, line: str) -> None:
        self.out.write(line + "\n")  # one write: the transcript prints from the game's thread meanwhile
        self.out.flush()

    def _watch(self) -> None:
        shown: Proposal | None = None
        noticed: Notice | None = None
        answered = False
        while self.running():
            notice = self.supervisor.notice
            if notice is not None and notice is not noticed:
                noticed = notice
                self._say(f"  Tangy goes ahead with {self.labels.get(notice.behavior, notice.behavior)} ({notice.why})")
            proposal = self.supervisor.proposal
            if proposal is not None and proposal is not shown:
                shown, answered = proposal, False
                self._show(proposal)
            if proposal is None or answered:  # typed-ahead lines wait for the next proposal
                time.sleep(POLL_SECONDS)
                continue
            line = self._line()
            if line is not None:
                answered = self._answer(line.strip())

    def _show(self, proposal: Proposal) -> None:
        label = self.labels.get(proposal.behavior, proposal.behavior)
        seconds = max(0.0, proposal.deadline - self.supervisor.clock.now())
        if proposal.untaught:
            self._say(f"? Nobody has taught Tangy this situation: {self.activity.schema.sentence(proposal.state)}.")
            self._say("  Choose: " + ", ".join(f"{n}) {self.labels[b]}" for n, b in enumerate(self.behaviors, 1)))
            self._say(f"  Type a number or a name; nothing in {seconds:.0f} s and Tangy does the safe thing: {label}.")
            return
        self._say(f"? Tangy proposes: {label} ({proposal.why}). Enter lets it go, s skips it, or type a "
                  f"behavior's name or number ({seconds:.0f} s)")

    def _line(self) -> str | None:
        """The next typed line, waiting at most a poll. Read from the descriptor itself: a text
        file's buffer would hold lines that ``select`` no longer sees."""
        if not self._typed and not self._ended:
            ready, _, _ = select.select([self.stdin], [], [], POLL_SECONDS)
            if ready:
                chunk = os.read(self.stdin.fileno(), 4096)
                self._ended = not chunk  # end of input: the countdowns decide from now on
                self._partial += chunk.decode(errors="replace")
                *lines, self._partial = self._partial.split("\n")
                self._typed.extend(lines)
        elif self._ended:
            time.sleep(POLL_SECONDS)
        return self._typed.pop(0) if self._typed else None

    def _answer(self, text: str) -> bool:
        """Answer the waiting proposal with a typed line; False: the line did not answer it."""
        if not text:
            return self.supervisor.let_go()
        if text.lower() == "s":
            if self.supervisor.skip():
                return True
            self._say("  Nothing else to draw here: let it go or pick a behavior.")
            return False
        behavior = self._behavior(text)
        if behavior is None:
            self._say(f"  {text!r} is not one of this game's behaviors; 'tangy schema "
                      f"{self.activity.name}' lists them.")
            return False
        if not self.supervisor.pick(behavior):
            return False
        self._say(f"  Saved as your demonstration: {self.labels[behavior]}")
        return True

    def _behavior(self, text: str) -> str | None:
        if text.isdigit() and 1 <= int(text) <= len(self.behaviors):
            return self.behaviors[int(text) - 1]
        named = {b.lower(): b for b in self.behaviors} | {v.lower(): k for k, v in self.labels.items()}
        return named.get(text.lower())


def behavior_labels(activity: Activity) -> dict[str, str]:
    """Behaviors by the names caregivers see, for the transcript's lines."""
    return {b.name: b.label for b in activity.behaviors()}


class UnsupervisedTranscript(TranscriptSink):
    """The transcript of a game nobody supervises at this prompt. Where the robot falls back in
    a situation nobody taught, one line says so: the app asks the caregiver at its page there,
    but here nobody was asked to answer, so the fallback must not pass unnoticed."""

    def __init__(self, stream: IO[str], activity: Activity) -> None:
        super().__init__(stream, formatter=activity.format_event, labels=behavior_labels(activity))
        self.activity = activity

    def __call__(self, event: Event) -> None:
        super().__call__(event)
        if event["type"] == "behavior" and event.get("source") == DecisionSource.SAFE_FALLBACK.value:
            situation = self.activity.schema.sentence(event["state"])
            safe = self.labels.get(event["name"], event["name"])
            self.say(event["t"], f"Nobody has taught Tangy this situation ({situation}) and nobody supervises this "
                                 f"game to ask: it does the safe thing, {safe} (--supervise NAME asks you)")


def transcript(args: argparse.Namespace, activity: Activity) -> TranscriptSink:
    """The game's transcript at this prompt (the supervised one's prompt asks instead)."""
    if args.supervise is not None:
        return TranscriptSink(sys.stdout, formatter=activity.format_event, labels=behavior_labels(activity))
    return UnsupervisedTranscript(sys.stdout, activity)


def supervised_game(args: argparse.Namespace, facility: Any, activity: Activity, policy: Any, stack: Any,
                    game: str) -> Any:
    """The game's :class:`SupervisedGame` for ``--supervise`` (None without it), its verdicts
    kept as ``game``'s (the session's id) in the facility's store (``--store``'s, if given);
    the store and the refit process end with ``stack``."""
    from tangy_bt.learning.online import basis_of, refit_pool
    from tangy_bt.runtime.supervised import SupervisedGame

    if args.supervise is None:
        return None
    store = facility.store  # --store's, else the facility's
    stack.callback(facility.close)
    pool = stack.enter_context(refit_pool())  # refits off the game's thread and off its GIL
    return SupervisedGame(activity, args.supervise.strip(), autonomy=args.autonomy, store=store,
                          basis=basis_of(args.policy, policy), game=game, submit=pool.submit)
