"""The app's heavy jobs: results and progress reach the page, errors become its one line."""

from __future__ import annotations

import asyncio
from concurrent.futures import ThreadPoolExecutor

import pytest

from tangy_bt.app import workers as workers_module
from tangy_bt.app.workers import JobFailed, Progress, Workers, reports_errors
from tangy_bt.errors import PolicyError
from tangy_bt.learning import policy_file
from tangy_bt.learning.policy import ActivityPolicy
from tangy_bt.registry import load_plugins


def run(coroutine):
    """On a loop of its own, in a thread: the browser tests' Playwright owns this thread's loop."""
    with ThreadPoolExecutor(1) as thread:
        return thread.submit(asyncio.run, coroutine).result()


@pytest.fixture(scope="module")
def workers():
    started = Workers(processes=1)
    yield started
    started.stop()


@pytest.fixture(scope="module")
def bingo():
    return load_plugins().activity("bingo")


def test_a_job_in_a_process_returns_its_result_and_reports_its_progress(workers, bingo):
    progress = Progress()
    policy = run(workers.in_process(ActivityPolicy(bingo.schema, n_estimators=20).fit,
                                            bingo.default_demonstrations(), progress=progress))
    assert policy.n_estimators == 20 and hasattr(policy, "forest_")
    assert progress.latest == (20, 20) and progress.fraction == 1.0


def test_a_job_in_a_thread_returns_its_result_and_reports_its_progress(workers, bingo):
    progress = Progress()
    policy = run(workers.in_thread(ActivityPolicy(bingo.schema, n_estimators=20).fit,
                                           bingo.default_demonstrations(), progress=progress))
    assert hasattr(policy, "forest_") and progress.latest == (20, 20)


@pytest.mark.parametrize("where", ["in_thread", "in_process"])
def test_a_tangy_error_in_a_job_becomes_the_pages_one_line_notice(workers, bingo, tmp_path, monkeypatch, where):
    shown: list[str] = []
    monkeypatch.setattr(workers_module, "notify_error", lambda exc: shown.append(str(exc)))
    damaged = tmp_path / "bingo.json"
    damaged.write_text("{not json")

    @reports_errors
    async def open_policy() -> None:
        await getattr(workers, where)(policy_file.load, damaged, bingo.schema)
        shown.append("went on")

    run(open_policy())
    assert shown == [f"{damaged} is not a tangy policy file (not JSON; pickles are never loaded)"]


@pytest.mark.parametrize("where", ["in_thread", "in_process"])
def test_a_bug_in_a_job_is_one_line_naming_the_job_never_a_traceback(workers, where):
    with pytest.raises(JobFailed) as failed:
        run(getattr(workers, where)(int, "twelve"))
    assert str(failed.value) == ("Int failed (ValueError: invalid literal for int() with base 10: 'twelve'); "
                                 "the app's log has the details")


def test_a_tangy_error_keeps_its_kind_across_the_process(workers, bingo, tmp_path):
    missing = tmp_path / "nowhere.json"
    with pytest.raises(PolicyError, match="cannot read policy file"):
        run(workers.in_process(policy_file.load, missing, bingo.schema))


def test_a_worker_that_dies_is_one_line_and_the_next_job_gets_a_new_one():
    import os

    workers = Workers(processes=1)
    try:
        with pytest.raises(JobFailed, match="^Exit failed: its worker process died"):
            run(workers.in_process(os._exit, 3))  # as a crash in C would
        assert run(workers.in_process(pow, 2, 10)) == 1024
    finally:
        workers.stop()


def test_no_job_starts_a_pool_once_the_app_has_stopped_its_workers():
    workers = Workers(processes=1)
    workers.stop()
    with pytest.raises(JobFailed, match="^Pow was not started: the app is stopping$"):
        run(workers.in_process(pow, 2, 10))
