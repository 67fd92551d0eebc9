"""Speech audio is made once per sentence, also when several games say it at the same moment."""

from __future__ import annotations

import threading

import pytest

from tangy_bt.speech_audio import SPEECH_DIR_ENV, Espeak


def test_the_same_sentence_synthesised_at_once_by_several_games_gives_one_whole_file(tmp_path, monkeypatch):
    espeak = Espeak.installed()
    if espeak is None:
        pytest.skip("espeak-ng is not installed")
    monkeypatch.setenv(SPEECH_DIR_ENV, str(tmp_path))
    start, results, errors = threading.Barrier(6), [], []

    def say() -> None:
        start.wait()
        try:
            results.append(espeak.synthesise("The next number is B seven."))
        except Exception as exc:  # collected: the assertion names it
            errors.append(exc)

    threads = [threading.Thread(target=say) for _ in range(6)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(timeout=60)
    assert errors == []
    assert len({path for path, _ in results}) == 1 and results[0][1] > 0.5
    assert [p.name for p in tmp_path.iterdir()] == [results[0][0].name]
