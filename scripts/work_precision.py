#!/usr/bin/env python3
"""Work-precision study of the integrators on the paper scenarios (docs/performance.md).

    scripts/work_precision.sh [--duration 20] [--scenarios fig2_smc,fig4_pid] [--jobs 1] ...

For every scenario NAME of scenarios/paper/, or SET/NAME of scenarios/SET/ (paper_restoring/NAME:
the restoring set; the RK4 reference files, not the _fast variants):
one reference run with RK4 at --ref-step (default 1e-5 s, ten times finer than the paper's
step), then one run per integrator setting -- RK4 at each --rk4-steps, CVODE BDF at each
--rtols (atol = rtol * --atol-ratio), sliding_mode at each --sm-steps (G every
--sm-gain-interval s; only the GSTA scenarios, the others run it as Heun's method), and each
--config LABEL=ARGS (extra `aiauv-sim run`
arguments, e.g. a controller option) -- and for each its CPU time (the run's own
`cpu_time_s` attribute: integration and output, not process start-up; the wall time is in the
table too) against its deviation:
the largest |task error - reference task error| over every task component and every output
sample the two runs share (m and rad). A run that fails (or stops early) is reported so and
plotted as a red x at its CPU time on the panel's lower edge (its deviation over the few samples
it reached says nothing).

Writes OUT/table.csv, OUT/table.md and OUT/work_precision.png (one panel per scenario, log-log;
needs matplotlib) and keeps every run's HDF5 file in OUT/runs/, so a rerun only does the runs
whose file is missing (delete OUT/runs to start again). Runs one at a time by default: CPU
times hold up when other work shares the machine better than wall times do, but runs sharing
a core's caches still slow each other a little (--jobs N trades that for speed).
Reads the runs with the package aiauv (aiauv.read_run, docs/python.md; found as
scripts/find_aiauv.py says) and needs numpy (Debian's /usr/bin/python3); aiauv-sim from --bin
(default build/).
"""
import argparse
import concurrent.futures
import csv
import os
import subprocess
import sys


from find_aiauv import aiauv

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PAPER = ["fig2_smc", "fig3_gsta", "fig4_pid", "fig5_fl_alloc", "fig6_fl_ideal",
         "fig7_smc_table3", "fig8_gsta_table3", "fig9_fl_table3_kp200", "fl_table3_kp10",
         "fl_table3_kp500"]


def floats(text):
    return [float(x) for x in text.split(",") if x.strip()]


def settings(a):
    """(label, extra run arguments) of every integrator setting, the reference first."""
    out = [("reference", ["--set", "integrator.method=rk4", "--set", f"integrator.step_s={a.ref_step:g}"])]
    for h in floats(a.rk4_steps):
        out.append((f"rk4 h={h:g}", ["--set", "integrator.method=rk4", "--set", f"integrator.step_s={h:g}"]))
    for r in floats(a.rtols):
        out.append((f"bdf rtol={r:g}", ["--set", "integrator.method=cvode_bdf",
                                        "--set", f"integrator.rtol={r:g}",
                                        "--set", f"integrator.atol={r * a.atol_ratio:g}"]))
    for h in floats(a.sm_steps):
        out.append((f"sm h={h:g}", ["--set", "integrator.method=sliding_mode",
                                    "--set", f"integrator.step_s={h:g}",
                                    "--set", f"integrator.gain_interval_s={a.sm_gain_interval:g}"]))
    for c in a.config:
        label, _, args = c.partition("=")
        if not label or not args:
            sys.exit(f"error: --config needs LABEL=ARGS, got '{c}'")
        out.append((label, args.split()))
    return out


def cpu_time(f, path):
    """The run's cpu_time_s; a run file of a build before it was recorded gives its wall time,
    with a warning (rerun it: delete the file)."""
    if "cpu_time_s" in f.attrs:
        return float(f.attrs["cpu_time_s"])
    print(f"warning: {path} has no cpu_time_s (an older build): its wall time stands in",
          file=sys.stderr)
    return float(f.attrs["wall_time_s"])


def file_label(label):
    return "".join(ch if ch.isalnum() or ch in "-." else "_" for ch in label)


def finished(path):
    """A run file that completed or failed (an interrupted one, e.g. by Ctrl-C, is redone)."""
    try:
        return aiauv.read_run(path).status in ("completed", "failed")
    except aiauv.RunFileError:  # missing, unreadable or not a run: run it (again)
        return False


def scenario_path(name):
    """scenarios/paper/NAME.yaml for NAME, scenarios/SET/NAME.yaml for SET/NAME."""
    return os.path.join(ROOT, "scenarios", name + ".yaml" if "/" in name else "paper/" + name + ".yaml")


