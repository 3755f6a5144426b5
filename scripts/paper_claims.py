#!/usr/bin/env python3
"""Numbers for the paper's claims (docs/paper-reproduction.md) from folders of study runs.

    /usr/bin/python3 scripts/paper_claims.py results/paper          # the RK4 reference set
    /usr/bin/python3 scripts/paper_claims.py results/paper/fast     # the fast set
    /usr/bin/python3 scripts/paper_claims.py results/paper_restoring/fast --check
    /usr/bin/python3 scripts/paper_claims.py results/paper/fast results/paper_restoring/fast \
        --label 'nominal set' --label 'restoring set'                 # side by side

Reads the runs written by scripts/reproduce_paper.sh (names of scenarios/paper/ or
scenarios/paper_restoring/, with or without the _fast suffix). For one folder it prints, first,
the verdict on each of the paper's eight claims of Section 5 with the criterion it was judged by
(claims() below), then one markdown table per claim. For several folders it prints one table of
the eight claims with a column per folder (verdict and key numbers; plain text for a terminal,
or markdown with --markdown; --table asks for it also for one folder):
scripts/reproduce_paper.sh prints the nominal and the restoring set this way, with --reports,
which also writes each folder's one-folder output into FOLDER/claims.md from the same reading
of the runs. A claim whose runs
are not in a folder is "not judged". Reads the runs with the package aiauv (docs/python.md:
aiauv.read_run of the datasets in DATASETS only, and aiauv.summary for every number `aiauv-sim summary` defines: the final
centre position error, the peak thrust, the required thrust, the peak joint torque, the
allocation gap and the IAE of a set-point segment), found in the build tree of the checkout or
of AIAUV_SIM, or installed (scripts/find_aiauv.py); numpy as well (Debian's /usr/bin/python3
has it). What the claims need beyond summary (angles by component, windows of time) is
computed here, once, and scripts/restoring_sensitivity.py takes it from here.

Exit codes: 0 the tables are written (whatever the verdicts, without --check); 1 with --check,
when a claim does not hold or is not judged in some folder (each such claim is named on
stderr); 2 bad arguments, a folder that holds none of the runs, an unreadable run file (named
on stderr), or no package aiauv.

Windows (set-point schedule of configs/tasks/paper_three_tasks.yaml): the centre link moves at
10 s, turns (pitch, yaw) at 60 s, the ends turn at 110 s, the run ends at 160 s.
"""
import argparse
import contextlib
import math
import os
import sys
import textwrap

import numpy as np

from find_aiauv import aiauv

DEG = 180.0 / math.pi


def read(path, datasets=None, optional=()):
    """A run file through the package's reader (every dataset, or those of `datasets` and
    `optional` as aiauv.read_run takes them), with its `summary` metrics as run.metrics."""
    run = aiauv.read_run(path, datasets, optional)
    run.metrics = aiauv.summary(path)
    return run


def load(folder, name):
    """The run NAME (or NAME_fast) of a folder with its `summary` metrics and the datasets
    of DATASETS, or None."""
    for candidate in (name, name + "_fast"):
        path = os.path.join(folder, candidate + ".h5")
        if os.path.exists(path):
            return read(path, DATASETS, OPTIONAL_DATASETS)
    return None


def window(f, t0, t1):
    return (f.time >= t0) & (f.time < t1)


def err(f, task):
    return f.dataset("task_error", task).data


def peak_thrust(f):
    """Largest |thrust| of any thruster [N] (summary's peak_thrust_n; allocation runs)."""
    return f.metrics["peak_thrust_n"]


def peak_tau(f):
    """Largest |tau_applied| component [N, N m] of an ideal-actuation run: summary's peak
    thrust and joint torque are of thrusters and joints, which ideal actuation does not use."""
    return float(np.abs(f.dataset("tau_applied").data).max())


# The datasets that load() reads of each run (aiauv.read_run's datasets; /time comes with
# every read), all that err(), peak_tau() and print_report() take from the runs; the numbers
# of `summary` come from aiauv.summary. The task errors and values of the three tasks (the
# Table 3 pairs compare all three values), the centre task's set-point and, where the
# controller has its own model, its true value.
TASKS = ("centre_pose", "front_orientation", "back_orientation")
DATASETS = (tuple(("task_error", t) for t in TASKS) + tuple(("task_value", t) for t in TASKS) +
            (("task_setpoint", "centre_pose"), "tau_applied"))
