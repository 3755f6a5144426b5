"""The scripts that read runs through aiauv: paper_claims.py's verdicts, --check exit codes and
per-run numbers, fast_vs_reference.py's rows against the deviations computed here from
aiauv.read_run (docs/python.md, "Tests")."""
import math
import os
import shutil
import subprocess
import sys

import numpy as np

import aiauv
from conftest import ROOT, SIM, short_run

DEG = 180.0 / math.pi
SCRIPTS = os.path.join(ROOT, "scripts")


def run_script(script, *args):
    env = dict(os.environ, AIAUV_SIM=SIM)
    done = subprocess.run([sys.executable, os.path.join(SCRIPTS, script), *map(str, args)],
                          capture_output=True, text=True, env=env)
    return done.returncode, done.stdout, done.stderr


def g3(x):
    return f"{x:.3g}"


def claim_rows(out):
    """The verdict cells of the claims table of one folder, in claim order."""
    section = out.split("### The paper's claims", 1)[1].split("###", 1)[0]
    rows = [r for r in section.splitlines() if r.startswith("| ") and not r.startswith("| claim")]
    return [r.split(" | ")[2] for r in rows]


def per_run_row(out, name):
    section = out.split("### Per run", 1)[1].split("###", 1)[0]
    return next(r for r in section.splitlines() if r.startswith(f"| {name} |")).split(" | ")


def test_paper_claims_hold_on_the_restoring_set(restoring_fast_set):
    code, out, err = run_script("paper_claims.py", restoring_fast_set, "--check")
    assert code == 0, err
    assert claim_rows(out) == ["**yes**"] * 8
    # The per-run numbers are those of the run file and of summary.
    path = os.path.join(restoring_fast_set, "fig2_smc_fast.h5")
    run, metrics = aiauv.read_run(path), aiauv.summary(path)
    c = run["/tasks/centre_pose/error"].data
    row = per_run_row(out, "fig2_smc")
    assert row[1:4] == ["completed", f"{float(run.attrs['end_time_s']):.4g}",
                        g3(metrics["peak_thrust_n"])]
    assert row[4] == g3(np.abs(run["/actuators/joint_torque"].data).max())
    assert row[5] == g3(np.linalg.norm(c[-1, :3]))
    assert row[6] == " / ".join(g3(c[-1, k] * DEG) for k in (3, 4, 5))
    # A run with ideal actuation shows the peak of the applied wrench instead.
    ideal = aiauv.read_run(os.path.join(restoring_fast_set, "fig6_fl_ideal_fast.h5"))
    assert per_run_row(out, "fig6_fl_ideal")[3] == \
        f"ideal: {g3(np.abs(ideal['/control/tau_applied'].data).max())} (τ)"


def test_paper_claims_check_fails_on_a_swapped_and_partial_set(restoring_fast_set, tmp_path):
    # The GSTA's run as the SMC's and the other way round: claims 1 and 3 still hold, claim 2
    # (the SMC's pitch offset that the GSTA removes) does not; the runs of claims 4-8 are
    # missing.
    shutil.copy(os.path.join(restoring_fast_set, "fig3_gsta_fast.h5"), tmp_path / "fig2_smc.h5")
    shutil.copy(os.path.join(restoring_fast_set, "fig2_smc_fast.h5"), tmp_path / "fig3_gsta.h5")
    code, out, err = run_script("paper_claims.py", tmp_path, "--check")
    assert code == 1
    verdicts = claim_rows(out)
    assert verdicts[:3] == ["**yes**", "**no**", "**yes**"]
    assert set(verdicts[3:]) == {"**not judged**"}
    lines = err.splitlines()
    assert len(lines) == 6
    assert lines[0].startswith(f"paper_claims.py: {tmp_path}: claim 2 no: SMC leaves")
    assert all(line.startswith(f"paper_claims.py: {tmp_path}: claim {i} not judged: ")
               for i, line in zip(range(4, 9), lines[1:]))
    # Without --check the same verdicts are a report: exit code 0.
    assert run_script("paper_claims.py", tmp_path)[0] == 0


def test_paper_claims_side_by_side(restoring_fast_set, tmp_path):
    shutil.copy(os.path.join(restoring_fast_set, "fig2_smc_fast.h5"), tmp_path / "fig2_smc.h5")
    code, out, _ = run_script("paper_claims.py", restoring_fast_set, tmp_path, "--markdown",
                              "--label", "full", "--label", "one run", "--check")
    assert code == 1  # claims 1-8 are not judged in the folder with one run
    lines = out.splitlines()
    assert lines[0] == "| claim | full | one run |"
    rows = lines[2:]
    assert len(rows) == 8
    assert all(r.split(" | ")[1].startswith("**yes**: ") for r in rows)
    assert all(r.split(" | ")[2].startswith("**not judged**: no run ") for r in rows)
    code, out, _ = run_script("paper_claims.py", restoring_fast_set, "--table")
    assert code == 0 and out.splitlines()[-1] == f"{restoring_fast_set}: 8 of 8 hold"


def test_paper_claims_unreadable_run(tmp_path):
    (tmp_path / "fig2_smc.h5").write_text("not HDF5\n")
    code, out, err = run_script("paper_claims.py", tmp_path)
    assert code == 2 and out == ""
    assert err == f"paper_claims.py: {tmp_path / 'fig2_smc.h5'}: not an HDF5 file\n"


