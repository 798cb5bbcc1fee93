"""Reading results: the paper's tables and figures from run folders, and the comparison report.

Modules: ``paper`` (the paper's numbers), ``runs`` (reading run folders), ``signals`` (derived
time series), ``tables`` (Tables III-V, L-inf norms), ``figures`` (Fig. 2-4), ``report``
(``report.md`` + ``comparison.json``). Only files that runs wrote are read.
"""
