"""The sweep engine: many runs, each in a fresh process, on Dask distributed.

``cases`` (a run's options, checked, with an id from its resolved parameters and the code),
``spec`` (TOML specs of cases), ``engine`` (the Dask engine and resuming), ``case_process``
(the preloaded server that forks one child per case), ``results`` (the results table). It
depends on the simulation (``platoon_traci``), never the other way.
"""
