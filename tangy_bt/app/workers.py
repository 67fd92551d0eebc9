"""Heavy jobs off the web server's event loop: the emergency stop shares that loop, so nothing a
page does may hold it for long (a 32 s stop once, while a second tab loaded a large policy).

Where a job runs is decided per job, by what holds Python's GIL, from the event loop's worst
stall while it ran (``bench/job_placement.py``; a loaded 2-core machine):

- **A thread** (:meth:`Workers.in_thread`) for work that waits (files, sqlite, a program such as
  Graphviz's ``dot`` or espeak-ng) or runs in C that releases the GIL: OpenCV and Pillow
  pictures, ruckig and pybullet steps (learning a gesture: 597 ms on the loop, 17 ms in a
  thread; a resident's paddles: 2 s, 91 ms). It shares the page's objects (a behavior editor,
  the store), which a process could not.
- **The process pool** (:meth:`Workers.in_process`) for pure-Python CPU work, which in a thread
  keeps the GIL in 5 ms slices and starves the loop: loading a policy file (``json.loads`` holds
  the GIL for the whole file, and the demonstrations are expanded and encoded in Python; a
  100 000-demonstration file: 14.6 s on the loop, up to 1.06 s in a thread, 51 ms in a
  process), training (the same expansion), and coverage's simulated games, which also need a
  py_trees blackboard of their own (it is process-global).

The pool uses the "spawn" start method — NiceGUI's ``run.cpu_bound`` forks a process that
already runs threads, which can deadlock a child, and warns so. It has one worker fewer than
the machine has cores (one on 2 cores), so a core stays for the web server and the game's
thread; jobs queue behind each other instead. Workers keep the server's priority: at nice 10
they starved for minutes on a loaded machine, and the loop, asleep most of the time, is woken
ahead of them by the kernel's scheduler anyway. Workers ignore Ctrl-C (the app's to handle).
The pool starts once with the app (its worker started and its imports made then, not at the
first click) and is shut down, its workers ended, when the app stops.

Jobs report progress through ``progress(done, total)``; from a process, through one queue the
pool's workers share, relayed by a thread to the page's :class:`Progress`, which a ``ui.timer``
reads on the loop. A job's :class:`TangyError` reaches the page as its one-line notice; any
other exception is logged with its traceback and becomes one line too — never a traceback on
the page, never HTTP 500.
"""

from __future__ import annotations

import asyncio
import functools
import itertools
import logging
import multiprocessing
import os
import signal
import threading
import traceback
from collections.abc import Awaitable, Callable
from concurrent.futures import Executor, Future, ProcessPoolExecutor, ThreadPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from typing import Any, ParamSpec, TypeVar

from nicegui import ui
from nicegui.slot import Slot

from tangy_bt.errors import TangyError

log = logging.getLogger(__name__)
T = TypeVar("T")
P = ParamSpec("P")
PROCESSES = max(1, (os.cpu_count() or 2) - 1)
THREADS = 4


def notify_error(exc: Exception) -> None:
    """The page's one-line error notice, kept until the caregiver closes it."""
    # its OK in the notice's white: a close_button is drawn in the primary blue, 1.5:1 on the red
    ui.notify(str(exc), type="negative", multi_line=True, actions=[{"label": "OK", "color": "white"}], timeout=0)


class JobFailed(TangyError):
    """A job failed for a reason that is not the caregiver's input: a bug, said in one line (the
    app's log has the traceback)."""


class Progress:
    """The latest ``(done, total)`` a job reported: written from a worker's thread, read by a
    page's timer. One tuple, replaced whole, so no lock is needed."""

    def __init__(self) -> None:
        self.latest: tuple[int, int] = (0, 1)

    def __call__(self, done: int, total: int) -> None:
        self.latest = (done, max(1, total))

    @property
    def fraction(self) -> float:
        done, total = self.latest
        return done / total


class _Fault(Exception):
    """What a worker process sends back for an unexpected exception: its text, always picklable
    (the original may not be)."""

    def __init__(self, summary: str, details: str) -> None:
        super().__init__(summary, details)
        self.summary, self.details = summary, details


