"""Simulated speech: says nothing aloud, takes as long as the words would at a calm pace."""

from __future__ import annotations

from typing import Any

from tangy_bt.behavior import Command
from tangy_bt.hookspecs import hookimpl
from tangy_bt.sim.timed import TimedExecutor

WORDS_PER_SECOND = 2.2  # about 130 words a minute: slow and clear, for older listeners
LEAD_IN_SECONDS = 0.3


def speech_seconds(text: str) -> float:
    words = len(text.split())
    return 0.0 if words == 0 else LEAD_IN_SECONDS + words / WORDS_PER_SECOND


class SimSpeech(TimedExecutor):
    def duration(self, command: Command) -> float:
        return speech_seconds(command.speech)


@hookimpl
def tangy_register_executors(register: Any) -> None:
    register(modality="speech", name="sim", factory=SimSpeech)
