"""The paper's studies on the sweep engine, and the `platoon` command.

This package joins the two sides the simulation layer keeps apart: it runs cases with
``platoon_traci`` (which never imports ``analysis``) and builds tables, figures and reports
with ``analysis``. The `platoon` entry point is ``studies.cli:main``.
"""
