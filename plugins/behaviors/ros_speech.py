"""Speech on a ROS robot (``speech=ros``): a text-to-speech action goal, or the text on a say
topic. With a done topic the behavior lasts until the robot says it has finished; without one,
as long as espeak-ng takes to say the text (or the words-per-second estimate)."""

from __future__ import annotations

from typing import Any

from tangy_bt.behavior import Command
from tangy_bt.hookspecs import hookimpl
from tangy_bt.ros import environment
from tangy_bt.ros.executor import ActionExecutor
from tangy_bt.ros.latest import Latest
from tangy_bt.speech_audio import Espeak, spoken_seconds


class RosSpeech(ActionExecutor):
    modality = "speech"
    feedback = False

    def __init__(self, robot: Any) -> None:
        setup = environment.of(robot).profile.speech
        super().__init__(robot, setup.say if setup is not None else None)
        self.setup = setup
        self.engine = Espeak.installed()
        self.done = Latest(self.env.link, setup.done) if setup.done is not None else None
        self._said: tuple[int, float] | None = None  # topic mode: (done messages heard before, until when)
        self._failure: str | None = None
        self._entry: Any = None

    def start(self, command: Command) -> None:
        self.cancel()
        _, seconds = spoken_seconds(self.engine, command.speech)
        if seconds <= 0:
            return
        say = self.setup.say
        if say.kind == "action":
            self.goals.send(self.setup.goal_for(command.speech), expected=seconds)
            return
        heard = self.done.heard if self.done is not None else 0
        if not self.env.link.publish(say.name, say.type, {"data": command.speech}):
            self._failure = f"{say.name}: the link to the robot is down"
            return
        until = self.robot.clock.now() + seconds + (self.profile.timeouts["speech"] if self.done else 0.0)
        self._said = (heard, until)
        self._entry = self.robot.clock.call_at(until, lambda: None)

    def busy(self) -> bool:
        if self._said is None:
            return super().busy()
        heard, until = self._said
        if self.done is not None:
            self.done.get()
            if self.done.heard > heard:
                self._said = None
                return False
        if self.robot.clock.now() < until:
            return True
        self._said = None
        if self.done is not None:
            self._failure = f"{self.done.endpoint.name}: the robot did not say it had finished speaking"
        return False

    def failure(self) -> str | None:
        return self._failure or super().failure()

    def cancel(self) -> None:
        self.robot.clock.cancel(self._entry)
        self._said, self._failure = None, None
        super().cancel()


@hookimpl
def tangy_register_executors(register: Any) -> None:
    register(modality="speech", name="ros", factory=RosSpeech)
