"""aiauv.summary against `aiauv-sim summary --format csv` of the same file."""
import csv
import io
import math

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
