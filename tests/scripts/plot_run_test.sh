#!/usr/bin/env bash
# Smoke test of scripts/plot_run.py on a short run (high_dynamic, C1, up to 4 s into contact):
# the figure is written as a PNG with a drawing in it at print resolution (300 dpi; and an SVG
# by default); a run cut short
# (as a diverged one is) and one whose time series lacks a column are drawn, the column named;
# an ablation's run is read with the ablation's resolved scenario; a folder that is not a run,
# and a run without its time series, exit 2 naming the file.
#
#   plot_run_test.sh BUILD_DIR SOURCE_DIR [PYTHON]
#
# BUILD_DIR holds mmbench; PYTHON defaults to python3. Exits 77 (ctest: skipped) when PYTHON
# cannot import matplotlib and numpy.
set -euo pipefail

source "$(dirname "$0")/test_setup.sh"
script=$source_dir/scripts/plot_run.py

"$build_dir/mmbench" run "$source_dir/scenarios/paper/high_dynamic.yaml" --controller C1 \
  --set duration=24 --out "$tmp/run" >/dev/null 2>&1 || fail "mmbench run failed"

is_png() {
  [[ -s $1 && $(head -c 8 "$1" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] ||
    fail "$1 missing, empty or not a PNG"
}
# a drawing, not a blank page: many colours and a good part of the pixels not white
drawn() {
  "$python" - "$@" <<'PY' || fail "a figure is (nearly) blank"
import sys
import matplotlib.pyplot as plt
import numpy as np

for path in sys.argv[1:]:
    image = plt.imread(path)[..., :3]
    colours = len(np.unique(image.reshape(-1, 3), axis=0))
    inked = np.mean(image.min(axis=-1) < 0.9)
    if colours < 50 or inked < 0.05 or image.std() < 0.05:
        sys.exit(f"{path}: {colours} colours, {100 * inked:.1f} % inked, std {image.std():.3f}")
PY
}

# the default: DIR/run.png and DIR/run.svg
"$python" "$script" "$tmp/run" >/dev/null || fail "plot_run.py failed"
is_png "$tmp/run/run.png"
drawn "$tmp/run/run.png"
# at print resolution: 7.5 x 11.5 in at 300 dpi
"$python" - "$tmp/run/run.png" <<'PY' || fail "run.png is not at print resolution"
import sys
import matplotlib.pyplot as plt

height, width = plt.imread(sys.argv[1]).shape[:2]
if (width, height) != (2250, 3450):
    sys.exit(f"{sys.argv[1]}: {width} x {height} pixels, not 2250 x 3450")
PY
grep -q "<svg" "$tmp/run/run.svg" || fail "run.svg is not an SVG"

# --out FILE alone: that file, in its suffix's format
"$python" "$script" "$tmp/run" --out "$tmp/figures/short.png" >/dev/null ||
  fail "plot_run.py --out failed"
is_png "$tmp/figures/short.png"
[[ ! -e $tmp/figures/short.svg ]] || fail "--out FILE.png also wrote an SVG"

# a series that ends 8 s into the 24 s, as a run that diverged there
cp -r "$tmp/run" "$tmp/cut"
head -n 1001 "$tmp/run/timeseries.csv" >"$tmp/cut/timeseries.csv"
"$python" "$script" "$tmp/cut" --out "$tmp/cut.png" >/dev/null || fail "a cut series failed"
drawn "$tmp/cut.png"

# a missing column: drawn without it, named on stderr
cp -r "$tmp/run" "$tmp/missing"
column=$(head -n 1 "$tmp/run/timeseries.csv" | tr , '\n' | grep -nx tau3 | cut -d: -f1)
cut -d, -f"$column" --complement "$tmp/run/timeseries.csv" >"$tmp/missing/timeseries.csv"
"$python" "$script" "$tmp/missing" --out "$tmp/missing.png" >/dev/null 2>"$tmp/stderr" ||
  fail "a missing column failed"
grep -q "no column tau3" "$tmp/stderr" ||
  fail "the missing column is not named: $(cat "$tmp/stderr")"
is_png "$tmp/missing.png"

# an ablation's run (its resolved scenario is the ablation's), and one without a time series
"$build_dir/mmbench" ablation "$source_dir/scenarios/paper/low_dynamic.yaml" --controllers C1 \
  --seeds 2 --timeseries first --set duration=5 --out "$tmp/ablation" >/dev/null 2>&1 ||
  fail "mmbench ablation failed"
"$python" "$script" "$tmp/ablation/runs/low_dynamic/C1/seed_1" --out "$tmp/ablation.png" \
  >/dev/null || fail "plot_run.py failed on an ablation's run"
is_png "$tmp/ablation.png"

# not a run: exit 2, the file named
expect_2() {  # expect_2 DIR FILE: plot_run.py DIR exits 2 naming FILE
  local status=0
  "$python" "$script" "$1" --out "$tmp/none.png" >/dev/null 2>"$tmp/stderr" || status=$?
  [[ $status -eq 2 ]] || fail "$1 exited $status, not 2"
  grep -qF "$2" "$tmp/stderr" || fail "$1: the message does not name $2: $(cat "$tmp/stderr")"
  [[ ! -e $tmp/none.png ]] || fail "$1: a figure was written"
}
mkdir "$tmp/empty"
expect_2 "$tmp/empty" "$tmp/empty/metrics.json"
expect_2 "$tmp/no_such_dir" "$tmp/no_such_dir"
expect_2 "$tmp/ablation/runs/low_dynamic/C1/seed_2" \
  "$tmp/ablation/runs/low_dynamic/C1/seed_2/timeseries.csv"
expect_2 "$tmp/ablation" "$tmp/ablation/metrics.json"

echo "plot_run_test: ok"
