"""A controller written in Python ranked against C1-C4 on the paper's ablation: its table.md,
as `mmbench ablation` writes it, printed (docs/python.md).
Usage: PYTHONPATH=build/python /usr/bin/python3 examples/python/rank.py [--seeds N] [--out DIR]"""
import argparse
import pathlib

import mmbench
import task_pd

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--seeds", type=int, default=10, help="seeds per scenario and controller")
parser.add_argument("--out", default="out/python_rank", help="the ablation's folder")
args = parser.parse_args()

task_pd.register()  # the task-space PD in Python, as py_task_pd
mmbench.ablation(controllers=["C1", "C2", "C3", "C4", "py_task_pd"], seeds=args.seeds,
                 out=args.out, force=True)
print((pathlib.Path(args.out) / "table.md").read_text())
