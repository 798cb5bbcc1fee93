"""The `platoon` command (and `python -m studies`): the CLI of ``studies.cli``, with SIGINT and
SIGTERM handled from the start, while its dependencies load (a few seconds on a busy machine)."""

from __future__ import annotations

import sys

from platoon_traci import interrupts


def main() -> int:
    try:
        with interrupts.handling_signals():
            from studies import cli
    except interrupts.Interrupted as exc:
        print(f"platoon: {exc} while starting; no outputs written", file=sys.stderr)
        return exc.exit_code
    return cli.main()


if __name__ == "__main__":
    sys.exit(main())
