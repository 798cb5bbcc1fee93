"""Every sweep case in a fresh process, forked from a preloaded server on its worker.

libsumo allows one simulation per process, so a case never runs in a Dask worker itself. A new
Python process per case would pay 1.4 s of imports (NumPy, pandas, SciPy, CasADi, OSQP and the
controllers; README's Performance table, ``benchmarks/run_benchmarks.py --only sweep``) before
each run; a worker thread instead starts one server (``python -m platoon_sweep.case_process``)
that imports all of that, libsumo's library included, and forks one child per case. The server never
starts a simulation, so each child starts the one simulation libsumo allows in a process that
has had none, as a new process would. The child changes to the client's working folder, sends
its console output to ``run.log`` in the run folder and runs the case as `platoon run` runs
its options (``run_here``).

Protocol, one JSON object per line: the server says ``{"ready": true}``; the client sends
``{"argv": [...], "run_dir": ..., "cwd": ..., "log": ...}``; the server answers
``{"pid": N}`` when the child started, then ``{"exit": code, "error": line or null,
"run_time_s": t}``. When its stdin closes (the worker died or stopped it) the server kills a
running child and exits.
"""

from __future__ import annotations

import contextlib
import gc
import json
import os
import select
import signal
import subprocess
import sys
import tempfile
import threading
import time
import traceback
from collections.abc import Callable
from pathlib import Path
from typing import Any

from outputs.names import RUN_LOG, SUMMARY

SERVER_START_TIMEOUT_S = 300.0
"""Longest wait for a server's imports (a loaded machine takes several seconds)."""
STOP_POLL_S = 0.25
"""How often a running case checks whether the sweep was interrupted [s]."""
KILL_GRACE_S = 5.0
"""Time a child gets to end after SIGTERM before SIGKILL [s]."""
MAX_ERROR_CHARS = 2000
"""Longest error line a child reports."""


# --- the server (its own process) -------------------------------------------------------------


class _Lines:
    """Lines from a pipe, with a timeout (``select`` on the descriptor, no Python buffering)."""

    def __init__(self, fd: int) -> None:
        self.fd = fd
        self._buffer = b""
        self.closed = False

    def readline(self, timeout: float | None) -> str | None:
        """The next line; None on timeout or at end of file (then ``closed`` is set)."""
        deadline = None if timeout is None else time.monotonic() + timeout
        while b"\n" not in self._buffer:
            if self.closed:
                return None
            wait = None if deadline is None else max(0.0, deadline - time.monotonic())
            ready, _, _ = select.select([self.fd], [], [], wait)
            if not ready:
                return None
            chunk = os.read(self.fd, 65536)
            if not chunk:
                self.closed = True
                return None
            self._buffer += chunk
        line, _, self._buffer = self._buffer.partition(b"\n")
        return line.decode()


class _LastLine:
    """A text stream that passes everything on and remembers the last non-empty line."""

    def __init__(self, stream: Any) -> None:
        self.stream = stream
        self.last: str | None = None

    def write(self, text: str) -> int:
        lines = [line.strip() for line in text.splitlines() if line.strip()]
        if lines:
            self.last = lines[-1]
        return self.stream.write(text)

    def __getattr__(self, name: str) -> Any:
        return getattr(self.stream, name)


def _die_with_parent() -> None:
    """Linux: the child gets SIGKILL if the server dies (no orphan simulations)."""
    with contextlib.suppress(Exception):
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG


_protocol_fds: list[int] = []
"""The server's end of its pipes to the worker: a child closes them (it does not talk to the
worker, and must not keep the worker from seeing the server end)."""


