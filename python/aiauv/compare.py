"""How far apart two runs' task errors are: the one implementation the scripts share
(fast_vs_reference.py, work_precision.py)."""
from collections import namedtuple

import numpy as np

Deviation = namedtuple("Deviation", "worst where time samples")
Deviation.__doc__ = """worst: the largest |error_ref - error_other| over every task and column
[m, rad]; where: "task[column]" of it; time: the reference's time there [s]; samples: the
samples compared (the shorter run's)."""


def deviation(ref, other, atol_s=1e-9):
    """The largest difference of the recorded task errors (`/tasks/<name>/error`, already
    wrapped) of two Runs over their common samples, tasks by name (as HDF5 lists them); the
    first largest wins. Raises ValueError when their output times differ by more than atol_s."""
    n = min(ref.time.shape[0], other.time.shape[0])
    if not np.allclose(ref.time[:n], other.time[:n], rtol=0, atol=atol_s):
        raise ValueError("the runs have different output times")
    worst, where, at = 0.0, "", float("nan")
    for task in sorted(ref.tasks):
        d = np.abs(ref.dataset("task_error", task).data[:n] -
                   other.dataset("task_error", task).data[:n])
        if d.size == 0:
            continue
        k = np.unravel_index(np.argmax(d), d.shape)
        if d[k] > worst:
            worst, where, at = float(d[k]), f"{task}[{k[1]}]", float(ref.time[k[0]])
    return Deviation(worst, where, at, n)