OPTIONAL_DATASETS = (("task_value_plant", "centre_pose"),)


def fmt(x, digits=3):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "–"
    return f"{x:.{digits}g}"


# The final errors of `summary` are norms per task group (centre_pose.position.final_error,
# front_orientation.final_error, ...). The claims bound every angle on its own ("every final
# angle error < 3 deg": roll, pitch and yaw of each orientation), so their angle criteria take
# the largest component of the recorded task errors at the last sample instead of a group's
# norm; the position criteria take summary's norm.
ANGLE_COLUMNS = {"centre_pose": slice(3, 6), "front_orientation": slice(None),
                 "back_orientation": slice(None)}


def final_angle_deg(f, *tasks):
    """The largest |angle error| of the tasks' orientation components at the last sample [deg]
    (the components of /tasks/<task>/error, ANGLE_COLUMNS)."""
    return float(max(np.abs(err(f, t)[-1, ANGLE_COLUMNS[t]]).max() for t in tasks) * DEG)


def final_errors(f):
    """Final centre position error [m] and the largest final angle error of all tasks [deg]."""
    return final_centre_position(f), final_angle_deg(f, *ANGLE_COLUMNS)


def final_centre_position(f):
    """||centre position error|| at the last sample [m] (summary's final_error of the group)."""
    return f.metrics["centre_pose.position.final_error"]


def segment_metric(f, group, t_s, name):
    """Summary's metric `name` of the set-point segment of a task group that starts nearest to
    t_s (the column <group>.seg<j>.<name>, j from 1): e.g. the IAE from a set-point step to the
    next."""
    count = f.metrics.get(f"{group}.segments", 0)
    if not count:
        return float("nan")
    j = min(range(1, count + 1), key=lambda k: abs(f.metrics[f"{group}.seg{k}.start_s"] - t_s))
    return f.metrics[f"{group}.seg{j}.{name}"]


# "Fulfils a task": the final error small against the set-point steps (2 m / 2.45 m of position,
# 0.3-0.6 rad of angle): 5 cm and 3 deg. The SMC's steady offset of claim 2 (the boundary
# layer against a restoring moment its g_hat does not know) has to fit in: the paper calls it
# "a small deviation" of a task that is fulfilled.
FULFIL_POS_M, FULFIL_ANG_DEG = 0.05, 3.0
# sigma_min(T) above which the exact T+ is a meaningful feasibility test: a straight Eelume
# (sigma_min = 0) cannot roll at all, so near it every controller's roll moment "needs"
# unbounded thrust.
WELL_CONDITIONED = 0.01


def fulfils_all(f, pos_m=FULFIL_POS_M, ang_deg=FULFIL_ANG_DEG):
    if f is None or f.status != "completed":
        return False
    p, a = final_errors(f)
    return p < pos_m and a < ang_deg


def mean_abs_pitch_deg(f, t0, t1):
    return float(np.abs(err(f, "centre_pose")[window(f, t0, t1), 4]).mean() * DEG)


def front_back_dev_deg(f, t0, t1):
    w = window(f, t0, t1)
    return float(max(np.abs(err(f, "front_orientation")[w]).max(),
                     np.abs(err(f, "back_orientation")[w]).max()) * DEG)


def peak_required(f):
    """Largest thrust the commanded body wrench needs through the exact T+ [N] where T is well
    conditioned (sigma_min(T) > 0.01), for ideal actuation (summary's peak_thrust_required_n);
    nan if not recorded or never well conditioned."""
    return f.metrics["peak_thrust_required_n"]


def final_front_back_deg(f):
    """The largest final angle error of the two ends [deg] (final_angle_deg)."""
    return final_angle_deg(f, "front_orientation", "back_orientation")


# The runs each claim is judged on (names without the _fast suffix).
CLAIM_RUNS = (("fig2_smc", "fig3_gsta"), ("fig2_smc", "fig3_gsta"), ("fig2_smc", "fig3_gsta"),
              ("fig4_pid", "fig2_smc"), ("fig5_fl_alloc",), ("fig6_fl_ideal",),
              ("fig7_smc_table3", "fig8_gsta_table3"),
              ("fl_table3_kp10", "fig9_fl_table3_kp200", "fl_table3_kp500"))