def _child(request: dict[str, Any]) -> tuple[int, str | None, float]:
    """In the forked child: run `platoon run` with the request's arguments."""
    _die_with_parent()
    for fd in _protocol_fds:
        os.close(fd)
    null = os.open(os.devnull, os.O_RDONLY)
    os.dup2(null, 0)
    os.close(null)
    signal.signal(signal.SIGINT, signal.default_int_handler)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    os.chdir(request["cwd"])
    log = Path(request["log"])
    log.parent.mkdir(parents=True, exist_ok=True)
    fd = os.open(log, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o666)
    os.dup2(fd, 1)
    os.dup2(fd, 2)
    os.close(fd)
    stderr = _LastLine(sys.stderr)
    sys.stderr = stderr
    started = time.perf_counter()
    try:
        code = run_here(request["argv"], Path(request["run_dir"]), request.get("case_id"))
    except BaseException:
        traceback.print_exc()
        code = 1
    seconds = time.perf_counter() - started
    sys.stdout.flush()
    stderr.flush()
    error = stderr.last if code else None
    if error and error.startswith("platoon: error: "):
        error = error.removeprefix("platoon: error: ")
    return code, error or (f"exit code {code}" if code else None), seconds


def run_here(argv: list[str], out_dir: Path, expected_id: str | None = None) -> int:
    """One case, as `platoon run` runs it: its outputs in ``out_dir`` with its ``case_id``
    in summary.json, the summary lines on stdout; bad input is one line on stderr and exit
    code 2. A case whose id here is not ``expected_id`` (the code or an input file changed
    since the sweep made its cases) is refused: its results would not be the case's."""
    from platoon_sweep.cases import check_run_args, parse_run_args, resolved_id
    from platoon_traci import interrupts
    from platoon_traci.cycle import InputError
    from platoon_traci.simulation import run_to_folder, summary_lines

    try:
        with interrupts.handling_signals():
            resolved = check_run_args(parse_run_args(argv))
            for line in resolved.warnings:
                print(line, file=sys.stderr)
            provenance = {"case_id": resolved_id(resolved)}
            if expected_id is not None and provenance["case_id"] != expected_id:
                raise InputError(
                    f"the case resolves to id {provenance['case_id']} here, not "
                    f"{expected_id}: the code or an input file changed since the sweep made "
                    "its cases; run the sweep again"
                )
            result = run_to_folder(resolved, out_dir, quiet=True, provenance=provenance)
    except InputError as exc:
        print(f"platoon: error: {exc}", file=sys.stderr)
        return 2
    except interrupts.Interrupted as exc:
        print(f"platoon: {exc}", file=sys.stderr)
        return exc.exit_code
    notices, lines = summary_lines(result.summary, out_dir)
    for line in notices:
        print(line, file=sys.stderr)
    print("\n".join(lines))
    return 0


def _fork_case(request: dict[str, Any]) -> tuple[int, int]:
    """Fork a child for ``request``: (pid, read end of its result pipe)."""
    read_end, write_end = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: never returns
        code = 1
        message: dict[str, Any] = {}
        try:
            os.close(read_end)
            code, error, seconds = _child(request)
            message = {"exit": code, "error": error, "run_time_s": seconds}
        except BaseException as exc:
            message = {"exit": 1, "error": f"{type(exc).__name__}: {exc}", "run_time_s": None}
        finally:
            if message.get("error"):  # the pipe is read after exit: stay below its buffer
                message["error"] = message["error"][:MAX_ERROR_CHARS]
            with contextlib.suppress(BaseException):
                os.write(write_end, json.dumps(message).encode())
            os._exit(code)
    os.close(write_end)
    return pid, read_end


def _wait_child(pid: int, result_fd: int, requests: _Lines) -> dict[str, Any] | None:
    """The child's outcome, or None when the client went away (the child is then killed)."""
    pidfd = os.pidfd_open(pid) if hasattr(os, "pidfd_open") else None
    try:
        while True:
            watch = [requests.fd] + ([pidfd] if pidfd is not None else [])
            ready, _, _ = select.select(watch, [], [], None if pidfd is not None else 0.05)
            if requests.fd in ready:
                chunk = os.read(requests.fd, 65536)
                if not chunk:  # stdin closed: the worker is gone or stopped us
                    os.kill(pid, signal.SIGKILL)
                    os.waitpid(pid, 0)
                    return None
                requests._buffer += chunk
            done, status = os.waitpid(pid, os.WNOHANG)
            if done:
                break
    finally:
        if pidfd is not None:
            os.close(pidfd)
    with os.fdopen(result_fd, "rb") as pipe:
        text = pipe.read().decode()
    if text:
        return json.loads(text)
    if os.WIFSIGNALED(status):
        name = signal.Signals(os.WTERMSIG(status)).name
        return {"exit": -os.WTERMSIG(status), "error": f"killed by {name}", "run_time_s": None}
    code = os.waitstatus_to_exitcode(status)
    return {"exit": code, "error": f"exit code {code}", "run_time_s": None}


