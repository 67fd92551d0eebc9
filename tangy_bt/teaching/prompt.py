"""``tangy teach`` at a terminal: the activity demonstration sub-interface as a prompt.

The GUI will drive :class:`tangy_bt.teaching.session.TeachingSession` the same way; this is its
keyboard-only twin, usable over a terminal on the robot.
"""

from __future__ import annotations

import cmd
import shlex
from typing import IO

from tangy_bt.errors import TangyError
from tangy_bt.learning.inspection import format_distribution
from tangy_bt.teaching.session import NOT_STAGED, TeachingSession


class TeachPrompt(cmd.Cmd):
    intro = ("Teaching Tangy. 'state' shows what the robot sees, 'stage SCENARIO [PLAYER]' sets up a situation, "
             "'do BEHAVIOR' demonstrates, 'taught' lists what it has learned. 'help' for more.")
    prompt = "teach> "

    def __init__(self, session: TeachingSession, stdin: IO[str] | None = None, stdout: IO[str] | None = None) -> None:
        super().__init__(stdin=stdin, stdout=stdout)
        if stdin is not None:
            self.use_rawinput = False
        self.session = session
        session.on_link_news(lambda news: self._say(f"! {news}"))

    def _say(self, text: str) -> None:
        print(text, file=self.stdout)

    def onecmd(self, line: str) -> bool:
        try:
            return super().onecmd(line)
        except TangyError as exc:
            self._say(f"! {exc}")
            return False

    def emptyline(self) -> bool:
        return False

    def default(self, line: str) -> None:
        self._say(f"! unknown command {line.split()[0]!r}; type 'help'")

    def do_state(self, arg: str) -> None:
        """state: the world state as the robot perceives it, and who is playing"""
        self._say("  " + ", ".join(f"{k}={v}" for k, v in self.session.state().items()))
        self._say("  players: " + ", ".join(f"{pid} {name}" for pid, name in self.session.players))

    def do_scenarios(self, arg: str) -> None:
        """scenarios: what can be staged"""
        if self.session.group is None:
            raise TangyError(NOT_STAGED)
        for name, scenario in self.session.scenarios.items():
            usage = f"{name} PLAYER" if scenario.takes_player else name
            self._say(f"  {usage:21} {scenario.description}")

    def do_behaviors(self, arg: str) -> None:
        """behaviors: what the robot can be told to do"""
        self._say("  " + ", ".join(self.session.activity.schema.behaviors))

    def do_stage(self, arg: str) -> None:
        """stage SCENARIO [PLAYER]: set up a situation ('scenarios' lists them, with PLAYER for those
        about one player), e.g. 'stage SCENARIO p1'"""
        words = shlex.split(arg)
        if len(words) not in (1, 2):
            raise TangyError("stage takes a scenario and, for most, a player: e.g. 'stage SCENARIO p1'")
        state = self.session.stage(words[0], words[1] if len(words) == 2 else None)
        self._say("  now: " + ", ".join(f"{k}={v}" for k, v in state.items()))

    def do_do(self, arg: str) -> None:
        """do BEHAVIOR [PLAYER]: the robot carries it out and the demonstration is saved (PLAYER:
        whom a behavior that goes to a player asking for help goes to, e.g. 'do navigate_help p3')"""
        words = arg.split()
        if len(words) not in (1, 2):
            raise TangyError("do takes a behavior and, to choose whom to go to, a player: e.g. 'do BEHAVIOR p1'")
        pair = self.session.command(words[0], words[1] if len(words) == 2 else None)
        self._say(f"  saved #{pair.id}: {pair.behavior} when " + ", ".join(f"{k}={v}" for k, v in pair.state.items()))

    def do_undo(self, arg: str) -> None:
        """undo [ID]: remove this session's last demonstration, or any saved one by its number"""
        pair = self.session.undo(_number(arg) if arg.strip() else None)
        self._say(f"  removed #{pair.id} ({pair.behavior})")

    def do_relabel(self, arg: str) -> None:
        """relabel ID BEHAVIOR: change what a saved demonstration taught"""
        words = arg.split()
        if len(words) != 2:
            raise TangyError("relabel takes a demonstration number and a behavior")
        pair = self.session.relabel(_number(words[0]), words[1])
        self._say(f"  #{pair.id} now teaches {pair.behavior}")

    def do_taught(self, arg: str) -> None:
        """taught: the situations taught so far and what was shown in each"""
        for state, counts in self.session.taught():
            total = sum(counts.values())
            shares = {b: n / total for b, n in counts.items()}
            self._say(f"  [{total:3d}] " + ", ".join(f"{k}={v}" for k, v in state.items()))
            self._say(f"        -> {format_distribution(shares)}")

    def do_resume(self, arg: str) -> None:
        """resume: go on after the robot was paused (a link to the robot that dropped pauses it
        until you resume; the robot was told to stop when the link came back)"""
        result = self.session.resume()
        held = self.session.holding()
        self._say(f"  resume: {result.words()}" + (f"; still holding: {held}" if held else ""))

    def do_quit(self, arg: str) -> bool:
        """quit: end the session (everything is already saved)"""
        return True

    do_EOF = do_quit


def _number(text: str) -> int:
    try:
        return int(text.strip().lstrip("#"))
    except ValueError:
        raise TangyError(f"{text!r} is not a demonstration number") from None
