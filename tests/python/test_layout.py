"""aiauv.layout: the run file's layout as the simulator declares it (aiauv-sim schema output),
the dataset keys the scripts use, and the functions the scripts share (aiauv.deviation,
aiauv.attr), checked against h5py."""
import json

import h5py
import numpy as np
import pytest

import aiauv
from conftest import run_sim, short_run


def test_the_layout_is_the_simulators(sim):
    printed = json.loads(run_sim("schema", "output").stdout)
    assert printed == aiauv.layout.LAYOUT
    assert aiauv.layout.path("time") == "/time"
    assert aiauv.layout.path("task_error", "centre_pose") == "/tasks/centre_pose/error"
    with pytest.raises(ValueError):
        aiauv.layout.path("task_error")
    with pytest.raises(ValueError):
        aiauv.layout.path("time", "centre_pose")
    entry, task = aiauv.layout.match("/tasks/a/reference_rate")
    assert entry["key"] == "task_reference_rate" and task == "a"
    assert aiauv.layout.match("/control/my_law_state") == (None, None)
    assert "status" in aiauv.layout.attribute_names("status")
    assert "scenario" in aiauv.Run.PROVENANCE_ATTRS


def test_every_dataset_of_a_run_is_in_the_layout(smc_run):
    with h5py.File(smc_run, "r") as f:
        paths = []
        f.visititems(lambda name, o: paths.append("/" + name) if isinstance(o, h5py.Dataset) else None)
        for p in paths:
            entry, task = aiauv.layout.match(p)
            assert entry is not None, p
            assert aiauv.layout.path(entry["key"], task) == p
            rank = len(entry["shape"])
            assert f[p].ndim == rank, (p, entry["shape"])


def test_datasets_by_key(smc_run):
    run = aiauv.read_run(smc_run)
    with h5py.File(smc_run, "r") as f:
        np.testing.assert_array_equal(run.dataset("task_error", "centre_pose").data,
                                      f["/tasks/centre_pose/error"][()])
        np.testing.assert_array_equal(run.dataset("thrust").data, f["/actuators/thrust"][()])
    assert run.has("thrust_required") and not run.has("task_value_plant", "centre_pose")
    with pytest.raises(KeyError):
        run.dataset("gsta_state")  # an SMC run has no GSTA states
    assert run.dataset("velocity").component_names[:6] == ["u", "v", "w", "p", "q", "r"]


def test_deviation_against_numpy(smc_run, work):
    gsta_run = short_run("scenarios/paper/fig3_gsta.yaml", work / "fig3_gsta.h5")
    ref, other = aiauv.read_run(smc_run), aiauv.read_run(gsta_run)
    d = aiauv.deviation(ref, ref)
    assert d.worst == 0.0 and d.where == "" and d.samples == ref.time.shape[0]
    d = aiauv.deviation(ref, other)
    n = min(ref.time.shape[0], other.time.shape[0])
    assert d.samples == n
    assert d.worst > 0.0
    with h5py.File(smc_run, "r") as a, h5py.File(gsta_run, "r") as b:
        worst = max(np.abs(a[f"/tasks/{t}/error"][:n] - b[f"/tasks/{t}/error"][:n]).max()
                    for t in a["/tasks"])
    assert d.worst == worst
    task, column = d.where[:-1].split("[")
    k = int(np.argmax(np.abs(ref.dataset("task_error", task).data[:n, int(column)] -
                             other.dataset("task_error", task).data[:n, int(column)])))
    assert d.time == ref.time[k]


def test_deviation_refuses_different_output_times(smc_run, work):
    out = work / "slow_output.h5"
    run_sim("run", "scenarios/paper/fig2_smc.yaml", "-o", str(out), "-q", "--set", "duration_s=1",
            "--set", "output.rate_hz=7")
    with pytest.raises(ValueError, match="different output times"):
        aiauv.deviation(aiauv.read_run(smc_run), aiauv.read_run(out))


def test_attr_converts_or_gives_none(smc_run):
    run = aiauv.read_run(smc_run)
    assert aiauv.attr(run.attrs, "status") == "completed"
    assert aiauv.attr(run.attrs, "no_such_attribute") is None
    assert aiauv.attr(run.attrs, "duration_s", float) == 2.0
    assert aiauv.attr(run.attrs, "status", float) is None  # "completed" is not a number
    group = run.groups["/tasks/centre_pose"]
    assert aiauv.attr(group, "component_names") == "x"  # a string array: its first element
