"""Stopping is part of the robot's contract: stop, release, pause and resume, each with a result.

A caregiver is told "Tangy has stopped" only when every part that can move said so. Each
operation of the environment and of every executor returns a :class:`Confirmation`; the robot
joins them (:meth:`Confirmation.joined`), and anything that could not confirm is named in words,
so the page can show it in red and retry.

Drivers written before this contract keep working: an executor with only ``start``, ``busy``
and ``cancel`` is stopped (and paused) by ``cancel()``, confirmed when ``busy()`` is then
False; releasing or resuming it has nothing to undo. An environment without the operations is
never taken to have stopped: its result says it was not confirmed.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any, Literal

Operation = Literal["stop", "release", "pause", "resume"]
OPERATIONS: tuple[Operation, ...] = ("stop", "release", "pause", "resume")


@dataclass(frozen=True)
class Confirmation:
    """The result of one operation: confirmed, or what did not confirm, in words."""

    confirmed: bool
    #: One line per part that did not confirm ("navigation: still busy after cancel").
    unconfirmed: tuple[str, ...] = ()
    #: What was done, when a part can say ("no goal was running"): "confirmed" alone would let
    #: a caregiver think something was halted when nothing was moving.
    done: tuple[str, ...] = ()

    @classmethod
    def yes(cls, *done: str) -> Confirmation:
        return cls(True, (), done)

    @classmethod
    def no(cls, why: str) -> Confirmation:
        return cls(False, (why,))

    @classmethod
    def joined(cls, results: Iterable[Confirmation]) -> Confirmation:
        """Confirmed only when every part confirmed (and at least one part answered)."""
        results = list(results)
        missing = tuple(line for r in results for line in r.unconfirmed)
        if not results:
            return cls.no("nothing answered")
        done = tuple(line for r in results for line in r.done)
        return cls(all(r.confirmed for r in results) and not missing, missing, done)

    def words(self) -> str:
        """For the caregiver: "confirmed", or what did not confirm; and what was done."""
        said = "confirmed" if self.confirmed else "not confirmed: " + "; ".join(self.unconfirmed or ("no answer",))
        return f"{said} ({'; '.join(self.done)})" if self.done else said


def _named(name: str, result: Any, operation: Operation) -> Confirmation:
    """A driver's answer, its lines prefixed with whose they are; anything but a Confirmation is
    a driver that broke the contract, and not a confirmation."""
    if not isinstance(result, Confirmation):
        return Confirmation.no(f"{name}: {operation}() returned {type(result).__name__}, not a Confirmation")
    return Confirmation(result.confirmed, tuple(f"{name}: {line}" for line in result.unconfirmed), result.done)


def executor_operation(name: str, executor: Any, operation: Operation) -> Confirmation:
    """Run ``operation`` on an executor, with the default for executors that predate the contract.

    A driver that raises does not confirm; the others are still asked (one broken driver must
    not keep the rest moving).
    """
    try:
        own = getattr(executor, operation, None)
        result = own() if own is not None else getattr(StopsByCancelling, operation)(executor)
    except Exception as exc:  # a driver's failure is reported, never raised into the stop
        return Confirmation.no(f"{name}: {operation}() failed ({type(exc).__name__}: {exc})")
    return _named(name, result, operation)


def environment_operation(env: Any, operation: Operation) -> Confirmation:
    """Run ``operation`` on the environment; one without it is not confirmed, never silently so."""
    name = type(env).__name__
    own = getattr(env, operation, None)
    if own is None:
        return Confirmation.no(f"the environment {name} has no {operation}(): nothing confirms it")
    try:
        return _named("the room", own(), operation)
    except Exception as exc:
        return Confirmation.no(f"the environment {name}: {operation}() failed ({type(exc).__name__}: {exc})")


class StopsByCancelling:
    """For executors whose only way to stop is to cancel what runs (the simulated ones): stop and
    pause cancel and confirm once ``busy()`` is False; release and resume have nothing to undo.
    It is also the default for an executor that has only ``start``, ``busy`` and ``cancel``."""

    def stop(self: Any) -> Confirmation:
        self.cancel()
        return Confirmation.yes() if not self.busy() else Confirmation.no("still busy after cancel()")

    def pause(self: Any) -> Confirmation:
        return StopsByCancelling.stop(self)

    def release(self: Any) -> Confirmation:
        return Confirmation.yes()

    def resume(self: Any) -> Confirmation:
        return Confirmation.yes()
