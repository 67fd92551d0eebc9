"""Speech: synthesised with espeak-ng when it is installed (:mod:`tangy_bt.speech_audio`),
so a behavior lasts exactly as long as its audio; otherwise text with an estimated length,
and one line saying so, once per process, when the robot first speaks.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from tangy_bt.behavior import Command
from tangy_bt.hookspecs import hookimpl
from tangy_bt.sim.timed import TimedExecutor
from tangy_bt.speech_audio import Espeak, spoken_seconds


class SimSpeech(TimedExecutor):
    def __init__(self, robot: Any) -> None:
        super().__init__(robot)
        self.engine = Espeak.installed()
        self.last_audio: Path | None = None

    def duration(self, command: Command) -> float:
        audio, seconds = spoken_seconds(self.engine, command.speech)
        self.last_audio = audio or self.last_audio
        return seconds


@hookimpl
def tangy_register_executors(register: Any) -> None:
    register(modality="speech", name="sim", factory=SimSpeech)
