"""The cost of a control update in Python against the same controller in C++: the task-space PD
of examples/cpp_controller (the plug-in task_pd) and of examples/python/task_pd.py (py_task_pd),
each run on the same scenario; the time per control tick of the whole closed loop, whose
difference is what Python adds to an update. A benchmark, not a test:
  PYTHONPATH=build/python /usr/bin/python3 benchmarks/python_controller_update.py \
      build/tests/libtask_pd_plugin.so [repeats]
"""

import os
import statistics
import sys

import mmbench

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "../examples/python"))
import task_pd  # noqa: E402

plugin = sys.argv[1]
repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 3
mmbench.load_plugin(plugin)
task_pd.register()
scenario = os.path.join(here, "../scenarios/paper/low_dynamic.yaml")
per_tick = {}
for controller in ("task_pd", "py_task_pd", "joint_pd"):
    times = []
    for _ in range(repeats):
        r = mmbench.run(scenario, controller=controller, seed=1, overrides={"duration": 20})
        times.append(1e6 * r.wall_seconds / r.control_ticks)
    per_tick[controller] = statistics.median(times)
    rmse = r.metrics["force"]["rmse"]
    print(f"{controller:11s} {per_tick[controller]:8.1f} us per control tick (median of {repeats}; "
          f"{r.control_ticks} ticks, {r.status['state']}, force RMSE {rmse})")
print(f"Python adds {per_tick['py_task_pd'] - per_tick['task_pd']:.1f} us per control update "
      "over the same controller in C++")