CLAIM_TEXTS = (
    "SMC and GSTA fulfil all tasks with inputs below 100 N (Figs. 2, 3)",
    "SMC leaves a small steady centre pitch offset that GSTA removes",
    "SMC and GSTA show transient front/back deviations when the centre turns at 60 s",
    "PID converges, with larger transients than the SMC (Fig. 4)",
    "FL with allocation tracks the position but does not follow the ends' set-points (Fig. 5)",
    "FL without allocation fulfils all tasks (Fig. 6)",
    "On the Table 3 plant SMC and GSTA still fulfil all tasks (Figs. 7, 8)",
    "FL on Table 3: no stable result at k_p = 10, tasks 2-3 missed with infeasible inputs at "
    "k_p = 200 (Fig. 9), all tasks at k_p = 500")


def claims(runs):
    """(claim, criterion, verdict, numbers) for the eight claims of the paper's Section 5, in
    order. verdict is True or False, or None when a run the claim needs is not in the folder
    (numbers then name the missing runs)."""
    r = runs.get
    out = {}

    def add(index, criterion, ok, numbers):
        out[index] = (CLAIM_TEXTS[index], criterion, bool(ok), numbers)

    smc, gsta, pid = r("fig2_smc"), r("fig3_gsta"), r("fig4_pid")
    if smc and gsta:
        ok = all(fulfils_all(f) and peak_thrust(f) < 100.0 for f in (smc, gsta))
        add(0, "completed; final centre error < 5 cm, every final angle error < 3 deg; peak thrust < 100 N",
            ok, "final %s / %s deg, peak %s / %s N" % (fmt(final_errors(smc)[1]), fmt(final_errors(gsta)[1]),
                                                   fmt(peak_thrust(smc)), fmt(peak_thrust(gsta))))
        a, b = mean_abs_pitch_deg(smc, 150.0, 160.0), mean_abs_pitch_deg(gsta, 150.0, 160.0)
        add(1, "mean \\|pitch error\\| over 150-160 s: SMC > 0.05 deg (visible at plot scale), GSTA < SMC / 10",
            a > 0.05 and b < a / 10.0, "SMC %s deg, GSTA %s deg" % (fmt(a), fmt(b)))
        d = [front_back_dev_deg(f, 60.0, 110.0) for f in (smc, gsta)]
        add(2, "largest front/back error 60-110 s > 1 deg for both, and both fulfil all tasks",
            min(d) > 1.0 and fulfils_all(smc) and fulfils_all(gsta), "%s / %s deg" % (fmt(d[0]), fmt(d[1])))
    if pid and smc:
        p_pid, p_smc = mean_abs_pitch_deg(pid, 10.0, 60.0), mean_abs_pitch_deg(smc, 10.0, 60.0)
        add(3, "PID fulfils all tasks; its mean \\|centre pitch error\\| over 10-60 s exceeds the SMC's",
            fulfils_all(pid) and p_pid > p_smc, "PID %s deg vs SMC %s deg" % (fmt(p_pid), fmt(p_smc)))
    fl5 = r("fig5_fl_alloc")
    if fl5:
        pos = final_centre_position(fl5)
        ends = final_front_back_deg(fl5)
        add(4, "completed; final centre position error < 1 cm; a final front/back error > 1 deg",
            fl5.status == "completed" and pos < 0.01 and ends > 1.0,
            "%s; position %s m, front/back %s deg" % (fl5.status, fmt(pos), fmt(ends)))
    fl6 = r("fig6_fl_ideal")
    if fl6:
        add(5, "completed; final errors < 5 cm / 3 deg",
            fulfils_all(fl6), "final %s m / %s deg" % tuple(fmt(x) for x in final_errors(fl6)))
    t7, t8 = r("fig7_smc_table3"), r("fig8_gsta_table3")
    if t7 and t8:
        add(6, "both fulfil all tasks (controller's view) with peak thrust < 100 N",
            all(fulfils_all(f) and peak_thrust(f) < 100.0 for f in (t7, t8)),
            "final %s / %s deg" % (fmt(final_errors(t7)[1]), fmt(final_errors(t8)[1])))
    k10, k200, k500 = r("fl_table3_kp10"), r("fig9_fl_table3_kp200"), r("fl_table3_kp500")
    if k10 and k200 and k500:
        fails10 = k10.status != "completed" or final_errors(k10)[1] > 10.0
        ends200, req200, req500 = final_front_back_deg(k200), peak_required(k200), peak_required(k500)
        miss200 = k200.status == "completed" and ends200 > 0.5 and req200 > 100.0
        ok500 = fulfils_all(k500) and final_front_back_deg(k500) < 0.5 and req500 <= 100.0
        add(7, "k_p = 10 failed or a final error > 10 deg; k_p = 200 completed with a final front/back "
            "error > 0.5 deg and a required thrust (exact T+, where sigma_min(T) > %g) > 100 N; "
            "k_p = 500 fulfils all tasks, front/back < 0.5 deg, required thrust <= 100 N" % WELL_CONDITIONED,
            fails10 and miss200 and ok500,
            "k_p = 10: %s (end %s s); k_p = 200: front/back %s deg, required thrust %s N; "
            "k_p = 500: front/back %s deg, required thrust %s N"
            % (k10.status, fmt(float(k10.attrs["end_time_s"]), 4), fmt(ends200), fmt(req200),
               fmt(final_front_back_deg(k500)), fmt(req500)))
    result = []
    for index, text in enumerate(CLAIM_TEXTS):
        if index in out:
            result.append(out[index])
        else:
            missing = [n for n in CLAIM_RUNS[index] if runs.get(n) is None]
            result.append((text, "", None, "no run " + ", ".join(missing)))
    return result


