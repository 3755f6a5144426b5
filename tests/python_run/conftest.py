"""Fixtures of the in-process run and Python-law suite (docs/python.md, "Tests"): the
simulator named by AIAUV_SIM (ctest sets it, default build/aiauv-sim) for the command-line
side of each comparison, and the example law of examples/python_law/."""
import os
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SIM = os.environ.get("AIAUV_SIM", os.path.join(ROOT, "build", "aiauv-sim"))
EXAMPLE = os.path.join(ROOT, "examples", "python_law")
sys.path.insert(0, EXAMPLE)


def scenario(*parts):
    return os.path.join(ROOT, "scenarios", *parts)


def run_sim(*args, codes=(0,)):
    done = subprocess.run([SIM, *args], cwd=ROOT, capture_output=True, text=True)
    assert done.returncode in codes, f"aiauv-sim {' '.join(args)}: exit {done.returncode}\n{done.stderr}"
    return done


@pytest.fixture(scope="package")
def sim():
    if not os.access(SIM, os.X_OK):
        pytest.fail(f"no simulator at {SIM} (set AIAUV_SIM)")
    return SIM
