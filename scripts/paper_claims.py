#!/usr/bin/env python3
"""Numbers for the paper's claims (docs/paper-reproduction.md) from a folder of study runs.

    /usr/bin/python3 scripts/paper_claims.py results/paper          # the RK4 reference set
    /usr/bin/python3 scripts/paper_claims.py results/paper/fast     # the fast set

Reads the runs written by scripts/reproduce_paper.sh (names of scenarios/paper/, with or without
the _fast suffix) and prints one markdown table per claim. Needs h5py and numpy (Debian's
/usr/bin/python3 has them). Exit code 2 when the folder holds none of the runs.

Windows (set-point schedule of configs/tasks/paper_three_tasks.yaml): the centre link moves at
10 s, turns (pitch, yaw) at 60 s, the ends turn at 110 s, the run ends at 160 s.
"""
import glob
import math
import os
import sys

import h5py
import numpy as np

DEG = 180.0 / math.pi


def load(folder, name):
    for candidate in (name, name + "_fast"):
        path = os.path.join(folder, candidate + ".h5")
        if os.path.exists(path):
            return h5py.File(path, "r")
    return None


def attr(f, key):
    v = f.attrs.get(key)
    if isinstance(v, bytes):
        v = v.decode()
    return v


def window(f, t0, t1):
    t = f["/time"][:]
    return (t >= t0) & (t < t1)


def err(f, task):
    return f[f"/tasks/{task}/error"][:]


def peak_thrust(f):
    thrust = f["/actuators/thrust"][:]
    return float(np.abs(thrust).max()) if thrust.size else 0.0


def peak_tau(f):
    return float(np.abs(f["/control/tau_applied"][:]).max())


def fmt(x, digits=3):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "–"
    return f"{x:.{digits}g}"


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    folder = sys.argv[1]
    names = ["fig2_smc", "fig3_gsta", "fig4_pid", "fig5_fl_alloc", "fig6_fl_ideal",
             "fig7_smc_table3", "fig8_gsta_table3", "fig9_fl_table3_kp200",
             "fl_table3_kp10", "fl_table3_kp500"]
    runs = {n: load(folder, n) for n in names}
    if not any(runs.values()):
        print(f"paper_claims.py: no study runs in {folder}", file=sys.stderr)
        return 2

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
        last = -1
        w = window(f, 60.0, 110.0)
        dev = max(np.abs(fr[w]).max(), np.abs(bk[w]).max()) * DEG if w.any() else float("nan")
        joint = float(np.abs(f["/actuators/joint_torque"][:]).max())
        gap = float(np.linalg.norm(f["/control/tau_error"][:], axis=1).max())
        ideal = attr(f, "actuation") == "ideal"
        print(f"| {n} | {attr(f, 'status')} | {fmt(float(attr(f, 'end_time_s')), 4)} "
              f"| {'ideal: ' + fmt(peak_tau(f)) + ' (τ)' if ideal else fmt(peak_thrust(f))} "
              f"| {fmt(joint)} | {fmt(float(np.linalg.norm(c[last, :3])))} "
              f"| {fmt(c[last, 3] * DEG)} / {fmt(c[last, 4] * DEG)} / {fmt(c[last, 5] * DEG)} "
              f"| {fmt(max(np.abs(fr[last]).max(), np.abs(bk[last]).max()) * DEG)} "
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
        x = f["/tasks/centre_pose/value"][:, 0][w]
        e = np.linalg.norm(err(f, "centre_pose")[w, :3], axis=1)
        dt = float(np.diff(f["/time"][:2])[0])
        print(f"| {n} | {fmt(x.max() - 3.41)} | {fmt(e.max())} | {fmt(e.sum() * dt)} |")

    print("\n### Table 3 plant vs Table 1 (same controller): largest difference of the task values\n")
    print("| pair | max |Δ centre position| [m] | max |Δ angles| [deg] |")
    print("|---|---|---|")
    for a, b in (("fig2_smc", "fig7_smc_table3"), ("fig3_gsta", "fig8_gsta_table3"),
                 ("fig6_fl_ideal", "fl_table3_kp10"), ("fig6_fl_ideal", "fig9_fl_table3_kp200")):
        fa, fb = runs.get(a), runs.get(b)
        if fa is None or fb is None:
            continue
        n = min(fa["/time"].shape[0], fb["/time"].shape[0])
        va = fa["/tasks/centre_pose/value"][:n]
        vb = fb["/tasks/centre_pose/value"][:n]
        ang = [np.abs(np.angle(np.exp(1j * (fa[f"/tasks/{t}/value"][:n] - fb[f"/tasks/{t}/value"][:n])))).max()
               for t in ("front_orientation", "back_orientation")]
        ang.append(np.abs(np.angle(np.exp(1j * (va[:, 3:] - vb[:, 3:])))).max())
        print(f"| {a} vs {b} | {fmt(float(np.abs(va[:, :3] - vb[:, :3]).max()))} | {fmt(max(ang) * DEG)} |")

    print("\n### True centre-link position (value_plant, recorded when the controller has its own model)\n")
    print("| run | true final position [m] | distance to the set-point [m] |")
    print("|---|---|---|")
    for n, f in runs.items():
        if f is None or "/tasks/centre_pose/value_plant" not in f:
            continue
        p = f["/tasks/centre_pose/value_plant"][-1]
        sp = f["/tasks/centre_pose/setpoint"][-1]
        print(f"| {n} | {fmt(p[0], 4)}, {fmt(p[1], 4)}, {fmt(p[2], 4)} "
              f"| {fmt(float(np.linalg.norm(p[:3] - sp[:3])))} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
