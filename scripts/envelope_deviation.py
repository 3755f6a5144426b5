#!/usr/bin/env python3
"""How far a run's task errors lie from a set of reference runs (docs/performance.md, "The GSTA
in fast mode").

    /usr/bin/python3 scripts/envelope_deviation.py RUN.h5 REF.h5 [REF2.h5 ...] [--tol 1e-4]

Over the output samples all runs have (same times): the largest |Δ task error| (/tasks/*/error,
m and rad) against the first reference, and the largest distance outside the envelope of all
references (per sample and component, how far the run lies below their minimum or above their
maximum; 0 inside). With one reference the two are the same. The envelope is the criterion where
the references themselves are not determined to the tolerance (the nominal paper set, whose
references move by up to 1e-3 with a ±1e-14 rad/s initial roll rate): a run meets it when it lies
within the spread of the references plus --tol. Prints one line; exit code 1 when the distance
outside the envelope exceeds --tol or a run did not complete, 2 when a file cannot be read or the
runs have different output times. Needs the package aiauv (docs/python.md) and numpy.
"""
import argparse
import sys

import numpy as np

from find_aiauv import aiauv


def task_errors(run, n):
    return {t: np.asarray(run[f"/tasks/{t}/error"].data[:n]) for t in sorted(run.tasks)}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run")
    p.add_argument("refs", nargs="+")
    p.add_argument("--tol", type=float, default=1e-4)
    a = p.parse_args()
    try:
        run = aiauv.read_run(a.run)
        refs = [aiauv.read_run(r) for r in a.refs]
    except aiauv.RunFileError as e:
        print(f"envelope_deviation.py: {e}", file=sys.stderr)
        return 2
    n = min([run.time.shape[0]] + [r.time.shape[0] for r in refs])
    for path, r in zip(a.refs, refs):
        if not np.allclose(r.time[:n], run.time[:n], rtol=0, atol=1e-9):
            print(f"envelope_deviation.py: {a.run} and {path} have different output times", file=sys.stderr)
            return 2
    mine = task_errors(run, n)
    theirs = [task_errors(r, n) for r in refs]
    worst_ref, worst_env, where, at = 0.0, 0.0, "", float("nan")
    for task, e in mine.items():
        stack = np.stack([t[task] for t in theirs])
        worst_ref = max(worst_ref, float(np.max(np.abs(e - stack[0]))))
        outside = np.maximum(np.maximum(e - stack.max(axis=0), stack.min(axis=0) - e), 0.0)
        k = np.unravel_index(np.argmax(outside), outside.shape)
        if outside[k] > worst_env or not where:
            worst_env, where, at = float(outside[k]), f"{task}[{k[1]}]", float(run.time[k[0]])
    completed = run.status == "completed" and all(r.status == "completed" for r in refs)
    print(f"{a.run}: {n} samples, vs {a.refs[0]} {worst_ref:.3g}, outside the envelope of "
          f"{len(refs)} {worst_env:.3g} ({where} at {at:g} s), status {run.status}")
    return 0 if completed and worst_env <= a.tol else 1


if __name__ == "__main__":
    sys.exit(main())
