"""The sweep engine: cases on Dask distributed, one row per case in a results table.

By default a ``LocalCluster`` (processes, one thread each, as many workers as cores or
``workers``); with ``scheduler`` an existing cluster (`dask scheduler` and `dask worker`, whose
workers must see the output folder). Each case runs in a fresh process
(``platoon_sweep.case_process``). A failed case never stops the others. With ``resume`` a case
that finished in an earlier run of the same folder is not run again (nor a failed one unless
``retry_failed``). SIGINT or SIGTERM stops the sweep within seconds: running cases are
terminated, every unfinished case is marked ``interrupted`` in the table, which is written, and
``SweepInterrupted`` is raised (the CLI exits with 128 + the signal number).

Dask is imported only when a cluster is needed, so `platoon run` does not pay for it.
"""

from __future__ import annotations

import contextlib
import importlib.util
import logging
import os
import signal
import threading
import time
import uuid
import warnings
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd
from tqdm import tqdm

from outputs.names import RESULTS_CSV, RESULTS_PARQUET, SPEC_COPY, SUMMARY
from outputs.writing import write_text_atomic
from platoon_sweep.cases import Case, parameter_columns, parameter_values
from platoon_sweep.results import read_results, result_row, results_frame, write_results
from platoon_traci.cycle import InputError
from platoon_traci.simulation import prepare_out_dir

DEFAULT_WORKERS = os.cpu_count() or 1
"""Workers of the local cluster: one per core."""
CHECKPOINT_S = 2.0
"""The table is rewritten at most this often while cases finish [s]."""
INTERRUPT_GRACE_S = 10.0
"""After an interruption, how long running cases get to report back [s]."""
CONNECT_TIMEOUT_S = 20.0
"""Longest wait for an external scheduler and its first worker [s]."""
DASK_LOGGERS = ("distributed", "tornado", "bokeh")
"""Loggers kept to errors: a sweep prints what the user needs, not Dask's housekeeping."""

OnResult = Callable[[int, int, Case, Mapping[str, Any]], None]
"""``on_result(done, total, case, row)``: called as each case finishes."""


class CasesFailed(Exception):
    """Some cases of a study failed (the CLI prints the message and exits with 1)."""


class SweepInterrupted(Exception):
    """The sweep was stopped by a signal after writing its table."""

    def __init__(self, signum: int, message: str) -> None:
        super().__init__(message)
        self.signum = signum


class _Stop(BaseException):
    def __init__(self, signum: int) -> None:
        self.signum = signum


@dataclass(frozen=True)
class SweepOutcome:
    """What a sweep did: its table, and how many cases ran or were reused."""

    out_dir: Path
    table: pd.DataFrame
    ran: int
    reused: int

    def count(self, status: str) -> int:
        return int((self.table["status"] == status).sum()) if len(self.table) else 0

    @property
    def failed(self) -> int:
        return self.count("failed")

    def describe(self) -> str:
        """A few lines for the user: counts, the tables, each failed case with its error."""
        lines = [
            f"{len(self.table)} cases: {self.count('ok')} ok, {self.failed} failed "
            f"({self.ran} run now, {self.reused} from before); wrote "
            f"{self.out_dir / RESULTS_PARQUET} and {self.out_dir / RESULTS_CSV}"
        ]
        for row in self.table[self.table["status"] == "failed"].to_dict("records"):
            lines.append(f"failed: {row['run_dir']}: {row['error']}")
        return "\n".join(lines)


def _quiet_dask() -> None:
    for name in DASK_LOGGERS:
        logging.getLogger(name).setLevel(logging.ERROR)


