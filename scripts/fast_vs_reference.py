#!/usr/bin/env python3
"""How far each fast run is from its RK4 reference run (docs/paper-reproduction.md, Fast variants).

    /usr/bin/python3 scripts/fast_vs_reference.py results/paper            # fast in results/paper/fast
    /usr/bin/python3 scripts/fast_vs_reference.py REF_DIR FAST_DIR [--tol 1e-3]

For every NAME.h5 in REF_DIR with a NAME_fast.h5 in FAST_DIR: the largest difference of the task
errors (/tasks/*/error, m and rad) over the samples both runs have (same output
times), where it occurs, and the integrator of each. Exit code 1 when a pair differs by more than
--tol (default 1e-3), or when one run completed and the other did not; 2 when no pair is found.
Two runs that both fail (an unstable controller) are compared over the samples both have: their
failure times may differ (an unstable state reaches a singularity or overflows at a time that
depends on the integrator), which the table shows.
A file that cannot be read is named on stderr, exit code 2. Reads the runs with the package
aiauv (docs/python.md; found as scripts/find_aiauv.py says) and needs numpy (Debian's
/usr/bin/python3).
"""
import argparse
import glob
import math
import os
import sys


from find_aiauv import aiauv


def integrator(f):
    m = f.attrs.get("integrator")
    if m == "rk4":
        return f"rk4 h={float(f.attrs['integrator_step_s']):g}"
    return f"{m} rtol={float(f.attrs['integrator_rtol']):g}"


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("ref")
    p.add_argument("fast", nargs="?")
    p.add_argument("--tol", type=float, default=1e-3)
    a = p.parse_args()
    fast_dir = a.fast or os.path.join(a.ref, "fast")
    rows, bad = [], False
    for ref_path in sorted(glob.glob(os.path.join(a.ref, "*.h5"))):
        name = os.path.basename(ref_path)[:-3]
        fast_path = os.path.join(fast_dir, name + "_fast.h5")
        if name.endswith("_fast") or not os.path.exists(fast_path):
            continue
        try:
            ref, fast = aiauv.read_run(ref_path), aiauv.read_run(fast_path)
        except aiauv.RunFileError as e:
            print(f"fast_vs_reference.py: {e}", file=sys.stderr)
            return 2
        worst, where, at, _ = aiauv.deviation(ref, fast)
        ends = (float(ref.attrs["end_time_s"]), float(fast.attrs["end_time_s"]))
        same_end = math.isclose(ends[0], ends[1], abs_tol=0.1)
        both_failed = ref.status != "completed" and fast.status != "completed"
        ok = worst <= a.tol and (same_end or both_failed)
        bad |= not ok
        rows.append(f"| {name} | {integrator(ref)} | {integrator(fast)} | {ref.status} {ends[0]:g} s "
                    f"| {fast.status} {ends[1]:g} s | {worst:.3g} | {where} at {at:g} s "
                    f"| {'yes' if ok else '**no**'} |")
    if not rows:
        print(f"fast_vs_reference.py: no reference/fast pairs in {a.ref} and {fast_dir}", file=sys.stderr)
        return 2
    print(f"| run | reference | fast | reference end | fast end | max \\|Δ task error\\| [m, rad] | where | within {a.tol:g} |")
    print("|---|---|---|---|---|---|---|---|")
    print("\n".join(rows))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
