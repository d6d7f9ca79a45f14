#!/usr/bin/python3
"""Paired differences of an ablation's controllers, seed by seed (the seeds share their base
motion and noise across controllers, so pairing removes most of the spread).

    scripts/paired_differences.py DIR [--metric force.rmse] [--pairs C1-C2,C1_full-C2,...]

For each scenario and pair A-B of DIR/summary.json: the mean of A - B over the seeds where both
runs ended ok or degraded (diverged runs are counted, never paired), its 95 % interval (Student's
t), how many seeds A is lower in, the two-sided sign-test p-value, and the seeds that a paired
t-test (5 % level, 80 % power) would need to detect a difference of 5 % of B's mean. Markdown on
stdout. Exit 2 when DIR has no summary.json or a controller or metric is not there.
"""
import argparse
import json
import math
import sys
from pathlib import Path

# Student's t, 97.5 % quantile, by degrees of freedom (1..30); beyond: the normal's
T975 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179,
        2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
        2.060, 2.056, 2.052, 2.048, 2.045, 2.042]
Z975, Z80 = 1.959964, 0.841621


def metric(run, path):
    value = run["metrics"]
    for key in path.split("."):
        value = value.get(key) if isinstance(value, dict) else None
    return value


def sign_test(k, n):
    """two-sided p of k successes in n fair trials"""
    tail = sum(math.comb(n, i) for i in range(0, min(k, n - k) + 1)) / 2 ** n
    return min(1.0, 2 * tail)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("dir")
    p.add_argument("--metric", default="force.rmse")
    p.add_argument("--pairs", default="C1-C2,C1_full-C2,C1_full-C1")
    a = p.parse_args()
    summary = Path(a.dir) / "summary.json"
    if not summary.is_file():
        print(f"{summary}: no such file (is {a.dir} an ablation's output?)", file=sys.stderr)
        return 2
    s = json.loads(summary.read_text())
    runs = {(r["scenario"], r["controller"], r["seed"]): r for r in s["runs"]}
    pairs = [tuple(x.split("-", 1)) for x in a.pairs.split(",")]
    for c in {c for pair in pairs for c in pair}:
        if c not in s["controllers"]:
            print(f"--pairs: no controller {c} in {summary}", file=sys.stderr)
            return 2
    print(f"Paired differences of {a.metric}, A - B, by seed ({summary}).\n")
    print("| scenario | A - B | mean | 95 % interval | A lower in | sign test p | "
          "seeds for 5 % | diverged A / B |")
    print("|---|---|---|---|---|---|---|---|")
    seeds = sorted({k[2] for k in runs})
    for scenario in s["scenarios"]:
        for ca, cb in pairs:
            d, base, div_a, div_b = [], [], 0, 0
            for seed in seeds:
                ra, rb = runs.get((scenario, ca, seed)), runs.get((scenario, cb, seed))
                if ra is None or rb is None:
                    continue
                da = ra["metrics"]["status"]["state"] == "diverged"
                db = rb["metrics"]["status"]["state"] == "diverged"
                div_a += da
                div_b += db
                va, vb = metric(ra, a.metric), metric(rb, a.metric)
                if da or db or va is None or vb is None:
                    continue
                d.append(va - vb)
                base.append(vb)
            n = len(d)
            if n < 2:
                print(f"| {scenario} | {ca} - {cb} | n/a | n/a | n/a | n/a | n/a | {div_a} / {div_b} |")
                continue
            mean = sum(d) / n
            sd = math.sqrt(sum((x - mean) ** 2 for x in d) / (n - 1))
            half = (T975[n - 2] if n - 1 <= len(T975) else Z975) * sd / math.sqrt(n)
            lower = sum(x < 0 for x in d)
            ties = sum(x == 0 for x in d)
            p_sign = sign_test(lower, n - ties) if n > ties else 1.0
            delta = 0.05 * abs(sum(base) / n)
            need = math.ceil(((Z975 + Z80) * sd / delta) ** 2) if delta > 0 else "n/a"
            print(f"| {scenario} | {ca} - {cb} | {mean:+.3f} | [{mean - half:+.3f}, {mean + half:+.3f}] "
                  f"| {lower} of {n} | {p_sign:.3g} | {need} | {div_a} / {div_b} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