class Engine:
    """A Dask client for sweeps, started on first use and closed with the engine.

    Parameters
    ----------
    workers
        Worker processes of the local cluster [-] (ignored with ``scheduler``).
    scheduler
        Address of an existing Dask scheduler, e.g. ``tcp://10.0.0.5:8786``; None for a local
        cluster.
    quiet
        No progress bar and no information lines.
    """

    def __init__(
        self, workers: int = DEFAULT_WORKERS, scheduler: str | None = None, quiet: bool = False
    ) -> None:
        if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
            raise InputError(f"--workers must be an integer >= 1, got {workers!r}")
        self.workers = workers
        self.scheduler = scheduler
        self.quiet = quiet
        self.token = uuid.uuid4().hex
        self.expected_cases = 0
        self._runs = 0
        """Cases the engine will run in all (sizes the local cluster; 0: the first sweep's)."""
        self._client: Any = None
        self._cluster: Any = None
        self._stop_event: Any = None

    def __enter__(self) -> Engine:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def say(self, line: str) -> None:
        if not self.quiet:
            tqdm.write(line)

    def _connect(self, n_cases: int) -> Any:
        if self._client is not None:
            return self._client
        _quiet_dask()
        from distributed import Client, Event, LocalCluster

        if self.scheduler is None:
            dashboard = importlib.util.find_spec("bokeh") is not None
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # "port 8787 in use": Dask takes another one
                self._cluster = LocalCluster(
                    n_workers=min(self.workers, max(n_cases, self.expected_cases)),
                    threads_per_worker=1,
                    processes=True,
                    host="127.0.0.1",
                    dashboard_address="127.0.0.1:8787" if dashboard else "127.0.0.1:0",
                    silence_logs=logging.ERROR,
                )
                self._client = Client(self._cluster)
            where = f"local Dask cluster of {len(self._cluster.workers)} workers"
        else:
            try:
                self._client = Client(self.scheduler, timeout=CONNECT_TIMEOUT_S)
                self._client.wait_for_workers(1, timeout=CONNECT_TIMEOUT_S)
            except (OSError, TimeoutError, ValueError) as exc:  # ValueError: a bad address
                if self._client is not None:
                    self._client.close()
                    self._client = None
                raise InputError(
                    f"--scheduler {self.scheduler}: no Dask scheduler with workers there "
                    f"({str(exc).splitlines()[0] if str(exc) else type(exc).__name__})"
                ) from None
            n = len(self._client.scheduler_info()["workers"])
            where = f"Dask scheduler {self.scheduler} with {n} workers"
            dashboard = "dashboard" in self._client.scheduler_info().get("services", {})
        self.say(where + (f"; dashboard {self._client.dashboard_link}" if dashboard else ""))
        self._stop_event = Event(f"platoon-stop-{self.token}", client=self._client)
        return self._client

    def close(self) -> None:
        """Close the client, and the local cluster if this engine started one (an external
        cluster's workers keep their case servers for the next sweep)."""
        if self._client is None:
            return
        with contextlib.suppress(Exception):
            self._client.close()
        if self._cluster is not None:
            with contextlib.suppress(Exception):
                self._cluster.close()
        self._client = self._cluster = None

    def run(
        self,
        cases: Sequence[Case],
        out_dir: Path,
        *,
        resume: bool = True,
        retry_failed: bool = False,
        spec_text: str | None = None,
        on_result: OnResult | None = None,
    ) -> SweepOutcome:
        """Run ``cases`` into ``out_dir`` and write its results table.

        Parameters
        ----------
        cases
            The cases; their run folders (``Case.folder``, relative to ``out_dir``) must differ.
        out_dir
            The sweep folder: ``results.parquet``, ``results.csv`` and the run folders.
        resume
            Reuse the rows of an earlier run in ``out_dir``: cases that finished are not run
            again, nor failed ones unless ``retry_failed``.
        spec_text
            The spec, copied to ``out_dir/spec.toml``.
        on_result
            Called as each case finishes; the default is a progress bar.

        Raises
        ------
        SweepInterrupted
            After SIGINT or SIGTERM, with the table written.
        """
        out_dir = Path(out_dir)
        folders = [os.path.normpath(c.folder) for c in cases]
        if len(set(folders)) != len(folders):
            raise ValueError("two cases would write into the same folder")
        if len({c.case_id for c in cases}) != len(cases):
            raise ValueError("two cases are the same (one case id)")
        prepare_out_dir(out_dir)  # writable, or an input error before anything runs
        previous = read_results(out_dir) if resume else {}
        columns = parameter_columns(cases)
        rows: dict[str, dict[str, Any]] = {}
        pending: list[Case] = []
        for case in cases:
            before = previous.get(case.case_id)
            finished = (
                before is not None
                and before["status"] == "ok"
                and (out_dir / case.folder / SUMMARY).is_file()
            )
            kept_failure = before is not None and before["status"] == "failed" and not retry_failed
            if before is not None and (finished or kept_failure):
                rows[case.case_id] = {
                    "case_id": case.case_id,
                    **parameter_values(case, columns),
                    **before,
                }
            else:
                pending.append(case)
        if spec_text is not None:
            write_text_atomic(spec_text, out_dir / SPEC_COPY)
        if pending and len(pending) < len(cases):
            self.say(f"{len(cases) - len(pending)} of {len(cases)} cases finished before")

        def table() -> pd.DataFrame:
            ordered = [
                rows.get(c.case_id) or result_row(c, columns, "interrupted", "interrupted")
                for c in cases
            ]
            return results_frame(ordered)

        if pending:
            self._run_pending(pending, out_dir, columns, rows, table, on_result)
        frame = table()
        write_results(frame, out_dir)
        return SweepOutcome(out_dir, frame, len(pending), len(cases) - len(pending))

    def _run_pending(
        self,
        pending: Sequence[Case],
        out_dir: Path,
        columns: Sequence[str],
        rows: dict[str, dict[str, Any]],
        table: Callable[[], pd.DataFrame],
        on_result: OnResult | None,
    ) -> None:
        from distributed import as_completed

        client = self._connect(len(pending))
        self._runs += 1
        by_key: dict[str, Case] = {}
        requests = []
        cwd = os.getcwd()
        for case in pending:
            run_dir = (out_dir / case.folder).resolve()
            requests.append(
                {
                    "argv": list(case.argv),
                    "case_id": case.case_id,
                    "cwd": cwd,
                    "run_dir": str(run_dir),
                    "stop_event": self._stop_event.name,
                }
            )
            # Unique per run: a later run may have the same case in another folder.
            by_key[f"platoon-case-{case.case_id}-{self.token[:8]}-{self._runs}"] = case
        bar = tqdm(
            total=len(pending),
            unit="case",
            desc="cases",
            disable=True if (self.quiet or on_result is not None) else None,
        )
        last_write = time.monotonic()
        failed = done = 0
        recorded: set[str] = set()

        def record(future: Any) -> None:
            nonlocal last_write, failed, done
            if future.key in recorded:
                return
            recorded.add(future.key)
            case = by_key[future.key]
            try:
                outcome = future.result()
            except Exception as exc:  # the worker died, or Dask gave up on the task
                outcome = {"status": "failed", "error": f"{type(exc).__name__}: {exc}"}
            rows[case.case_id] = result_row(
                case,
                columns,
                outcome["status"],
                outcome.get("error"),
                outcome.get("summary"),
                outcome.get("case_wall_time_s"),
            )
            if outcome["status"] == "failed":
                failed += 1
                bar.set_postfix_str(f"{failed} failed")
            bar.update()
            done += 1
            if on_result is not None:
                on_result(done, len(by_key), case, rows[case.case_id])
            if time.monotonic() - last_write > CHECKPOINT_S:
                write_results(table(), out_dir)
                last_write = time.monotonic()

        from platoon_sweep.case_process import run_case

        futures: list[Any] = []
        try:
            with _signals_raise():
                futures = [
                    client.submit(run_case, request, key=key, pure=False)
                    for key, request in zip(by_key, requests, strict=True)
                ]
                for future in as_completed(futures):
                    record(future)
        except _Stop as stop:
            self._interrupt(client, futures, record, out_dir, table, stop.signum)
        finally:
            bar.close()

    def _interrupt(
        self,
        client: Any,
        futures: Sequence[Any],
        record: Callable[[Any], None],
        out_dir: Path,
        table: Callable[[], pd.DataFrame],
        signum: int,
    ) -> None:
        """Stop the cases (they poll the stop event), keep what finished, write the table."""
        from distributed import as_completed

        with _signals_ignored():
            self._stop_event.set()
            for future in futures:  # finished, but not yet taken from as_completed
                if future.done() and not future.cancelled():
                    record(future)
            open_futures = [f for f in futures if not f.done()]
            with contextlib.suppress(Exception):
                running = {k for keys in client.processing().values() for k in keys}
                client.cancel([f for f in open_futures if f.key not in running])
            waiting = [f for f in open_futures if not f.cancelled()]
            with contextlib.suppress(Exception):
                for future in as_completed(waiting, timeout=INTERRUPT_GRACE_S):
                    record(future)
            frame = table()
            write_results(frame, out_dir)
            self.close()
        unfinished = int((frame["status"] == "interrupted").sum())
        raise SweepInterrupted(
            signum,
            f"interrupted by {signal.Signals(signum).name}: {unfinished} unfinished cases "
            f"marked interrupted in {out_dir / RESULTS_CSV}; rerun the command to resume",
        )


@contextlib.contextmanager
def _signals_raise() -> Iterator[None]:
    """SIGINT and SIGTERM raise ``_Stop`` in the main thread while the sweep runs."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def stop(signum: int, frame: object) -> None:
        raise _Stop(signum)

    previous = {s: signal.signal(s, stop) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)


@contextlib.contextmanager
def _signals_ignored() -> Iterator[None]:
    """A second Ctrl-C while the sweep winds down does not cut the table short."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = {s: signal.signal(s, signal.SIG_IGN) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)
