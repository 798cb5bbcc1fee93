"""The files runs, sweeps and reports write: their names, and the one atomic writer.

Shared by the writers (``platoon_traci``) and the readers (``analysis``); imports neither, so
either side can use it without depending on the other. The formats are in ``docs/outputs.md``.
"""
