#!/usr/bin/env bash
# scripts/paired_differences.py on a hand-made summary: C1 against C2 over seeds 1-3, with
# d = -0.2, -0.1, -0.3 N, and a diverged C1 run at seed 4 counted but not paired: mean -0.2,
# 95 % interval -0.2 +- 4.303 x 0.1 / sqrt(3), 3 of 3 lower, sign test p = 2 / 2^3, and
# ((1.960 + 0.842) x 0.1 / (0.05 x 1.2))^2 = 21.8 -> 22 seeds for a 5 % difference.
# A folder without summary.json exits 2. Usage: paired_differences_test.sh SOURCE_DIR PYTHON
set -euo pipefail
src=$1
python=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$python" - "$tmp/summary.json" <<'PY'
import json, sys
runs = []
def add(controller, seed, rmse, state="ok"):
    m = {"status": {"state": state}, "force": {"rmse": rmse}}
    runs.append({"scenario": "s", "controller": controller, "seed": seed, "metrics": m})
for seed, (a, b) in enumerate([(1.0, 1.2), (1.1, 1.2), (0.9, 1.2)], start=1):
    add("C1", seed, a)
    add("C2", seed, b)
add("C1", 4, None, "diverged")
add("C2", 4, 1.2)
json.dump({"scenarios": ["s"], "controllers": ["C2", "C1"], "runs": runs}, open(sys.argv[1], "w"))
PY
out=$("$python" "$src/scripts/paired_differences.py" "$tmp" --pairs C1-C2)
expected="| s | C1 - C2 | -0.200 | [-0.448, +0.048] | 3 of 3 | 0.25 | 22 | 1 / 0 |"
grep -qF -- "$expected" <<<"$out" || { echo "FAIL: expected $expected in"; echo "$out"; exit 1; } >&2
status=0
"$python" "$src/scripts/paired_differences.py" "$tmp/none" 2>/dev/null || status=$?
[[ $status -eq 2 ]] || { echo "FAIL: a folder without summary.json exited $status, not 2" >&2; exit 1; }
status=0
"$python" "$src/scripts/paired_differences.py" "$tmp" --pairs C9-C2 2>/dev/null || status=$?
[[ $status -eq 2 ]] || { echo "FAIL: an unknown controller exited $status, not 2" >&2; exit 1; }
echo "paired differences as computed by hand"
