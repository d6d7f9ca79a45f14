#!/usr/bin/env python3
"""The leaderboard of an `mmbench ablation` output directory, as one figure.

    scripts/plot_leaderboard.py DIR [--out FILE] [--metric rmse]

Reads DIR/table.csv and writes FILE (default DIR/figures/leaderboard.png): one row per
controller, ordered by its mean rank over the scenarios (a cell not ranked ranks last), one
column per scenario; each cell the mean force metric (N) over the runs that finished, coloured on
a log scale, with its success rate (runs that ended ok) below. A cell in which fewer than half of
the runs finished is hatched and shows "not ranked" and its finished runs instead of a mean.
Exit codes: 0 success, 1 internal failure, 2 bad input.
"""

import argparse
import csv
import math
import pathlib
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker
    from matplotlib.colors import LogNorm
except ImportError as error:
    sys.exit(f"plot_leaderboard: {error}; install python3-matplotlib")


def read(path, metric):
    try:
        with open(path, newline="") as f:
            rows = [r for r in csv.DictReader(f) if r["metric"] == metric]
    except (OSError, KeyError, csv.Error) as error:
        print(f"plot_leaderboard: {path}: {error}", file=sys.stderr)
        sys.exit(2)
    if not rows:
        print(f"plot_leaderboard: {path}: no rows of metric {metric}", file=sys.stderr)
        sys.exit(2)
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dir", type=pathlib.Path)
    parser.add_argument("--out", type=pathlib.Path)
    parser.add_argument("--metric", default="rmse", choices=["rmse", "mae"])
    args = parser.parse_args()
    rows = read(args.dir / "table.csv", args.metric)
    scenarios = list(dict.fromkeys(r["scenario"] for r in rows))
    controllers = list(dict.fromkeys(r["controller"] for r in rows))
    cell = {(r["scenario"], r["controller"]): r for r in rows}

    # rank within each scenario: ranked cells by their mean, then the unranked
    rank = {c: 0.0 for c in controllers}
    for s in scenarios:
        key = [(cell[(s, c)]["ranked"] != "true", float(cell[(s, c)]["mean"] or "inf"), c)
               for c in controllers if (s, c) in cell]
        for position, (_, _, c) in enumerate(sorted(key), start=1):
            rank[c] += position / len(scenarios)
    order = sorted(controllers, key=lambda c: (rank[c], c))

    means = [float(r["mean"]) for r in rows if r["ranked"] == "true" and r["mean"]]
    norm = LogNorm(vmin=min(means), vmax=max(means)) if means else None
    cmap = plt.get_cmap("viridis_r")
    fig, ax = plt.subplots(figsize=(1.6 * len(scenarios) + 2.6, 0.5 * len(order) + 1.6))
    for i, c in enumerate(order):
        for j, s in enumerate(scenarios):
            r = cell.get((s, c))
            if r is None:
                continue
            rate = f"{100 * float(r['success_rate']):.0f} % ok"
            if r["ranked"] == "true":
                mean = float(r["mean"])
                ax.add_patch(plt.Rectangle((j, i), 1, 1, color=cmap(norm(mean))))
                dark = norm(mean) > 0.55
                ax.text(j + 0.5, i + 0.42, f"{mean:.3g}", ha="center", va="center", fontsize=9,
                        color="white" if dark else "black", weight="bold")
                ax.text(j + 0.5, i + 0.78, rate, ha="center", va="center", fontsize=6.5,
                        color="white" if dark else "black")
            else:
                ax.add_patch(plt.Rectangle((j, i), 1, 1, facecolor="white", hatch="///",
                                           edgecolor="grey"))
                ax.text(j + 0.5, i + 0.5, f"not ranked\n{r['n']} of {r['n_runs']} finished",
                        ha="center", va="center", fontsize=6.5)
    ax.set_xlim(0, len(scenarios))
    ax.set_ylim(len(order), 0)
    ax.set_xticks([j + 0.5 for j in range(len(scenarios))], scenarios, rotation=30, ha="right")
    ax.set_yticks([i + 0.5 for i in range(len(order))],
                  [f"{c} ({rank[c]:.1f})" for c in order])
    ax.set_title(f"force {args.metric.upper()} (N), mean over the runs that finished; "
                 "rows by mean rank (in brackets)", fontsize=9)
    if norm:
        bar = fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap=cmap), ax=ax, label="N",
                           fraction=0.04)
        plain = matplotlib.ticker.FuncFormatter(lambda x, _: f"{x:.3g}")
        bar.ax.yaxis.set_major_formatter(plain)
        bar.ax.yaxis.set_minor_formatter(plain)
    fig.tight_layout()
    out = args.out or args.dir / "figures" / "leaderboard.png"
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(out, dpi=150)
    except OSError as error:
        print(f"plot_leaderboard: cannot write {out}: {error}", file=sys.stderr)
        return 1
    print(f"plot_leaderboard: wrote {out} (rows: {', '.join(order)})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
