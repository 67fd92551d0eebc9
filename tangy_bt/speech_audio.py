"""Speech as audio, with espeak-ng when it is installed (Debian package ``espeak-ng``).

The simulated speech executor times a behavior by its audio, and the app plays the same audio
in a behavior's preview, so a caregiver hears what the residents will. Audio is written to
``$TANGY_SPEECH_DIR`` (default: a folder in the system's temporary directory), one WAV file per
distinct sentence, so each is synthesised once.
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

from tangy_bt.atomic_files import atomic_path

ESPEAK_WORDS_PER_MINUTE = 140
SPEECH_DIR_ENV = "TANGY_SPEECH_DIR"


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

    @classmethod
    def installed(cls) -> Espeak | None:
        program = shutil.which("espeak-ng")
        return cls(program) if program else None

    def synthesise(self, text: str) -> tuple[Path, float]:
        digest = hashlib.sha256(f"{ESPEAK_WORDS_PER_MINUTE}:{text}".encode()).hexdigest()[:20]
        path = audio_folder() / f"{digest}.wav"
        if not path.exists():
            with atomic_path(path) as partial:  # games in other processes may be saying the same words
                subprocess.run([self.program, "-s", str(ESPEAK_WORDS_PER_MINUTE), "-w", str(partial), text],
                               check=True, capture_output=True, timeout=30)
        return path, wav_seconds(path)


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