def run(a, name, label, args, path):
    """One run unless its completed or failed file is there; returns the path."""
    if finished(path):
        return path
    cmd = [a.bin, "run", scenario_path(name), "-q",
           "--set", f"duration_s={a.duration:g}", "-o", path] + args
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode not in (0, 1):  # 1 = the run failed numerically: a result, keep it
        sys.exit(f"error: {' '.join(cmd)} exited {p.returncode}:\n{p.stderr}")
    return path


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--bin", default=os.path.join(ROOT, "build", "aiauv-sim"))
    p.add_argument("--out", default=os.path.join(ROOT, "results", "work_precision"))
    p.add_argument("--scenarios", default=",".join(PAPER),
                   help="comma-separated names of scenarios/paper/, or SET/NAME of scenarios/SET/")
    p.add_argument("--duration", type=float, default=20.0, help="simulated seconds per run (default 20)")
    p.add_argument("--ref-step", type=float, default=1e-5)
    p.add_argument("--rk4-steps", default="1e-4,2e-4,5e-4,1e-3")
    p.add_argument("--rtols", default="1e-4,1e-5,1e-6,1e-7,1e-8")
    p.add_argument("--atol-ratio", type=float, default=1e-2)
    p.add_argument("--sm-steps", default="2.5e-3,5e-3,1e-2",
                   help="sliding_mode steps [s] (GSTA scenarios only; empty: none)")
    p.add_argument("--sm-gain-interval", type=float, default=0.05)
    p.add_argument("--config", action="append", default=[],
                   help="LABEL=ARGS: one more setting, ARGS passed to aiauv-sim run (repeatable)")
    p.add_argument("--jobs", type=int, default=1)
    a = p.parse_args()
    if not os.access(a.bin, os.X_OK):
        sys.exit(f"error: no aiauv-sim at {a.bin} (build first, or --bin)")
    names = [n for n in a.scenarios.split(",") if n]
    for n in names:
        if not os.path.exists(scenario_path(n)):
            sys.exit(f"error: no scenario {os.path.relpath(scenario_path(n), ROOT)}")
    runs_dir = os.path.join(a.out, "runs")
    os.makedirs(runs_dir, exist_ok=True)
    todo = [(n, label, args, os.path.join(runs_dir, f"{file_label(n)}__{file_label(label)}.h5"))
            for n in names for label, args in settings(a)
            if "gsta" in n or not label.startswith("sm ")]
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        for f in [pool.submit(run, a, *t) for t in todo]:
            f.result()

    rows = []
    for n in names:
        ref_path = todo[[t[0] for t in todo].index(n)][3]
        ref = aiauv.read_run(ref_path)
        if ref.status != "completed":
            print(f"warning: the reference run of {n} did not complete ({ref.status})", file=sys.stderr)
        for (name, label, _, path) in todo:
            if name != n or label == "reference":
                continue
            f = aiauv.read_run(path)
            rows.append({"scenario": n, "setting": label, "status": f.status,
                         "end_time_s": float(f.attrs["end_time_s"]),
                         "wall_time_s": float(f.attrs["wall_time_s"]),
                         # CPU time: what a loaded machine does not inflate (runs of
                         # builds before it was recorded fall back to the wall time)
                         "cpu_time_s": cpu_time(f, path),
                         "deviation": aiauv.deviation(ref, f).worst})
    with open(os.path.join(a.out, "table.csv"), "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(a.out, "table.md"), "w") as fh:
        fh.write(f"Deviation: max |task error - RK4 h={a.ref_step:g} reference| over {a.duration:g} s "
                 "(m, rad); CPU and wall time of the run (s); x real time by CPU time.\n\n")
        fh.write("| scenario | setting | status | CPU s | wall s | x real time (CPU) | deviation |\n"
                 "|---|---|---|---|---|---|---|\n")
        for r in rows:
            status = r["status"] if r["status"] == "completed" else f"**{r['status']} {r['end_time_s']:g} s**"
            fh.write(f"| {r['scenario']} | {r['setting']} | {status} | {r['cpu_time_s']:.3g} | "
                     f"{r['wall_time_s']:.3g} | {r['end_time_s'] / max(r['cpu_time_s'], 1e-9):.0f} | "
                     f"{r['deviation']:.2e} |\n")
    print(open(os.path.join(a.out, "table.md")).read())
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib missing: no plot", file=sys.stderr)
        return
    cols = min(5, len(names))
    rws = (len(names) + cols - 1) // cols
    fig, axes = plt.subplots(rws, cols, figsize=(3.2 * cols, 2.8 * rws + 0.6), squeeze=False)
    for ax, n in zip(axes.flat, names):
        done = [r for r in rows if r["scenario"] == n and r["status"] == "completed"]
        # The y range of the completed runs (and the 1e-4 line); failed runs on its lower edge.
        devs = [max(r["deviation"], 1e-16) for r in done] + [1e-4]
        low, high = min(devs) / 4, max(devs) * 4
        for family, marker in (("rk4", "o-"), ("bdf", "s-"), ("sm", "^-")):
            pts = [r for r in done if r["setting"].startswith(family)]
            if pts:
                ax.loglog([r["cpu_time_s"] for r in pts], [max(r["deviation"], 1e-16) for r in pts],
                          marker, label=family, ms=4)
        for r in done:
            if not r["setting"].startswith(("rk4", "bdf", "sm")):
                ax.loglog([r["cpu_time_s"]], [max(r["deviation"], 1e-16)], "D", ms=6, label=r["setting"])
        failed = [r for r in rows if r["scenario"] == n and r["status"] != "completed"]
        if failed:
            ax.loglog([r["cpu_time_s"] for r in failed], [low * 1.3] * len(failed), "rx", ms=7,
                      label="failed")
        ax.set_ylim(low, high)
        ax.axhline(1e-4, color="grey", lw=0.8, ls="--")
        ax.set_title(n, fontsize=9)
        ax.tick_params(labelsize=7)
        ax.grid(True, which="both", lw=0.3)
    for ax in list(axes.flat)[len(names):]:
        ax.axis("off")
    axes[0][0].legend(fontsize=7)
    fig.supxlabel("CPU time of the run [s]", fontsize=9)
    fig.supylabel(f"max |task error − RK4 {a.ref_step:g} s| [m, rad]", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "work_precision.png"), dpi=110)
    print(f"wrote {a.out}/table.md, table.csv, work_precision.png")


if __name__ == "__main__":
    main()