#: How long a finished job's last progress reports may take to reach the page.
RELAY_SECONDS = 5.0
#: In a worker process: the queue its jobs report progress on (set by :func:`_start_worker`).
_progress_queue: Any = None


def _start_worker(progress_queue: Any) -> None:
    global _progress_queue  # one per worker process, set once as it starts
    _progress_queue = progress_queue
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the app's to handle
    import sklearn.ensemble  # noqa: F401 - a second's import, paid when the worker starts, not at a click


def _ready() -> int:
    return os.getpid()


class _Report:
    """``progress`` inside a worker process: puts ``(job, done, total)`` on the pool's queue."""

    def __init__(self, job: int) -> None:
        self.job = job

    def __call__(self, done: int, total: int) -> None:
        _progress_queue.put((self.job, done, total))


def _in_worker(job: Callable[..., T], args: tuple[Any, ...], kwargs: dict[str, Any], report: int | None) -> T:
    if report is not None:
        kwargs = {**kwargs, "progress": _Report(report)}
    try:
        return job(*args, **kwargs)
    except TangyError:
        raise
    except Exception as exc:
        raise _Fault(f"{type(exc).__name__}: {exc}", traceback.format_exc()) from None
    finally:
        if report is not None:  # after every report of this job on the same queue: the page sees them all
            _progress_queue.put((report, None, None))


