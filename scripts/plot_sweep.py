#!/usr/bin/env python3
"""Figures of a sweep's summary table (aiauv-sim sweep; DIR/summary.csv, docs/sweeps.md).

  plot_sweep.py box CSV --by COLUMN [--tolerance M] [-o FIG.png]
      per value of COLUMN (e.g. set:controller): the success rate (completed and the centre
      link's final position error below --tolerance, default 0.02 m), box plots of the final
      task errors and of the peak thrust.
  plot_sweep.py heatmap CSV --x COLUMN --y COLUMN --z METRIC [-o FIG.png]
      a grid study's metric over two axes (e.g. the SMC's phi against its gain K).

Needs matplotlib only (Debian python3-matplotlib); the CSV is read with the csv module.
"""
import argparse
import csv
import math
import os
import re
import sys


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


def label(value):
    """A short label: a file reference by its stem, a list by its first element."""
    if value.endswith(".yaml"):
        return os.path.splitext(os.path.basename(value))[0]
    m = re.match(r"^\[\s*([^,\]]+)", value)
    return m.group(1) + ", ..." if m else value


def sort_key(value):
    m = re.match(r"^\[?\s*([-+0-9.eE]+)", value)
    return (0, float(m.group(1)), value) if m else (1, 0.0, value)


def box(args, plt):
    rows = read(args.csv)
    if not rows or args.by not in rows[0]:
        sys.exit(f"plot_sweep: {args.csv} has no column {args.by!r}")
    groups = sorted({r[args.by] for r in rows}, key=sort_key)
    error_columns = [c for c in rows[0] if c.endswith(".final_error") and ".seg" not in c]
    fig, axes = plt.subplots(1, 2 + len(error_columns), figsize=(3.2 * (2 + len(error_columns)), 3.6))
    names = [label(g) for g in groups]
    rates = []
    for g in groups:
        sel = [r for r in rows if r[args.by] == g]
        ok = [r for r in sel if r["status"] == "completed" and
              number(r.get("centre_pose.position.final_error")) < args.tolerance]
        rates.append(100.0 * len(ok) / len(sel))
    axes[0].bar(names, rates, color="tab:green")
    axes[0].set_ylim(0, 100)
    axes[0].set_title(f"success (final error < {args.tolerance} m) [%]", fontsize=9)
    panels = [(c, c.replace(".final_error", "") + " final ‖e‖") for c in error_columns]
    panels.append(("peak_thrust_n", "peak |f| [N]"))
    for ax, (column, title) in zip(axes[1:], panels):
        data = [[number(r[column]) for r in rows if r[args.by] == g and r["status"] == "completed"
                 and not math.isnan(number(r[column]))] for g in groups]
        ax.boxplot([d if d else [math.nan] for d in data], labels=names)
        if column != "peak_thrust_n" and any(v > 0 for d in data for v in d):
            ax.set_yscale("log")
        ax.set_title(title, fontsize=9)
    for ax in axes:
        ax.tick_params(axis="x", labelrotation=30, labelsize=8)
    counts = ", ".join(f"{label(g)} {sum(r[args.by] == g for r in rows)}" for g in groups)
    fig.suptitle(f"{os.path.basename(os.path.dirname(os.path.abspath(args.csv)))}: cases per group {counts}",
                 fontsize=9)
    fig.tight_layout()
    return fig


def heatmap(args, plt):
    rows = read(args.csv)
    for c in (args.x, args.y, args.z):
        if not rows or c not in rows[0]:
            sys.exit(f"plot_sweep: {args.csv} has no column {c!r}")
    xs = sorted({r[args.x] for r in rows}, key=sort_key)
    ys = sorted({r[args.y] for r in rows}, key=sort_key)
    grid = [[math.nan] * len(xs) for _ in ys]
    for r in rows:
        grid[ys.index(r[args.y])][xs.index(r[args.x])] = number(r[args.z]) if r["status"] == "completed" else math.nan
    fig, ax = plt.subplots(figsize=(1.2 * len(xs) + 2.5, 0.8 * len(ys) + 1.8))
    im = ax.imshow(grid, origin="lower", cmap="viridis", aspect="auto")
    ax.set_xticks(range(len(xs)), [label(x) for x in xs])
    ax.set_yticks(range(len(ys)), [label(y) for y in ys])
    ax.set_xlabel(args.x)
    ax.set_ylabel(args.y)
    for i, row in enumerate(grid):
        for j, v in enumerate(row):
            ax.text(j, i, "failed" if math.isnan(v) else f"{v:.3g}", ha="center", va="center",
                    color="white", fontsize=8)
    fig.colorbar(im, ax=ax, label=args.z)
    fig.tight_layout()
    return fig


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="kind", required=True)
    b = sub.add_parser("box")
    b.add_argument("csv")
    b.add_argument("--by", required=True)
    b.add_argument("--tolerance", type=float, default=0.02)
    b.add_argument("-o", "--output")
    h = sub.add_parser("heatmap")
    h.add_argument("csv")
    h.add_argument("--x", required=True)
    h.add_argument("--y", required=True)
    h.add_argument("--z", required=True)
    h.add_argument("-o", "--output")
    args = p.parse_args()
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig = box(args, plt) if args.kind == "box" else heatmap(args, plt)
    out = args.output or os.path.splitext(args.csv)[0] + f"_{args.kind}.png"
    fig.savefig(out, dpi=120)
    print(f"plot_sweep: {out}")


if __name__ == "__main__":
    main()
