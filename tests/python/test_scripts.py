"""The scripts that read runs through aiauv print what their h5py versions printed
(tests/python/oracles/README.md)."""
import os
import shutil
import subprocess
import sys

from conftest import ROOT, SIM, short_run

ORACLES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "oracles")


def run_script(path, *args):
    env = dict(os.environ, AIAUV_SIM=SIM)
    done = subprocess.run([sys.executable, path, *map(str, args)], capture_output=True, text=True,
                          env=env)
    return done.returncode, done.stdout, done.stderr


def same_as_oracle(script, *args):
    new = run_script(os.path.join(ROOT, "scripts", script), *args)
    old = run_script(os.path.join(ORACLES, script.replace(".py", "_h5py.py")), *args)
    assert new == old
    return new


def test_paper_claims_unchanged(restoring_fast_set):
    code, out, _ = same_as_oracle("paper_claims.py", restoring_fast_set, "--check")
    assert code == 0 and out.count("**yes**") == 8
    same_as_oracle("paper_claims.py", restoring_fast_set, "--table")
    same_as_oracle("paper_claims.py", restoring_fast_set, restoring_fast_set, "--markdown",
                   "--label", "a", "--label", "b")


def test_paper_claims_unreadable_run(tmp_path):
    (tmp_path / "fig2_smc.h5").write_text("not HDF5\n")
    code, out, err = run_script(os.path.join(ROOT, "scripts", "paper_claims.py"), tmp_path)
    assert code == 2 and out == ""
    assert err == f"paper_claims.py: {tmp_path / 'fig2_smc.h5'}: not an HDF5 file\n"


def test_fast_vs_reference_unchanged(work):
    ref, fast = work / "fvr_ref", work / "fvr_fast"
    ref.mkdir()
    fast.mkdir()
    for name in ("fig2_smc", "fig4_pid"):
        short_run(f"scenarios/paper/{name}.yaml", ref / f"{name}.h5")
        short_run(f"scenarios/paper/{name}_fast.yaml", fast / f"{name}_fast.h5")
    code, out, _ = same_as_oracle("fast_vs_reference.py", ref, fast)
    assert code in (0, 1) and out.count("\n") == 4
    same_as_oracle("fast_vs_reference.py", ref, fast, "--tol", "1e-12")
    shutil.copy(ref / "fig2_smc.h5", fast / "fig2_smc_fast.h5")
    code, out, _ = same_as_oracle("fast_vs_reference.py", ref, fast, "--tol", "0")
    assert "| fig2_smc |" in out and "| 0 |" in out
