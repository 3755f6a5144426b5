"""aiauv.run: a scenario loaded with overrides and run in-process (docs/python.md, "Running
scenarios"): the file equals the command line's, the GIL is released, threads agree with
serial runs, and bad input is refused as the command line refuses it."""
import os
import signal
import subprocess
import sys
import threading

import numpy as np
import pytest

import aiauv
from conftest import run_sim, scenario

# What differs between two runs of one scenario by construction: when and how it was started.
RUN_SPECIFIC_ATTRS = {"command_line", "created_utc", "wall_time_s", "cpu_time_s",
                      "real_time_factor"}


def assert_same_run(a, b):
    """Every dataset equal to the bit (NaN where NaN), every attribute but the run-specific."""
    assert sorted(a.datasets) == sorted(b.datasets)
    for path, d in a.datasets.items():
        x, y = d.data, b.datasets[path].data
        assert x.dtype == y.dtype and x.shape == y.shape, path
        if x.dtype.kind == "f":
            assert np.array_equal(x.view(np.uint64), y.view(np.uint64)), path
        else:
            assert np.array_equal(x, y), path
        assert d.attrs == b.datasets[path].attrs, path
    for key in set(a.attrs) | set(b.attrs):
        if key not in RUN_SPECIFIC_ATTRS:
            assert str(a.attrs.get(key)) == str(b.attrs.get(key)), key
    assert a.groups == b.groups


def test_in_process_file_equals_the_cli_file(sim, tmp_path):
    sets = {"duration_s": 12, "integrator.rtol": 1e-5}
    cli = tmp_path / "cli.h5"
    run_sim("run", scenario("paper", "fig2_smc_fast.yaml"), "-q", "-o", str(cli),
            "--set", "duration_s=12", "--set", "integrator.rtol=1e-05")
    mine = aiauv.run(scenario("paper", "fig2_smc_fast.yaml"), set=sets,
                     output=tmp_path / "py.h5")
    assert mine.status == "completed" and mine.output_path == str(tmp_path / "py.h5")
    assert mine.stats["rhs_evaluations"] > 0 and mine.stats["integrator"] == "cvode_bdf"
    assert_same_run(mine, aiauv.read_run(cli))
    assert "aiauv.run(" in mine.attrs["command_line"]


def test_a_vms_robot_under_rk4_equals_the_cli(sim, tmp_path):
    cli = tmp_path / "cli.h5"
    target = scenario("vms", "uvms_pid.yaml")
    sets = ["duration_s=1", "integrator={method: rk4, step_s: 0.001}"]
    run_sim("run", target, "-q", "-o", str(cli), *[a for s in sets for a in ("--set", s)])
    mine = aiauv.run(target, set=sets)
    assert mine.output_path is None  # a temporary file, read and removed
    assert_same_run(mine, aiauv.read_run(cli))


def test_the_gil_is_released_while_a_run_integrates():
    done = threading.Event()
    result = {}

    def work():
        result["run"] = aiauv.run(scenario("paper", "fig2_smc_fast.yaml"),
                                  set={"output.links": False})
        done.set()

    thread = threading.Thread(target=work)
    thread.start()
    spins = 0
    while not done.is_set():
        spins += 1  # runs only while the worker does not hold the GIL
    thread.join()
    assert result["run"].status == "completed"
    wall = result["run"].stats["wall_time_s"]
    # Held for the whole run, the GIL would let this loop run a few switch intervals (5 ms).
    assert spins > 100_000, (spins, wall)


def test_runs_in_threads_equal_serial_runs():
    jobs = [{"scenario": scenario("paper", "fig2_smc_fast.yaml"), "set": {"duration_s": 6}},
            {"scenario": scenario("paper", "fig3_gsta.yaml"),
             "set": {"duration_s": 0.5, "output.links": False}},
            {"scenario": scenario("paper", "fig2_smc_fast.yaml"),
             "set": {"duration_s": 6, "controller": "controllers/pid.yaml"}}]
    parallel = aiauv.run_many(jobs, threads=3)
    for job, p in zip(jobs, parallel):
        assert_same_run(p, aiauv.run(**job))
    assert parallel[2].attrs["run_name"] == "fig2_smc_fast [controller=pid]"


def test_a_scenario_object_runs_twice_the_same():
    sc = aiauv.load_scenario(scenario("paper", "fig2_smc_fast.yaml"), set={"duration_s": 2})
    assert sc.name == "fig2_smc_fast" and sc.num_velocities == 14 and sc.duration_s == 2
    assert sc.controller == "smc" and sc.controller_kind == "dynamic"
    assert_same_run(aiauv.run(sc), aiauv.run(sc))
    with pytest.raises(TypeError):
        aiauv.run(sc, set={"duration_s": 3})


def test_progress_is_called_and_can_stop_the_run(tmp_path):
    seen = []
    aiauv.run(scenario("paper", "fig2_smc_fast.yaml"), set={"duration_s": 2},
              progress=lambda t, t_end: seen.append((t, t_end)))
    assert len(seen) == 2 * 20 and seen[-1] == (2.0, 2.0)

    def stop(t, t_end):
        if t >= 1.0:
            raise KeyboardInterrupt

    out = tmp_path / "stopped.h5"
    with pytest.raises(KeyboardInterrupt):
        aiauv.run(scenario("paper", "fig2_smc_fast.yaml"), output=out, progress=stop)
    stopped = aiauv.read_run(out)
    assert stopped.status == "interrupted" and 1.0 <= stopped.time[-1] < 1.2
    assert stopped.attrs["interrupt_signal"] == "SIGINT"


def test_ctrl_c_ends_the_run_as_interrupted(tmp_path):
    out = tmp_path / "ctrl_c.h5"
    code = ("import sys, aiauv\n"
            f"aiauv.run({scenario('paper', 'fig2_smc.yaml')!r}, output={str(out)!r},\n"
            "          progress=lambda t, e: t > 0.3 and print('running', flush=True))\n")
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    child = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True, env=env)
    assert child.stdout.readline().strip() == "running"
    child.send_signal(signal.SIGINT)
    _, err = child.communicate(timeout=60)
    assert "KeyboardInterrupt" in err
    assert child.returncode != 0
    stopped = aiauv.read_run(out)
    assert stopped.status == "interrupted" and stopped.time[-1] < 160


def test_input_errors_name_the_key(tmp_path):
    with pytest.raises(aiauv.InputError) as e:
        aiauv.run(scenario("paper", "fig2_smc_fast.yaml"), set={"integrator.rtoll": 1e-6})
    assert e.value.key_path.startswith("integrator") and "rtoll" in str(e.value)
    with pytest.raises(aiauv.InputError):
        aiauv.run(tmp_path / "missing.yaml")
    with pytest.raises(aiauv.OutputError):
        aiauv.run(scenario("paper", "fig2_smc_fast.yaml"), set={"duration_s": 1},
                  output=tmp_path)
    with pytest.raises(TypeError):
        aiauv.run(scenario("paper", "fig2_smc_fast.yaml"), set="duration_s=1")


def test_a_failed_run_is_returned_as_the_cli_writes_it(tmp_path):
    run = aiauv.run(scenario("paper", "fig2_smc.yaml"),
                    set={"duration_s": 2, "output.links": False,
                         "initial_state": {"velocity": [0.05] + [0] * 13},
                         "divergence_guard": {"max_linear_speed_m_s": 0.01}})
    assert run.status == "failed" and run.stats["status"] == "failed"
    assert "0.01" in run.status_message or "speed" in run.status_message
