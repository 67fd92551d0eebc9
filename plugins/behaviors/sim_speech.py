"""Speech: synthesised with espeak-ng when it is installed (:mod:`tangy_bt.speech_audio`),
so a behavior lasts exactly as long as its audio; otherwise text with an estimated length,
and one line saying so, once per process, when the robot first speaks.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

from tangy_bt.behavior import Command
from tangy_bt.hookspecs import hookimpl
from tangy_bt.sim.timed import TimedExecutor
from tangy_bt.speech_audio import Espeak

WORDS_PER_SECOND = 2.2  # about 130 words a minute: slow and clear, for older listeners
LEAD_IN_SECONDS = 0.3

_warned = False


def speech_seconds(text: str) -> float:
    """An estimate for when no synthesiser is available."""
    words = len(text.split())
    return 0.0 if words == 0 else LEAD_IN_SECONDS + words / WORDS_PER_SECOND


def _say_once_that_speech_is_text() -> None:
    global _warned
    if not _warned:
        _warned = True
        print("tangy: espeak-ng is not installed: speech is shown as text, with estimated durations",
              file=sys.stderr)


def spoken_seconds(engine: Espeak | None, text: str) -> tuple[Path | None, float]:
    """How long saying ``text`` takes (and its audio): espeak-ng's synthesis, else an estimate."""
    if not text.strip():
        return None, 0.0
    if engine is None:
        _say_once_that_speech_is_text()
        return None, speech_seconds(text)
    return engine.synthesise(text)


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