def verdict_word(ok):
    return {True: "yes", False: "no", None: "not judged"}[ok]


def wrap_cell(text, width):
    return textwrap.wrap(text, width) or [""]


def side_by_side(columns, labels, markdown):
    """One table of the eight claims with a column per folder: verdict and key numbers."""
    lines = []
    if markdown:
        lines.append("| claim | " + " | ".join(labels) + " |")
        lines.append("|---" * (len(labels) + 1) + "|")
        for i, text in enumerate(CLAIM_TEXTS):
            cells = ["**%s**: %s" % (verdict_word(col[i][2]), col[i][3]) for col in columns]
            lines.append(f"| {i + 1}. {text} | " + " | ".join(cells) + " |")
        return "\n".join(lines)
    # A plain-text table for a terminal: about 100 characters wide, cells wrapped.
    claim_w = 34
    cell_w = max(24, (100 - claim_w - 3 * len(labels)) // len(labels))
    rule = "-" * claim_w + "".join("-+-" + "-" * cell_w for _ in labels)
    heading = f"{'claim':<{claim_w}}" + "".join(f" | {lab:<{cell_w}}" for lab in labels)
    lines.append(heading.rstrip())
    lines.append(rule)
    for i, text in enumerate(CLAIM_TEXTS):
        cells = [wrap_cell(f"{i + 1}. {text}", claim_w)]
        cells += [wrap_cell("%s: %s" % (verdict_word(col[i][2]).upper(), col[i][3]), cell_w)
                  for col in columns]
        for row in range(max(len(c) for c in cells)):
            parts = [c[row] if row < len(c) else "" for c in cells]
            lines.append(f"{parts[0]:<{claim_w}}" +
                         "".join(f" | {p:<{cell_w}}" for p in parts[1:]).rstrip())
        lines.append(rule)
    held = ["%s: %d of %d hold" % (lab, sum(c[2] is True for c in col), len(col))
            for lab, col in zip(labels, columns)]
    lines.append("; ".join(held))
    return "\n".join(lines)


RUN_NAMES = ("fig2_smc", "fig3_gsta", "fig4_pid", "fig5_fl_alloc", "fig6_fl_ideal",
             "fig7_smc_table3", "fig8_gsta_table3", "fig9_fl_table3_kp200",
             "fl_table3_kp10", "fl_table3_kp500")


def parse_args(argv):
    parser = argparse.ArgumentParser(
        prog="paper_claims.py",
        description="The paper's eight claims of Section 5 judged on folders of study runs "
                    "(scripts/reproduce_paper.sh). One folder: the claims table and the "
                    "per-run tables. Several folders: one table of the claims with a column "
                    "per folder (verdict and key numbers).",
        epilog="Exit codes: 0 written (with --check: and every claim holds in every folder); "
               "1 with --check: a claim does not hold or cannot be judged (a run it needs is "
               "missing); 2 bad arguments or a folder without any study run.")
    parser.add_argument("folders", metavar="FOLDER", nargs="+",
                        help="a folder of study runs (results/paper/fast, ...)")
    parser.add_argument("--label", action="append", metavar="NAME",
                        help="column heading of a folder in the side-by-side table, once per "
                             "folder in order (default: the folder names)")
    parser.add_argument("--table", action="store_true",
                        help="only the side-by-side table, also for one folder (the default "
                             "for several)")
    parser.add_argument("--markdown", action="store_true",
                        help="the side-by-side table as markdown instead of plain text")
    parser.add_argument("--check", action="store_true",
                        help="exit 1 unless every claim holds in every folder")
    parser.add_argument("--reports", action="store_true",
                        help="with the side-by-side table, also write each folder's one-folder "
                             "output into FOLDER/claims.md (the runs are read once)")
    args = parser.parse_args(argv)
    if args.label is not None and len(args.label) != len(args.folders):
        parser.error(f"--label given {len(args.label)} times for {len(args.folders)} folders "
                     "(one per folder, in order)")
    return args


def load_folder(folder):
    """The study runs of a folder by name, or None when it holds none of them."""
    runs = {n: load(folder, n) for n in RUN_NAMES}
    return runs if any(runs.values()) else None


def check_status(verdicts, label):
    """0 when every claim holds, else 1 with the claims that do not on stderr."""
    failing = [(i, v) for i, v in enumerate(verdicts) if v[2] is not True]
    for i, (text, _, ok, numbers) in failing:
        print(f"paper_claims.py: {label}: claim {i + 1} {verdict_word(ok)}: {text} ({numbers})",
              file=sys.stderr)
    return 1 if failing else 0


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    loaded = []
    for folder in args.folders:
        try:
            runs = load_folder(folder)
        except aiauv.RunFileError as e:
            print(f"paper_claims.py: {e}", file=sys.stderr)
            return 2
        if runs is None:
            print(f"paper_claims.py: no study runs in {folder}", file=sys.stderr)
            return 2
        loaded.append(runs)
    labels = args.label or list(args.folders)
    if len(loaded) > 1 or args.table or args.reports:
        columns = [claims(runs) for runs in loaded]
        if args.reports:
            for folder, runs, verdicts in zip(args.folders, loaded, columns):
                with open(os.path.join(folder, "claims.md"), "w", encoding="utf-8") as out:
                    with contextlib.redirect_stdout(out):
                        print_report(runs, verdicts)
        print(side_by_side(columns, labels, args.markdown))
        if not args.check:
            return 0
        return max(check_status(col, lab) for col, lab in zip(columns, labels))
    runs = loaded[0]
    verdicts = claims(runs)
    print_report(runs, verdicts)
    return check_status(verdicts, labels[0]) if args.check else 0


def print_report(runs, verdicts):
    """The one-folder output: the claims, then the per-run tables."""
    print("### The paper's claims\n")
    print("| claim | criterion | reproduced? | numbers |")
    print("|---|---|---|---|")
    for text, criterion, ok, numbers in verdicts:
        print(f"| {text} | {criterion} | **{verdict_word(ok)}** | {numbers} |")
    print()

    print("### Per run\n")
    print("| run | status | end [s] | peak thrust [N] | peak joint torque [N m] | final centre pos. err [m] "
          "| final centre roll / pitch / yaw err [deg] | final front / back err (max) [deg] "
          "| max front/back deviation 60-110 s [deg] | max allocation gap [N, N m] |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for n, f in runs.items():
        if f is None:
            continue
        c = err(f, "centre_pose")
        fr, bk = err(f, "front_orientation"), err(f, "back_orientation")
        last = -1  # the final centre angles by component (ANGLE_COLUMNS)
        w = window(f, 60.0, 110.0)
        dev = max(np.abs(fr[w]).max(), np.abs(bk[w]).max()) * DEG if w.any() else float("nan")
        joint = f.metrics["peak_joint_torque_nm"]
        gap = f.metrics["alloc_gap_max"]
        ideal = f.attrs.get("actuation") == "ideal"
        print(f"| {n} | {f.status} | {fmt(float(f.attrs['end_time_s']), 4)} "
              f"| {'ideal: ' + fmt(peak_tau(f)) + ' (τ)' if ideal else fmt(peak_thrust(f))} "
              f"| {fmt(joint)} | {fmt(final_centre_position(f))} "
              f"| {fmt(c[last, 3] * DEG)} / {fmt(c[last, 4] * DEG)} / {fmt(c[last, 5] * DEG)} "
              f"| {fmt(final_front_back_deg(f))} "
              f"| {fmt(dev)} | {fmt(gap)} |")

    print("\n### Centre-link pitch offset (SMC boundary layer vs GSTA)\n")
    print("| run | mean |pitch error| 100-110 s [deg] | mean |pitch error| 150-160 s [deg] |")
    print("|---|---|---|")
    for n in ("fig2_smc", "fig3_gsta", "fig7_smc_table3", "fig8_gsta_table3", "fig4_pid"):
        f = runs.get(n)
        if f is None:
            continue
        c = err(f, "centre_pose")
        a = np.abs(c[window(f, 100.0, 110.0), 4]).mean() * DEG
        b = np.abs(c[window(f, 150.0, 160.0), 4]).mean() * DEG
        print(f"| {n} | {fmt(a)} | {fmt(b)} |")

    print("\n### Overshoot of the centre position step at 10 s (x: 1.41 -> 3.41 m)\n")
    print("| run | max x - 3.41 [m] | max |centre pos. err| 10-60 s [m] | IAE centre pos. 10-60 s [m s] |")
    print("|---|---|---|---|")
    for n in ("fig2_smc", "fig3_gsta", "fig4_pid", "fig6_fl_ideal"):
        f = runs.get(n)
        if f is None:
            continue
        w = window(f, 10.0, 60.0)
        x = f.dataset("task_value", "centre_pose").data[:, 0][w]
        e = np.linalg.norm(err(f, "centre_pose")[w, :3], axis=1)
        # The IAE is summary's, of the centre task's set-point segment from the step at 10 s
        # to the turn at 60 s.
        iae = segment_metric(f, "centre_pose.position", 10.0, "iae")
        print(f"| {n} | {fmt(x.max() - 3.41)} | {fmt(e.max())} | {fmt(iae)} |")

    print("\n### Table 3 plant vs Table 1 (same controller): largest difference of the task values\n")
    print("| pair | max |Δ centre position| [m] | max |Δ angles| [deg] |")
    print("|---|---|---|")
    for a, b in (("fig2_smc", "fig7_smc_table3"), ("fig3_gsta", "fig8_gsta_table3"),
                 ("fig6_fl_ideal", "fl_table3_kp10"), ("fig6_fl_ideal", "fig9_fl_table3_kp200")):
        fa, fb = runs.get(a), runs.get(b)
        if fa is None or fb is None:
            continue
        n = min(fa.time.shape[0], fb.time.shape[0])
        va = fa.dataset("task_value", "centre_pose").data[:n]
        vb = fb.dataset("task_value", "centre_pose").data[:n]
        ang = [np.abs(np.angle(np.exp(1j * (fa.dataset("task_value", t).data[:n] -
                                            fb.dataset("task_value", t).data[:n])))).max()
               for t in ("front_orientation", "back_orientation")]
        ang.append(np.abs(np.angle(np.exp(1j * (va[:, 3:] - vb[:, 3:])))).max())
        print(f"| {a} vs {b} | {fmt(float(np.abs(va[:, :3] - vb[:, :3]).max()))} | {fmt(max(ang) * DEG)} |")

    print("\n### True centre-link position (value_plant, recorded when the controller has its own model)\n")
    print("| run | true final position [m] | distance to the set-point [m] |")
    print("|---|---|---|")
    for n, f in runs.items():
        if f is None or not f.has("task_value_plant", "centre_pose"):
            continue
        p = f.dataset("task_value_plant", "centre_pose").data[-1]
        sp = f.dataset("task_setpoint", "centre_pose").data[-1]
        print(f"| {n} | {fmt(p[0], 4)}, {fmt(p[1], 4)}, {fmt(p[2], 4)} "
              f"| {fmt(float(np.linalg.norm(p[:3] - sp[:3])))} |")


if __name__ == "__main__":
    sys.exit(main())
