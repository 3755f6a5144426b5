#!/usr/bin/env python3
"""Runs Fig. 2 with the Python SMC (smc_law.py) and with the built-in SMC, in-process, and
prints their wall times and the largest difference of their task errors.

    PYTHONPATH=build/python /usr/bin/python3 examples/python_law/run_smc.py [--duration S]
"""
import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from find_aiauv import aiauv  # noqa: E402  (build/python or an installed aiauv)
from smc_law import PythonSmc  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=160.0, help="seconds simulated")
    args = parser.parse_args()
    overrides = {"duration_s": args.duration}
    python = aiauv.run(os.path.join(HERE, "fig2_python_smc.yaml"), set=overrides,
                       velocity_law=PythonSmc)
    builtin = aiauv.run(os.path.join(ROOT, "scenarios", "paper", "fig2_smc_fast.yaml"),
                        set=overrides)
    worst = max(float(np.max(np.abs(python[f"/tasks/{t}/error"].data -
                                     builtin[f"/tasks/{t}/error"].data)))
                for t in builtin.tasks)
    for label, r in (("python_smc", python), ("built-in smc", builtin)):
        s = r.stats
        print(f"{label:>13}: {s['status']}, {s['wall_time_s']:.3f} s wall "
              f"({s['end_time_s'] / s['wall_time_s']:.0f}x real time), "
              f"{s['rhs_evaluations']} RHS evaluations")
    print(f"largest task-error difference: {worst:.3g}")
    return 0 if python.status == "completed" else 1


if __name__ == "__main__":
    sys.exit(main())
