"""Speech: synthesised with espeak-ng when it is installed (Debian package ``espeak-ng``),
so a behavior lasts exactly as long as its audio; otherwise text with an estimated length,
and one line saying so, once per process, when the robot first speaks.

Audio is written to ``$TANGY_SPEECH_DIR`` (default: a folder in the system's temporary
directory), one WAV file per distinct sentence, so each is synthesised once.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import sys
import tempfile
import wave
from pathlib import Path
from typing import Any

from tangy_bt.behavior import Command
from tangy_bt.hookspecs import hookimpl
from tangy_bt.sim.timed import TimedExecutor

WORDS_PER_SECOND = 2.2  # about 130 words a minute: slow and clear, for older listeners
LEAD_IN_SECONDS = 0.3
ESPEAK_WORDS_PER_MINUTE = 140
SPEECH_DIR_ENV = "TANGY_SPEECH_DIR"

_warned = False


def speech_seconds(text: str) -> float:
    """An estimate for when no synthesiser is available."""
    words = len(text.split())
    return 0.0 if words == 0 else LEAD_IN_SECONDS + words / WORDS_PER_SECOND


def audio_folder() -> Path:
    folder = Path(os.environ.get(SPEECH_DIR_ENV) or Path(tempfile.gettempdir()) / "tangy_bt_speech")
    folder.mkdir(parents=True, exist_ok=True)
    return folder


def wav_seconds(path: Path) -> float:
    with wave.open(str(path), "rb") as audio:
        return audio.getnframes() / float(audio.getframerate())


class Espeak:
    """espeak-ng through its command line; ``synthesise`` returns the WAV and its length."""

    def __init__(self, program: str) -> None:
        self.program = program

    def synthesise(self, text: str) -> tuple[Path, float]:
        digest = hashlib.sha256(f"{ESPEAK_WORDS_PER_MINUTE}:{text}".encode()).hexdigest()[:20]
        path = audio_folder() / f"{digest}.wav"
        if not path.exists():
            partial = path.with_suffix(".part.wav")
            subprocess.run([self.program, "-s", str(ESPEAK_WORDS_PER_MINUTE), "-w", str(partial), text],
                           check=True, capture_output=True, timeout=30)
            partial.replace(path)
        return path, wav_seconds(path)


def _say_once_that_speech_is_text() -> None:
    global _warned
    if not _warned:
        _warned = True
        print("tangy: espeak-ng is not installed: speech is shown as text, with estimated durations",
              file=sys.stderr)


class SimSpeech(TimedExecutor):
    def __init__(self, robot: Any) -> None:
        super().__init__(robot)
        program = shutil.which("espeak-ng")
        self.engine = Espeak(program) if program else None
        self.last_audio: Path | None = None

    def duration(self, command: Command) -> float:
        if not command.speech.strip():
            return 0.0
        if self.engine is None:
            _say_once_that_speech_is_text()
            return speech_seconds(command.speech)
        self.last_audio, seconds = self.engine.synthesise(command.speech)
        return seconds


@hookimpl
def tangy_register_executors(register: Any) -> None:
    register(modality="speech", name="sim", factory=SimSpeech)