def preload() -> None:
    """Import what every run needs: the run and the controllers (NumPy, pandas, SciPy, CasADi,
    OSQP), sumolib and the libsumo library. No simulation is started here: each child starts
    its own, the one libsumo allows per process."""
    import libsumo  # noqa: F401

    import platoon_sweep.cases  # noqa: F401
    import platoon_traci.simulation  # noqa: F401
    import platoon_traci.sumo_world  # noqa: F401


def serve() -> None:
    """The server loop (``python -m platoon_sweep.case_process``)."""
    replies = os.fdopen(os.dup(1), "w", buffering=1)
    os.dup2(2, 1)  # a stray print must not corrupt the protocol
    _protocol_fds.append(replies.fileno())
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the client decides when cases stop
    preload()
    gc.freeze()  # the preloaded objects are never collected: children do not copy their pages
    requests = _Lines(0)

    def reply(message: dict[str, Any]) -> None:
        replies.write(json.dumps(message) + "\n")

    reply({"ready": True})
    while (line := requests.readline(None)) is not None:
        pid, result_fd = _fork_case(json.loads(line))
        reply({"pid": pid})
        outcome = _wait_child(pid, result_fd, requests)
        if outcome is None:
            break
        reply(outcome)


# --- the client, in a Dask worker thread ------------------------------------------------------


def code_fingerprint() -> str:
    """The interpreter and the project's code as this worker sees them
    (``platoon_traci.provenance.code_fingerprint``): a server is reused only while they are the
    same, so an edit is picked up by the next case."""
    from platoon_traci.provenance import code_fingerprint as project_code

    return f"{sys.executable}:{project_code()}"


class CaseServer:
    """A running server and the pipes to it; one per worker thread (one case at a time)."""

    def __init__(self, fingerprint: str) -> None:
        self.fingerprint = fingerprint
        self._stderr = tempfile.TemporaryFile()
        self.process = subprocess.Popen(
            [sys.executable, "-m", "platoon_sweep.case_process"],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=self._stderr,
            start_new_session=True,  # a terminal's Ctrl-C reaches the client, not the cases
        )
        assert self.process.stdout is not None
        self._replies = _Lines(self.process.stdout.fileno())
        ready = self._replies.readline(SERVER_START_TIMEOUT_S)
        if ready is None or not json.loads(ready).get("ready"):
            self.close()
            raise RuntimeError(f"the case process server did not start: {self.stderr_tail()}")

    def alive(self) -> bool:
        return self.process.poll() is None and not self._replies.closed

    def stderr_tail(self) -> str:
        self._stderr.seek(0)
        lines = [line for line in self._stderr.read().decode(errors="replace").splitlines()]
        return lines[-1].strip() if lines else f"exit code {self.process.poll()}"

    def run(self, request: dict[str, Any], should_stop: Callable[[], bool]) -> dict[str, Any]:
        """Run one case; ``{"status", "error", "run_time_s"}``, status ``interrupted`` when
        ``should_stop`` turned true while it ran (the child is then terminated)."""
        assert self.process.stdin is not None
        self.process.stdin.write((json.dumps(request) + "\n").encode())
        self.process.stdin.flush()
        started = self._replies.readline(SERVER_START_TIMEOUT_S)
        if started is None:
            raise RuntimeError(f"the case process server stopped: {self.stderr_tail()}")
        pid = json.loads(started)["pid"]
        stopped = False
        while (line := self._replies.readline(STOP_POLL_S)) is None:
            if self._replies.closed:
                raise RuntimeError(f"the case process server stopped: {self.stderr_tail()}")
            if not stopped and should_stop():
                stopped = True
                _terminate(pid)
        outcome = json.loads(line)
        if stopped:
            return {"status": "interrupted", "error": "interrupted", "run_time_s": None}
        status = "ok" if outcome["exit"] == 0 else "failed"
        return {"status": status, "error": outcome["error"], "run_time_s": outcome["run_time_s"]}

    def close(self) -> None:
        if self.process.stdin is not None:
            with contextlib.suppress(OSError):
                self.process.stdin.close()
        try:
            self.process.wait(timeout=KILL_GRACE_S)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
        if self.process.stdout is not None:
            self.process.stdout.close()
        self._stderr.close()


