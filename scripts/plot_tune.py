#!/usr/bin/env python3
"""The search of an `mmbench tune` output directory, as one figure.

    scripts/plot_tune.py DIR [DIR ...] [--out FILE]

Reads DIR/trace.csv and DIR/tune.json and writes DIR/trace.png (or, for several directories,
FILE, default tune_traces.png beside the first): the objective of every evaluation (N, log
scale), coloured by phase (published, global CRS2, local BOBYQA), the best so far as a line, and
the published objective dashed. A point whose runs were not all ok carries the penalty and sits
above the cap's line. Exit codes: 0 success, 1 internal failure, 2 bad input.
"""

import argparse
import csv
import json
import pathlib
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as error:
    sys.exit(f"plot_tune: {error}; install python3-matplotlib")

PHASES = {"published": "black", "global": "tab:blue", "local": "tab:orange"}


def read(folder):
    try:
        meta = json.loads((folder / "tune.json").read_text())
        with open(folder / "trace.csv", newline="") as f:
            rows = list(csv.DictReader(f))
        return meta, [(r["phase"], float(r["objective"])) for r in rows]
    except (OSError, ValueError, KeyError) as error:
        print(f"plot_tune: {folder}: not a tune output ({error})", file=sys.stderr)
        sys.exit(2)


def draw(ax, meta, trace):
    best, line = float("inf"), []
    for i, (phase, value) in enumerate(trace, start=1):
        ax.scatter(i, value, s=14, color=PHASES.get(phase, "grey"), zorder=3,
                   label=phase if phase not in ax.get_legend_handles_labels()[1] else None)
        best = min(best, value)
        line.append(best)
    ax.plot(range(1, len(trace) + 1), line, color="tab:green", drawstyle="steps-post",
            label="best so far")
    ax.axhline(meta["objective"]["published"], color="black", ls="--", lw=0.8,
               label="published")
    ax.axhline(meta["objective"]["cap"], color="grey", ls=":", lw=0.8, label="cap (20 N)")
    ax.set_yscale("log")
    ax.set_xlabel("evaluation")
    ax.set_ylabel("objective (N)")
    ax.set_title(f"{meta['controller']}: {meta['objective']['published']:.3g} N published, "
                 f"{meta['objective']['tuned']:.3g} N tuned")
    ax.grid(True, which="both", alpha=0.3)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dirs", nargs="+", type=pathlib.Path)
    parser.add_argument("--out", type=pathlib.Path)
    args = parser.parse_args()
    data = [read(d) for d in args.dirs]
    columns = min(3, len(data))
    rows = (len(data) + columns - 1) // columns
    fig, axes = plt.subplots(rows, columns, figsize=(5.0 * columns, 3.6 * rows), squeeze=False)
    for ax, (meta, trace) in zip(axes.flat, data):
        draw(ax, meta, trace)
    for ax in list(axes.flat)[len(data):]:
        ax.axis("off")
    axes.flat[0].legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    out = args.out or (args.dirs[0] / "trace.png" if len(data) == 1
                       else args.dirs[0].parent / "tune_traces.png")
    try:
        fig.savefig(out, dpi=150)
    except OSError as error:
        print(f"plot_tune: cannot write {out}: {error}", file=sys.stderr)
        return 1
    print(f"plot_tune: wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
