from __future__ import annotations

import shutil
import wave

import pytest

from tangy_bt import speech_audio
from tangy_bt.behavior import Command
from tangy_bt.runtime.clock import SimClock
from tangy_bt.runtime.robot import Robot
from tangy_bt.speech_audio import SPEECH_DIR_ENV
from tangy_plugins.behaviors import sim_speech


@pytest.fixture
def speech(tmp_path, monkeypatch):
    monkeypatch.setenv(SPEECH_DIR_ENV, str(tmp_path))
    return sim_speech.SimSpeech(Robot(clock=SimClock(), env=None))


@pytest.mark.skipif(shutil.which("espeak-ng") is None, reason="espeak-ng is not installed")
def test_espeak_writes_the_audio_and_the_behavior_lasts_as_long_as_it(speech, tmp_path):
    short = speech.duration(Command("x", speech="Bingo!"))
    long = speech.duration(Command("x", speech="Why wouldn't the shrimp share his treasure? "
                                                "Because he was a little shellfish"))
    assert 0.3 < short < long < 15
    with wave.open(str(speech.last_audio), "rb") as audio:
        assert audio.getnframes() / audio.getframerate() == pytest.approx(long)
    assert len(list(tmp_path.glob("*.wav"))) == 2
    speech.duration(Command("x", speech="Bingo!"))
    assert len(list(tmp_path.glob("*.wav"))) == 2, "a sentence is synthesised once"


def test_without_espeak_speech_is_timed_text_and_said_once(monkeypatch, capsys):
    monkeypatch.setattr(shutil, "which", lambda name: None)
    monkeypatch.setattr(speech_audio, "_warned", False)
    first = sim_speech.SimSpeech(Robot(clock=SimClock(), env=None))
    second = sim_speech.SimSpeech(Robot(clock=SimClock(), env=None))
    assert capsys.readouterr().err == "", "nothing is said before the robot speaks"
    assert first.duration(Command("x", speech="one two three four")) == pytest.approx(0.3 + 4 / 2.2)
    second.duration(Command("x", speech="five six"))
    assert capsys.readouterr().err.count("espeak-ng is not installed") == 1
    assert first.duration(Command("x", speech="")) == 0.0