class Workers:
    """The app's threads and process pool for heavy jobs (one per app, see the module's text)."""

    def __init__(self, *, processes: int = PROCESSES, threads: int = THREADS) -> None:
        self._processes = processes
        self._threads = ThreadPoolExecutor(threads, thread_name_prefix="tangy-job")
        self._pool: ProcessPoolExecutor | None = None
        self._queue: Any = None
        self._relay: threading.Thread | None = None
        self._reporting: dict[int, Callable[[int, int], None]] = {}
        self._relayed: dict[int, threading.Event] = {}
        self._numbers = itertools.count(1)
        self._lock = threading.Lock()
        self._stopped = False

    def start(self) -> None:
        """Start the process pool and its first worker now (idempotent)."""
        with self._lock:
            if self._pool is not None or self._stopped:
                return
            context = multiprocessing.get_context("spawn")
            self._queue = context.Queue()
            self._pool = ProcessPoolExecutor(self._processes, mp_context=context, initializer=_start_worker,
                                             initargs=(self._queue,))
            self._relay = threading.Thread(target=self._relay_progress, name="tangy-job-progress", daemon=True)
            self._relay.start()
            self._pool.submit(_ready)

    def stop(self) -> None:
        """Cancel what waits, end the workers (a job half-way is not waited for), stop the relay."""
        self._stopped = True  # no new pool while the app goes: its exit would wait for the job
        self._end_pool()
        self._threads.shutdown(wait=False, cancel_futures=True)

    def _end_pool(self) -> None:
        with self._lock:
            pool, self._pool = self._pool, None
            if pool is None:
                return
            workers = list((pool._processes or {}).values())  # no terminate_workers() before 3.14
            pool.shutdown(wait=False, cancel_futures=True)
            for worker in workers:
                worker.terminate()
            for worker in workers:
                worker.join(5)
            pool.shutdown(wait=True)  # its queues closed now, not left to the exit (leaked semaphores)
            self._queue.put(None)
            if self._relay is not None:
                self._relay.join(5)
            self._queue.cancel_join_thread()  # a worker ended while reporting must not hold up the exit
            self._queue.close()
            self._queue = self._relay = None

    def _relay_progress(self) -> None:
        for message in iter(self._queue.get, None):
            job, done, total = message
            if done is None:  # the job's last word: everything it reported has been shown
                relayed = self._relayed.pop(job, None)
                if relayed is not None:
                    relayed.set()
                continue
            shown = self._reporting.get(job)
            if shown is not None:
                shown(done, total)

    async def in_thread(self, job: Callable[..., T], *args: Any, progress: Callable[[int, int], None] | None = None,
                        **kwargs: Any) -> T:
        """``job(*args, **kwargs)`` in one of the app's threads (``progress=`` passed on if given)."""
        if progress is not None:
            kwargs["progress"] = progress
        return await self._run(self._threads, job, functools.partial(job, *args, **kwargs))

    async def in_process(self, job: Callable[..., T], *args: Any,
                         progress: Callable[[int, int], None] | None = None, **kwargs: Any) -> T:
        """``job(*args, **kwargs)`` in the process pool: ``job`` and its arguments are pickled, so
        a module-level function of plain data; ``progress`` is called here with what it reports."""
        self.start()
        if self._pool is None:
            raise JobFailed(f"{_named(job)} was not started: the app is stopping")
        number = next(self._numbers) if progress is not None else None
        if number is not None:
            self._reporting[number] = progress
            relayed = self._relayed[number] = threading.Event()
        try:
            result = await self._run(self._pool, job, functools.partial(_in_worker, job, args, kwargs, number))
            if number is not None:  # its progress comes on another channel than its result: let it catch up
                await asyncio.to_thread(relayed.wait, RELAY_SECONDS)
            return result
        except BrokenProcessPool:
            log.exception("the app's worker process died running %s", _named(job))
            await asyncio.to_thread(self._end_pool)  # joins what is left; the next job starts a new pool
            raise JobFailed(f"{_named(job)} failed: its worker process died (the app's log says more)") from None
        finally:
            if number is not None:
                self._reporting.pop(number, None)
                self._relayed.pop(number, None)

    def submit(self, job: Callable[..., T], *args: Any) -> Future[T]:
        """``job(*args)`` in the process pool, for a caller off the event loop that waits on the
        future itself (a supervised game's learner refitting the policy in play)."""
        self.start()
        pool = self._pool
        if pool is None:
            raise JobFailed(f"{_named(job)} was not started: the app is stopping")
        return pool.submit(_in_worker, job, args, {}, None)

    async def _run(self, executor: Executor, job: Callable[..., Any], call: Callable[[], T]) -> T:
        try:
            return await asyncio.get_running_loop().run_in_executor(executor, call)
        except TangyError:
            raise
        except _Fault as fault:
            log.error("%s failed in a worker process:\n%s", _named(job), fault.details)
            raise JobFailed(f"{_named(job)} failed ({fault.summary}); the app's log has the details") from None
        except BrokenProcessPool:
            raise
        except Exception as exc:
            log.exception("%s failed", _named(job))
            raise JobFailed(f"{_named(job)} failed ({type(exc).__name__}: {exc}); the app's log has the details") \
                from None


def _named(job: Callable[..., Any]) -> str:
    name = getattr(job, "__name__", type(job).__name__).strip("_").replace("_", " ")
    return name[:1].upper() + name[1:]


def page_gone(element: ui.element) -> bool:
    """Whether the tab showing ``element`` was closed while a job ran: NiceGUI deletes its client
    ``reconnect_timeout`` after the tab goes, and drawing a job's result there prints a warning
    with a stack in the app's terminal. A page checks this after each job, before drawing."""
    try:
        return element.client.is_deleted
    except RuntimeError:  # NiceGUI's "client ... has been deleted": gone from memory as well
        return True


def reports_errors(handler: Callable[P, Awaitable[None]]) -> Callable[P, Awaitable[None]]:
    """A page's handler whose :class:`TangyError` (its jobs' too) becomes the one-line notice,
    or, once its tab is closed, a line in the app's log."""

    @functools.wraps(handler)
    async def reported(*args: P.args, **kwargs: P.kwargs) -> None:
        slots = Slot.get_stack()  # the page's, when called from one (ui.context would make one up)
        page = slots[-1].parent if slots else None
        try:
            await handler(*args, **kwargs)
        except TangyError as exc:
            if page is not None and page_gone(page):
                log.info("not shown, its tab was closed: %s", exc)
            else:
                notify_error(exc)

    return reported
