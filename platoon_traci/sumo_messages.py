"""SUMO's own messages, as the user gets them: one line naming the file and the position.

libsumo reports a load error twice: SUMO's message handler writes ``Error: ...`` lines (with
``In file '...'`` and ``At line/column L/C.`` continuation lines) to the process's stderr, and
the exception it raises carries either the same message or only ``Process Error``.
``capturing_stderr`` takes the first away from the terminal, ``one_line`` joins both.
"""

from __future__ import annotations

import contextlib
import os
import re
import sys
import tempfile
from collections.abc import Iterator

_FILE = re.compile(r"\s*In file '(?P<file>[^']*)'\s*")
_POSITION = re.compile(r"\s*At line/column (?P<line>\d+)/(?P<column>\d+)\.?\s*")
_NOISE = {"Process Error", "Quitting (on error).", "Error: Quitting (on error)."}


class Captured:
    """What was written to file descriptor 2 inside ``capturing_stderr`` (``text`` after)."""

    text = ""


@contextlib.contextmanager
def capturing_stderr() -> Iterator[Captured]:
    """Redirect file descriptor 2 (where C++ code such as libsumo writes) into a temporary
    file for the block; ``Captured.text`` holds what was written once the block ends."""
    captured = Captured()
    sys.stderr.flush()
    saved = os.dup(2)
    with tempfile.TemporaryFile(mode="w+b") as sink:
        os.dup2(sink.fileno(), 2)
        try:
            yield captured
        finally:
            sys.stderr.flush()
            os.dup2(saved, 2)
            os.close(saved)
            sink.seek(0)
            captured.text = sink.read().decode(errors="replace")


def messages(text: str) -> list[str]:
    """SUMO's messages in ``text``, each on one line, its file and position first
    (``FILE:LINE:COLUMN: message``), without SUMO's ``Error:`` prefix and its noise."""
    found: list[list[str]] = []
    for raw in text.splitlines():
        line = raw.strip()
        if not line:
            continue
        continues = raw[:1].isspace() or line.startswith(("In file", "At line/column"))
        if found and continues:
            found[-1].append(line)
        else:
            found.append([line])
    return [m for m in (_one_message(" ".join(parts)) for parts in found) if m]


def _one_message(text: str) -> str:
    text = re.sub(r"^(Error|Warning):\s*", "", text.strip())
    where = ""
    file = _FILE.search(text)
    position = _POSITION.search(text)
    if file:
        where = file["file"]
        if position:
            where += f":{position['line']}:{position['column']}"
    spans = sorted((m.span() for m in (file, position) if m), reverse=True)
    for start, end in spans:  # the later span first: the earlier one stays valid
        text = text[:start] + " " + text[end:]
    text = " ".join(text.split()).rstrip(".;: ")
    if text in _NOISE or f"{text}." in _NOISE or not (text or where):
        return ""
    return f"{where}: {text}" if where else text


def one_line(exception: BaseException, stderr_text: str = "") -> str:
    """SUMO's messages of a failed start (those it wrote to stderr, then the exception's) on
    one line, each once."""
    found = messages(stderr_text) + messages(str(exception))
    unique = list(dict.fromkeys(found))
    return "; ".join(unique) or type(exception).__name__
