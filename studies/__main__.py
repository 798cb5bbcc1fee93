"""The `platoon` command (and `python -m studies`): the CLI of ``studies.cli``, with SIGINT and
SIGTERM handled from the start, while its dependencies load (a few seconds on a busy machine)."""

from __future__ import annotations

import os
import sys

from platoon_traci import interrupts

EXIT_BROKEN_PIPE = 1
"""Exit code when the reader of our output went away (``platoon run ... | head -1``)."""


def main() -> int:
    try:
        with interrupts.handling_signals():
            from studies import cli
    except interrupts.Interrupted as exc:
        print(f"platoon: {exc} while starting; no outputs written", file=sys.stderr)
        return exc.exit_code
    try:
        return cli.main()
    except BrokenPipeError:
        # The reader closed the pipe: stop quietly, as head and grep expect of a command, and
        # keep the interpreter's final flush from raising again (Python's signal docs).
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return EXIT_BROKEN_PIPE


if __name__ == "__main__":
    sys.exit(main())
