#!/usr/bin/env python3
"""The coupling-model validation as the paper's Fig. "verification": the mount force beyond the
arm's weight along x and y of {I}, measured by the mount F/T sensor against the predictions of
the nominal model (base accelerations from the odometry through s G_f1, and exact), from the
output of `mmbench coupling`; and beside it, net_coupling.png: the plant's net coupling in the
task-space equation against what C1 (the paper's mu_c) and C1_full feed forward.

    python3 scripts/plot_coupling.py DIR [--out FILE]      (default DIR/verification.png;
                                                            DIR/net_coupling.png beside it)
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_columns(path):
    """The CSV as a dict of float columns."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise ValueError(f"{path}: no rows")
    return {key: [float(r[key]) for r in rows] for key in rows[0]}


def plot(columns, curves, ylabel, title, out):
    """Two stacked axes, x and y force, each with the curves (column prefix, label, style)."""
    fig, axes = plt.subplots(2, 1, sharex=True, figsize=(7.5, 4.8))
    for ax, axis in zip(axes, ("x", "y")):
        for prefix, label, style in curves:
            ax.plot(columns["t"], columns[f"{prefix}_f{axis}"], label=label, **style)
        ax.set_ylabel(ylabel.format(axis=axis))
        ax.grid(alpha=0.3)
    axes[0].legend(loc="upper right", fontsize=8, ncol=3)
    axes[-1].set_xlabel("time $t$ (s)")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


MOUNT = [
    ("measured", "measured", dict(color="black", lw=1.0)),
    ("predicted", "predicted (odometry, s G_f1)", dict(color="#d55e00", lw=1.0)),
    ("exact", "predicted (exact base acceleration)", dict(color="#0072b2", lw=0.8, ls="--")),
]
TASK_SPACE = [
    ("net_true", "plant's net coupling", dict(color="black", lw=1.0)),
    ("paper_mu_c", "C1: the paper's $\\mu_c$", dict(color="#d55e00", lw=0.9)),
    ("net_predicted", "C1_full: nominal net coupling", dict(color="#0072b2", lw=0.9)),
]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dir", help="output directory of mmbench coupling")
    parser.add_argument("--out", help="figure file (default DIR/verification.png)")
    args = parser.parse_args()
    try:
        columns = read_columns(f"{args.dir}/coupling.csv")
    except (OSError, ValueError, KeyError) as e:
        print(f"plot_coupling: {e}", file=sys.stderr)
        return 2
    out = args.out or f"{args.dir}/verification.png"
    plot(columns, MOUNT, "mount force $f_{axis}$ (N)",
         "Dynamic coupling at the arm's mount: measured and predicted", out)
    net_out = os.path.join(os.path.dirname(out) or ".", "net_coupling.png")
    plot(columns, TASK_SPACE, "coupling $\\mu_{axis}$ (N)",
         "The base's coupling at the tool: the plant's, and what C1 and C1_full feed forward",
         net_out)
    print(f"plot_coupling: wrote {out}, {net_out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
