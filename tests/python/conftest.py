"""Fixtures of the aiauv pytest suite (docs/python.md, "Tests"): the simulator named by
AIAUV_SIM (ctest sets it, default build/aiauv-sim) and the runs it writes once per pytest run."""
import os
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SIM = os.environ.get("AIAUV_SIM", os.path.join(ROOT, "build", "aiauv-sim"))


def run_sim(*args, check_codes=(0,)):
    done = subprocess.run([SIM, *args], cwd=ROOT, capture_output=True, text=True)
    assert done.returncode in check_codes, f"aiauv-sim {' '.join(args)}: exit {done.returncode}\n{done.stderr}"
    return done


def short_run(scenario, out, *extra, codes=(0,)):
    """The regression tests' short run of a scenario (scripts/paper_short_run.sh), 2 s."""
    done = subprocess.run(["bash", os.path.join(ROOT, "scripts", "paper_short_run.sh"), SIM,
                           os.path.join(ROOT, scenario), str(out)], cwd=ROOT,
                          capture_output=True, text=True)
    assert done.returncode in codes, done.stderr
    return str(out)


@pytest.fixture(scope="package")
def sim():
    if not os.access(SIM, os.X_OK):
        pytest.fail(f"no simulator at {SIM} (set AIAUV_SIM)")
    return SIM


@pytest.fixture(scope="package")
def work(tmp_path_factory):
    return tmp_path_factory.mktemp("aiauv")


@pytest.fixture(scope="package")
def smc_run(sim, work):
    return short_run("scenarios/paper/fig2_smc.yaml", work / "fig2_smc.h5")


@pytest.fixture(scope="package")
def failed_run(sim, work):
    """fig2_smc started at 0.05 m/s surge, stopped by a divergence guard of 0.01 m/s at once:
    status failed, exit code 1."""
    out = work / "failed.h5"
    run_sim("run", "scenarios/paper/fig2_smc.yaml", "-o", str(out), "-q",
            "--set", "duration_s=2", "--set", "output.links=false",
            "--set", "initial_state={velocity: [0.05, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]}",
            "--set", "divergence_guard={max_linear_speed_m_s: 0.01}", check_codes=(1,))
    return str(out)


@pytest.fixture(scope="package")
def restoring_fast_set(sim, work):
    """The fast variants of scenarios/paper_restoring/ at full length, two at a time."""
    folder = work / "restoring_fast"
    folder.mkdir()
    scenarios = sorted(f for f in os.listdir(os.path.join(ROOT, "scenarios", "paper_restoring"))
                       if f.endswith("_fast.yaml"))
    pending = list(scenarios)
    running = []
    while pending or running:
        while pending and len(running) < 2:
            name = pending.pop(0)
            out = folder / name.replace(".yaml", ".h5")
            running.append(subprocess.Popen(
                [SIM, "run", os.path.join("scenarios", "paper_restoring", name), "-o", str(out),
                 "-q", "--set", "output.links=false"], cwd=ROOT, stderr=subprocess.PIPE))
        p = running.pop(0)
        p.wait()
        assert p.returncode in (0, 1), p.stderr.read()
    return folder
