"""Reports from a tree of run directories: top-5 curves, AUC robustness, the paper's tables (SPEC section 6).

- :mod:`~navrl.report.runs`: find and read run directories (:func:`load_runs`).
- :mod:`~navrl.report.groups`: agent x maze groups, top k by AUC, the mean curve.
- :mod:`~navrl.report.tables`: Table 1, Table 2 and a table of every run.
- :mod:`~navrl.report.takeoff`: the agent step at which a curve first holds 5 x random.
- :mod:`~navrl.report.figures`: learning curves and sorted AUC.
- :mod:`~navrl.report.make`: all of it into one directory (``navrl-report``).
"""

from navrl.report.groups import TOP_K, Group, group_runs, mean_curve
from navrl.report.make import Report, make_report
from navrl.report.runs import NoRunsError, RunError, RunRecord, load_run, load_runs

__all__ = [
    "TOP_K",
    "Group",
    "NoRunsError",
    "Report",
    "RunError",
    "RunRecord",
    "group_runs",
    "load_run",
    "load_runs",
    "make_report",
    "mean_curve",
]
