#!/usr/bin/env python3
"""Sensitivity of the paper's claims to the CB-CG separation (docs/paper-reproduction.md).

    /usr/bin/python3 scripts/restoring_sensitivity.py [--out DIR] [--jobs N] [--bin PATH]
                                                      [--separations-cm 0,1,2,3,4,5,6,8]
    /usr/bin/python3 scripts/restoring_sensitivity.py --kp-scan 3 [--kp 10,50,100,...]

Runs the claim-relevant fast scenarios of scenarios/paper_restoring/ (fig2_smc, fig3_gsta,
fig5_fl_alloc, fl_table3_kp10, fig9_fl_table3_kp200, fl_table3_kp500) at each separation d, in
two modes: "alike" (plant and controller model carry d: the controller knows the restoring
moments) and "plant only" (the controller's model keeps CG = CB: its g_hat is zero), by --set
overrides of robot.restoring and controller_robot. Prints one markdown table per mode (the
numbers that decide each claim) and writes every run to DIR (default results/restoring_sweep).

--kp-scan D runs feedback linearisation on the Table 3 plant with the Table 1 model (both with
the separation D cm, ideal actuation) for each k_p and prints whether the roll converges, next
to the stiffness bound k_p > (m_hat - m) g d / (Lambda_roll M_hat_roll) of
docs/paper-reproduction.md.

Reads the runs with the package aiauv (aiauv.read_run, docs/python.md; found as
scripts/find_aiauv.py says), takes the quantities the claims are judged by from
scripts/paper_claims.py, and needs numpy and PyYAML (Debian's /usr/bin/python3).
"""
import argparse
import concurrent.futures
import math
import os
import subprocess
import sys

import numpy as np
import yaml

import paper_claims
from find_aiauv import aiauv

DEG = 180.0 / math.pi
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENARIOS = ["fig2_smc", "fig3_gsta", "fig5_fl_alloc", "fl_table3_kp10", "fig9_fl_table3_kp200",
             "fl_table3_kp500"]
MODEL_FILE = {"fig2_smc": "eelume_table1", "fig3_gsta": "eelume_table1", "fig5_fl_alloc": "eelume_table1"}


def run(binary, out, name, d_m, mode):
    tag = f"{name}_d{d_m * 100:g}cm_{mode}"
    path = os.path.join(out, tag + ".h5")
    model = MODEL_FILE.get(name, "eelume_table1")
    if mode == "alike":
        controller = f"{{file: robots/{model}.yaml, restoring: {{cb_above_cg_m: {d_m:g}}}}}"
    else:
        controller = f"robots/{model}.yaml"
    cmd = [binary, "run", os.path.join(ROOT, "scenarios/paper_restoring", name + "_fast.yaml"), "-q",
           "-o", path, "--set", f"robot.restoring.cb_above_cg_m={d_m:g}",
           "--set", f"controller_robot={controller}"]
    rc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if rc.returncode not in (0, 1):
        raise RuntimeError(f"{tag}: exit {rc.returncode}: {rc.stderr.strip()}")
    return (name, d_m, mode, path)


def numbers(path):
    """The numbers of the tables; those the claims judge by are the claims' own
    (scripts/paper_claims.py: claim 2's pitch window, the ends' final angle errors)."""
    f = paper_claims.read(path)
    t = f.time
    c = f.dataset("task_error", "centre_pose").data
    late = t >= 150.0
    status = f.status
    end = float(f.attrs["end_time_s"])
    # After the ends turn (110 s) the chain is bent and T well conditioned: the largest
    # required thrust there, where summary's peak_thrust_required_n covers the whole run.
    req = np.abs(f.dataset("thrust_required").data).max(axis=1)
    bent = t >= 120.0
    return {
        "status": status if status == "completed" else f"{status} {end:.0f} s",
        "pitch_late": paper_claims.mean_abs_pitch_deg(f, 150.0, 160.0) if late.any() else float("nan"),
        "roll_max": float(np.abs(c[:, 3]).max() * DEG),
        "fb_final": paper_claims.final_front_back_deg(f),
        "req_bent": float(req[bent].max()) if bent.any() else float("nan"),
    }


def robot_mass_and_roll_inertia(path, d_m):
    """Total mass [kg] and roll inertia sum m_i (r_i^2 / 2 + d^2) [kg m^2] of a straight robot
    file (docs/robot-format.md): every link a solid cylinder of its radius_m."""
    with open(path) as f:
        links = yaml.safe_load(f)["links"]
    masses = [float(link["mass_kg"]) for link in links]
    radii = [float(link["radius_m"]) for link in links]
    return sum(masses), sum(m * (r * r / 2.0 + d_m * d_m) for m, r in zip(masses, radii))


