#!/usr/bin/env python3
"""The coupling-model validation as the paper's Fig. "verification": the mount force beyond the
arm's weight along x and y of {I}, measured by the mount F/T sensor against the predictions of
the nominal model (base accelerations from the odometry through s G_f1, and exact), from the
output of `mmbench coupling`.

    python3 scripts/plot_coupling.py DIR [--out FILE]      (default DIR/verification.png)
"""
import argparse
import csv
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


def plot(columns, out):
    """Two stacked axes, x and y force, each with the three curves."""
    fig, axes = plt.subplots(2, 1, sharex=True, figsize=(7.5, 4.8))
    for ax, axis in zip(axes, ("x", "y")):
        ax.plot(columns["t"], columns[f"measured_f{axis}"], color="black", lw=1.0, label="measured")
        ax.plot(columns["t"], columns[f"predicted_f{axis}"], color="#d55e00", lw=1.0,
                label="predicted (odometry, s G_f1)")
        ax.plot(columns["t"], columns[f"exact_f{axis}"], color="#0072b2", lw=0.8, ls="--",
                label="predicted (exact base acceleration)")
        ax.set_ylabel(f"mount force $f_{axis}$ (N)")
        ax.grid(alpha=0.3)
    axes[0].legend(loc="upper right", fontsize=8, ncol=3)
    axes[-1].set_xlabel("time $t$ (s)")
    fig.suptitle("Dynamic coupling at the arm's mount: measured and predicted")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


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
    plot(columns, out)
    print(f"plot_coupling: wrote {out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
