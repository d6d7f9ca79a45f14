#!/usr/bin/env bash
# Smoke test of scripts/plot_sweep.py on a tiny two-axis sweep with diverging runs: every line
# plot and heat map is written as a PNG with a drawing in it, and a directory that is not a
# sweep's output is an error.
#
#   plot_sweep_test.sh BUILD_DIR SOURCE_DIR [PYTHON]
#
# BUILD_DIR holds mmbench; PYTHON defaults to python3. Exits 77 (ctest: skipped) when PYTHON
# cannot import matplotlib and numpy.
set -euo pipefail

source "$(dirname "$0")/test_setup.sh"
script=$source_dir/scripts/plot_sweep.py

# 2 x 2 grid points x 2 controllers x 2 seeds, up to the first second of contact; the stiff
# wall's runs diverge
cat >"$tmp/plot.yaml" <<YAML
name: plot
scenario: $source_dir/scenarios/paper/low_dynamic.yaml
controllers: [C1, C4]
seeds: 2
set: [duration=21, physics.timestep=0.004]
axes:
  - {key: wall.stiffness, values: [1000, 1e7]}
  - {key: base.motion.forward_speed, values: [0.1, 0.2]}
YAML
"$build_dir/mmbench" sweep "$tmp/plot.yaml" --out "$tmp/sweep" >/dev/null 2>&1 ||
  fail "mmbench sweep failed"
grep -q ",diverged," "$tmp/sweep/summary.csv" || fail "no run diverged"

"$python" "$script" "$tmp/sweep" || fail "plot_sweep.py failed"
plots=()
for metric in force.rmse force.mae force.sse motion.wipe_rmse; do
  plots+=("${metric}_vs_wall.stiffness" "${metric}_vs_base.motion.forward_speed"
    "${metric}_heatmap")
done
for stem in "${plots[@]}"; do
  png=$tmp/sweep/plots/$stem.png
  [[ -s $png ]] || fail "$png missing or empty"
  [[ $(head -c 8 "$png" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] ||
    fail "$png is not a PNG"
done
(($(ls "$tmp/sweep/plots" | wc -l) == ${#plots[@]})) || fail "other files in plots/"
# a drawing, not a blank page: many distinct colours
"$python" - "$tmp"/sweep/plots/*.png <<'PY' || fail "a plot is (nearly) blank"
import sys
import matplotlib.pyplot as plt
import numpy as np

for path in sys.argv[1:]:
    image = plt.imread(path)
    colours = len(np.unique(image.reshape(-1, image.shape[-1]), axis=0))
    if colours < 100:
        sys.exit(f"{path}: {colours} colours")
PY

# a directory that is not a sweep's output
"$python" "$script" "$tmp/no_such_dir" 2>/dev/null && fail "a missing directory exits 0"
[[ $? -eq 2 ]] || fail "a missing directory does not exit 2"

echo "plot_sweep_test: ok"