def test_paper_claims_no_runs(tmp_path):
    code, out, err = run_script("paper_claims.py", tmp_path)
    assert code == 2 and out == ""
    assert err == f"paper_claims.py: no study runs in {tmp_path}\n"


def largest_difference(ref_path, fast_path):
    """max |task error of ref - of fast| over every task and the samples both runs have."""
    ref, fast = aiauv.read_run(ref_path), aiauv.read_run(fast_path)
    n = min(ref.time.size, fast.time.size)
    return max(float(np.abs(ref[f"/tasks/{t}/error"].data[:n] -
                            fast[f"/tasks/{t}/error"].data[:n]).max()) for t in ref.tasks)


def table_rows(out):
    rows = [r.split(" | ") for r in out.splitlines()[2:]]
    return {r[0].lstrip("| "): r for r in rows}


def test_fast_vs_reference(work, failed_run):
    ref, fast = work / "fvr_ref", work / "fvr_fast"
    ref.mkdir()
    fast.mkdir()
    for name in ("fig2_smc", "fig4_pid"):
        short_run(f"scenarios/paper/{name}.yaml", ref / f"{name}.h5")
        short_run(f"scenarios/paper/{name}_fast.yaml", fast / f"{name}_fast.h5")
    (ref / "unpaired.h5").write_text("a reference without a fast run is not read\n")
    code, out, err = run_script("fast_vs_reference.py", ref, fast)
    assert code == 0, err
    assert out.splitlines()[0].endswith("| within 0.001 |")
    rows = table_rows(out)
    assert sorted(rows) == ["fig2_smc", "fig4_pid"]
    for name, row in rows.items():
        worst = largest_difference(ref / f"{name}.h5", fast / f"{name}_fast.h5")
        assert 0 < worst <= 1e-3
        r, f = aiauv.read_run(ref / f"{name}.h5"), aiauv.read_run(fast / f"{name}_fast.h5")
        assert row[1] == f"rk4 h={r.attrs['integrator_step_s']:g}"
        assert row[2] == f"{f.attrs['integrator']} rtol={f.attrs['integrator_rtol']:g}"
        assert row[3:5] == [f"completed {r.attrs['end_time_s']:g} s",
                            f"completed {f.attrs['end_time_s']:g} s"]
        assert row[5] == g3(worst)
        assert row[7] == "yes |"

    # A tolerance below the differences: every row "no", exit code 1.
    code, out, _ = run_script("fast_vs_reference.py", ref, fast, "--tol", "1e-12")
    assert code == 1
    assert all(r[7] == "**no** |" for r in table_rows(out).values())

    # The reference itself as the fast run: no difference.
    shutil.copy(ref / "fig2_smc.h5", fast / "fig2_smc_fast.h5")
    code, out, _ = run_script("fast_vs_reference.py", ref, fast, "--tol", "0")
    row = table_rows(out)["fig2_smc"]
    assert row[5] == "0" and row[7] == "yes |"

    # A fast run that failed at once against a completed reference: "no" whatever --tol.
    shutil.copy(failed_run, fast / "fig2_smc_fast.h5")
    code, out, _ = run_script("fast_vs_reference.py", ref, fast, "--tol", "1e9")
    assert code == 1
    row = table_rows(out)["fig2_smc"]
    assert row[4] == "failed 0 s" and row[7] == "**no** |"
    assert table_rows(out)["fig4_pid"][7] == "yes |"


def test_fast_vs_reference_errors(tmp_path):
    code, out, err = run_script("fast_vs_reference.py", tmp_path, tmp_path)
    assert code == 2 and out == ""
    assert err == f"fast_vs_reference.py: no reference/fast pairs in {tmp_path} and {tmp_path}\n"
    (tmp_path / "fig2_smc.h5").write_text("not HDF5\n")
    (tmp_path / "fig2_smc_fast.h5").write_text("not HDF5\n")
    code, out, err = run_script("fast_vs_reference.py", tmp_path, tmp_path)
    assert code == 2 and out == ""
    assert err == f"fast_vs_reference.py: {tmp_path / 'fig2_smc.h5'}: not an HDF5 file\n"


def test_paper_claims_reads_its_datasets_only_and_reports_as_from_whole_runs(
        restoring_fast_set, monkeypatch, capsys):
    sys.path.insert(0, SCRIPTS)
    try:
        import paper_claims
    finally:
        sys.path.remove(SCRIPTS)
    read = paper_claims.read
    seen = []

    def recording(path, datasets=None, optional=()):
        run = read(path, datasets, optional)
        seen.append(run)
        return run

    monkeypatch.setattr(paper_claims, "read", recording)
    assert paper_claims.main([str(restoring_fast_set)]) == 0
    subset = capsys.readouterr().out
    assert len(seen) == 10
    for run in seen:
        assert "/velocity" in run.file_datasets and "/velocity" not in run.datasets
        assert "/tasks/back_orientation/value" in run.datasets
    # The same report from runs read whole.
    monkeypatch.setattr(paper_claims, "read", lambda path, datasets=None, optional=(): read(path))
    assert paper_claims.main([str(restoring_fast_set)]) == 0
    assert capsys.readouterr().out == subset
    assert "### True centre-link position" in subset and "| fig7_smc_table3 | " in subset
