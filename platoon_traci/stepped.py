"""One run one step at a time, for the one platoon (``simulation.Simulation``) and for fleets
(``fleet_run.FleetSimulation``) alike: the step loop is a generator that yields a view of the
step before the plant and takes the inputs that replace the controllers'; this class drives it,
checks the inputs first, and builds the result once the loop has returned."""

from __future__ import annotations

from collections.abc import Generator, Mapping
from typing import Any, Generic, Self, TypeVar

from tqdm import tqdm

from platoon_traci import interrupts

ViewT = TypeVar("ViewT")
ResultT = TypeVar("ResultT")
LoopResultT = TypeVar("LoopResultT")


def to_the_end(steps: Generator[Any, Any, LoopResultT]) -> LoopResultT:
    """Run a step loop's generator to its end with the controllers' own inputs; what the loop
    returns."""
    try:
        while True:
            next(steps)
    except StopIteration as done:
        return done.value


def progress_bar(total_steps: int, label: str, quiet: bool) -> tqdm:
    """The progress bar of a run's steps (on a terminal, off when ``quiet``)."""
    return tqdm(
        total=total_steps,
        unit="step",
        desc=label,
        leave=False,
        disable=True if quiet else None,
        mininterval=0.5,
    )


class SteppedRun(Generic[ViewT, ResultT]):
    """What a subclass sets up: ``_steps`` (the loop's generator, advanced once), ``_closed``;
    what it defines: ``_checked_inputs``, ``close`` and ``_finish``."""

    _steps: Generator[ViewT | None, Any, Any]

    def _start(self) -> None:
        """Once the loop's generator is ``_steps``: run it to the first step's view."""
        self._view: ViewT | None = None
        self._loop: Any = None
        self._result: ResultT | None = None
        self._advance(None, first=True)

    @property
    def done(self) -> bool:
        """The trip has ended (its duration, the route's end or an interruption)."""
        return self._loop is not None

    def observe(self) -> ViewT:
        """What the trucks see at the current step, before their inputs are applied."""
        if self._view is None:
            raise RuntimeError(
                "nothing to observe: the run has ended" if self.done else "observing is off"
            )
        return self._view

    def step(self, inputs: Mapping[Any, float] | None = None) -> bool:
        """Apply this step's inputs and advance the world by one step; False once the trip
        has ended.

        ``inputs``: accelerations u [m/s^2] that replace the controllers' for this step, by
        truck (the subclass says how trucks are named); the others keep their controllers'.
        The actuator lag, the engine's power and the safety layer act on them as on any
        controller's (overrides of the safety layer are events)."""
        if self.done:
            return False
        checked = self._checked_inputs(inputs) if inputs else None
        with interrupts.deferred():
            self._advance(checked)
        return not self.done

    def _checked_inputs(self, inputs: Mapping[Any, float]) -> Mapping[Any, float]:
        """``inputs`` as the loop takes them, each checked (``ValueError`` before anything
        moves)."""
        raise NotImplementedError

    def _advance(self, inputs: Mapping[Any, float] | None, first: bool = False) -> None:
        try:
            self._view = next(self._steps) if first else self._steps.send(inputs)
        except StopIteration as finished:
            self._loop, self._view = finished.value, None
        except BaseException:
            self.close()
            raise

    def run(self) -> ResultT:
        """Drive to the end of the trip with the controllers' own inputs; the result."""
        with interrupts.deferred():
            while not self.done:
                self._advance(None)
        return self.result()

    def result(self) -> ResultT:
        """The run's result: the trip so far ends here if it had not (``interrupted``)."""
        if self._result is None:
            if self._loop is None:
                raise RuntimeError("the trip has not ended: step() until done, or run()")
            self._result = self._finish(self._loop)
        return self._result

    def close(self) -> None:
        """End SUMO and free what the run holds (the result stays)."""
        raise NotImplementedError

    def _finish(self, loop_result: Any) -> ResultT:
        """The result from what the loop returned."""
        raise NotImplementedError

    def __enter__(self) -> Self:
        return self

    def __exit__(self, *exc_info: object) -> None:
        self.close()