def _terminate(pid: int) -> None:
    """SIGTERM, then SIGKILL after ``KILL_GRACE_S`` (the server reaps the child)."""
    with contextlib.suppress(ProcessLookupError):
        os.kill(pid, signal.SIGTERM)

    def kill_later() -> None:
        time.sleep(KILL_GRACE_S)
        with contextlib.suppress(ProcessLookupError, PermissionError):
            os.kill(pid, signal.SIGKILL)

    threading.Thread(target=kill_later, daemon=True).start()


_local = threading.local()
_servers: list[CaseServer] = []
_servers_lock = threading.Lock()


def _server() -> CaseServer:
    """This thread's server, started (again) when there is none, it died, or the code changed.

    A server outlives a sweep: on a long-lived cluster the next sweep starts without imports.
    It ends with its worker (its stdin closes).
    """
    fingerprint = code_fingerprint()
    server: CaseServer | None = getattr(_local, "server", None)
    if server is not None and (server.fingerprint != fingerprint or not server.alive()):
        _forget(server)
        server = None
    if server is None:
        server = CaseServer(fingerprint)
        _local.server = server
        with _servers_lock:
            _servers.append(server)
    return server


def _forget(server: CaseServer) -> None:
    with _servers_lock:
        if server in _servers:
            _servers.remove(server)
    server.close()
    if getattr(_local, "server", None) is server:
        _local.server = None


def stop_servers() -> int:
    """Close every server of this process (``client.run(stop_servers)``)."""
    with _servers_lock:
        servers = list(_servers)
    for server in servers:
        _forget(server)
    return len(servers)


def server_pids() -> list[int]:
    """Process ids of this process's servers (``client.run(server_pids)``: diagnostics)."""
    with _servers_lock:
        return [s.process.pid for s in _servers]


def _stop_flag(name: str | None) -> Callable[[], bool]:
    if name is None:
        return lambda: False
    from distributed import Event

    event = Event(name)
    return event.is_set


def run_case(request: dict[str, Any]) -> dict[str, Any]:
    """The Dask task of one case.

    Parameters
    ----------
    request
        ``argv`` (the case's `platoon run` arguments), ``cwd`` (the
        client's working folder), ``run_dir`` (absolute), and ``stop_event`` (name of the Dask
        event set when the sweep is interrupted, or None).

    Returns
    -------
    dict
        ``status`` (ok | failed | interrupted), ``error``, ``summary`` (the run's summary.json
        when ok), ``run_time_s`` (`platoon run` inside its process) and ``case_wall_time_s``
        (from the request to the server to the summary read back, fork included; the server's
        own start-up, once per worker, is left out) [s].
    """
    should_stop = _stop_flag(request.get("stop_event"))
    if should_stop():
        return {"status": "interrupted", "error": "interrupted", "case_wall_time_s": 0.0}
    run_dir = Path(request["run_dir"])
    started = time.perf_counter()
    try:
        server = _server()
        started = time.perf_counter()  # the server's start-up belongs to the engine's
        outcome = server.run({**request, "log": str(run_dir / RUN_LOG)}, should_stop)
    except Exception as exc:  # the server, not the case: report it as the case's failure
        outcome = {"status": "failed", "error": str(exc), "run_time_s": None}
    if outcome["status"] == "ok":
        try:
            outcome["summary"] = json.loads((run_dir / SUMMARY).read_text())
        except (OSError, ValueError) as exc:
            outcome = {"status": "failed", "error": f"no readable {SUMMARY}: {exc}"}
    outcome["case_wall_time_s"] = time.perf_counter() - started
    return outcome


if __name__ == "__main__":
    serve()