def kp_scan(a, d_cm, gains):
    d = d_cm / 100.0
    m, _ = robot_mass_and_roll_inertia(os.path.join(ROOT, "configs/robots/eelume_table3.yaml"), d)
    m_hat, j_hat = robot_mass_and_roll_inertia(os.path.join(ROOT, "configs/robots/eelume_table1.yaml"), d)
    lam = 0.1  # roll gain of the centre-link task (configs/tasks/paper_three_tasks.yaml)
    bound = (m_hat - m) * 9.81 * d / (lam * j_hat)
    print(f"d = {d_cm:g} cm: m = {m:g} kg, m_hat = {m_hat:g} kg, M_hat_roll = {j_hat:.4g} kg m^2, "
          f"Lambda_roll = {lam:g} 1/s: bound k_p > {bound:.3g}\n")
    print("| k_p | status | final centre roll err [deg] | max centre roll err 120-160 s [deg] | "
          "final front/back err [deg] |")
    print("|---|---|---|---|---|")

    def one(kp):
        path = os.path.join(a.out, f"kpscan_d{d_cm:g}cm_kp{kp:g}.h5")
        model = f"{{file: robots/eelume_table1.yaml, restoring: {{cb_above_cg_m: {d:g}}}}}"
        cmd = [a.bin, "run", os.path.join(ROOT, "scenarios/paper_restoring/fl_table3_kp10_fast.yaml"), "-q",
               "-o", path, "--set", f"robot.restoring.cb_above_cg_m={d:g}", "--set", f"controller_robot={model}",
               "--set", f"controller.gains.k_p={kp:g}"]
        subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        f = aiauv.read_run(path)
        t = f.time
        c = f.dataset("task_error", "centre_pose").data
        st = f.status
        late = t >= 120.0
        return (kp, st if st == "completed" else f"{st} at {float(f.attrs['end_time_s']):.0f} s",
                abs(c[-1, 3]) * DEG, np.abs(c[late, 3]).max() * DEG if late.any() else float("nan"),
                paper_claims.final_front_back_deg(f))

    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        for kp, st, roll, roll_late, fb in pool.map(one, gains):
            print(f"| {kp:g} | {st} | {fmt(roll)} | {fmt(roll_late)} | {fmt(fb)} |")
    return 0


def fmt(x):
    return "–" if isinstance(x, float) and math.isnan(x) else f"{x:.3g}"


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", default=os.path.join(ROOT, "results/restoring_sweep"))
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    p.add_argument("--bin", default=os.path.join(ROOT, "build/aiauv-sim"))
    p.add_argument("--separations-cm", default="0,1,2,3,4,5,6,8")
    p.add_argument("--kp-scan", type=float, metavar="D_CM", help="k_p scan of FL on Table 3 at D cm")
    p.add_argument("--kp", default="10,30,60,90,120,150,200,300,500")
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)
    if a.kp_scan is not None:
        return kp_scan(a, a.kp_scan, [float(x) for x in a.kp.split(",")])
    seps = [float(x) / 100.0 for x in a.separations_cm.split(",")]
    jobs = [(n, d, m) for m in ("alike", "plant_only") for d in seps for n in SCENARIOS]
    results = {}
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        for name, d, mode, path in pool.map(lambda j: run(a.bin, a.out, *j), jobs):
            results[(name, d, mode)] = numbers(path)
    for mode in ("alike", "plant_only"):
        print(f"\n#### {'plant and controller model alike' if mode == 'alike' else 'plant only (controller: CG = CB)'}\n")
        print("| d [cm] | SMC pitch 150-160 s [deg] | GSTA pitch 150-160 s [deg] | FL+alloc (Fig. 5) | "
              "FL+alloc back/front final [deg] | T3 k_p=10 | T3 k_p=200 front/back final [deg] | "
              "T3 k_p=200 max roll err [deg] | T3 k_p=200 req. thrust t>120 s [N] | T3 k_p=500 | "
              "T3 k_p=500 front/back final [deg] |")
        print("|---|---|---|---|---|---|---|---|---|---|---|")
        for d in seps:
            g = lambda n: results[(n, d, mode)]
            print(f"| {d * 100:g} | {fmt(g('fig2_smc')['pitch_late'])} | {fmt(g('fig3_gsta')['pitch_late'])} "
                  f"| {g('fig5_fl_alloc')['status']} | {fmt(g('fig5_fl_alloc')['fb_final'])} "
                  f"| {g('fl_table3_kp10')['status']} | {fmt(g('fig9_fl_table3_kp200')['fb_final'])} "
                  f"| {fmt(g('fig9_fl_table3_kp200')['roll_max'])} | {fmt(g('fig9_fl_table3_kp200')['req_bent'])} "
                  f"| {g('fl_table3_kp500')['status']} | {fmt(g('fl_table3_kp500')['fb_final'])} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
