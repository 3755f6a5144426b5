"""aiauv.summary against `aiauv-sim summary --format csv` of the same file."""
import csv
import io
import math

import numpy as np

import aiauv
from conftest import run_sim


def cli_summary(path, *options):
    text = run_sim("summary", path, "--format", "csv", *options).stdout
    rows = list(csv.reader(io.StringIO(text)))
    assert len(rows) == 2, text
    return dict(zip(rows[0], rows[1]))


def as_cell(value):
    """A value as summary's CSV writes it: %.10g, an empty cell for NaN."""
    if isinstance(value, float):
        return "" if math.isnan(value) else "%.10g" % value
    return str(value)


def check_same(path, **options):
    got = aiauv.summary(path, **options)
    flags = []
    for key, value in options.items():
        flags += ["--" + key.replace("_", "-").replace("steady-window-s", "ss-window"), str(value)]
    want = cli_summary(path, *flags)
    assert list(got) == list(want)  # every column, in the CSV's order
    for name, cell in want.items():
        assert as_cell(got[name]) == cell, name
    return got


def test_every_column_equals_the_cli(smc_run):
    got = check_same(smc_run)
    assert got["status"] == "completed" and got["samples"] == 41
    assert isinstance(got["peak_thrust_n"], float) and got["peak_thrust_n"] > 0
    assert got["set:duration_s"] == "2"


def test_options_reach_the_metrics(smc_run):
    wide = check_same(smc_run, settle_band=0.5)
    narrow = aiauv.summary(smc_run)
    assert wide["centre_pose.position.seg1.band"] > narrow["centre_pose.position.seg1.band"]


def test_a_failed_run(failed_run):
    got = check_same(failed_run)
    assert got["status"] == "failed" and got["status_message"].startswith("divergence guard")


def test_metrics_recomputed_from_the_arrays(smc_run):
    """A few metrics recomputed with numpy from read_run's arrays (docs/cli.md, "Run metrics",
    "Task metrics"), so that a binding that mixed up columns or values would show."""
    got = aiauv.summary(smc_run)
    run = aiauv.read_run(smc_run)
    thrust = np.abs(run["/actuators/thrust"].data)
    k, i = np.unravel_index(np.argmax(thrust), thrust.shape)
    assert got["peak_thrust_n"] == thrust[k, i]
    assert got["peak_thruster"] == run["/actuators/thrust"].component_names[i]
    assert got["thrust_limit_n"] == run["/model/thrust_limits"].data.reshape(-1)[i]
    e = run["/tasks/centre_pose/error"].data[-1]
    assert math.isclose(got["centre_pose.position.final_error"], np.linalg.norm(e[:3]),
                        rel_tol=1e-12)
    assert math.isclose(got["centre_pose.orientation.final_error"], np.linalg.norm(e[3:]),
                        rel_tol=1e-12)
    for task in ("front_orientation", "back_orientation"):
        last = run[f"/tasks/{task}/error"].data[-1]
        assert math.isclose(got[f"{task}.final_error"], np.linalg.norm(last), rel_tol=1e-12)
    assert math.isclose(got["final_error_m"], np.linalg.norm(e[:3]), rel_tol=1e-12)
    angles = [np.linalg.norm(e[3:])] + [np.linalg.norm(run[f"/tasks/{t}/error"].data[-1])
                                        for t in ("front_orientation", "back_orientation")]
    assert math.isclose(got["final_error_rad"], max(angles), rel_tol=1e-12)
    assert got["samples"] == run.time.shape[0]
