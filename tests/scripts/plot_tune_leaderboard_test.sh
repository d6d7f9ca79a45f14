#!/usr/bin/env bash
# scripts/plot_tune.py and scripts/plot_leaderboard.py on hand-made inputs: a tuning's trace
# drawn as a PNG with a drawing in it; a leaderboard whose rows follow the mean rank worked by
# hand (a cell not ranked ranks last in its scenario); folders that are not such outputs exit 2.
#
#   plot_tune_leaderboard_test.sh BUILD_DIR SOURCE_DIR [PYTHON]
set -euo pipefail

source "$(dirname "$0")/test_setup.sh"

mkdir -p "$tmp/tune"
cat >"$tmp/tune/tune.json" <<'JSON'
{"controller": "C4", "objective": {"published": 8.0, "tuned": 1.2, "cap": 20.0}}
JSON
cat >"$tmp/tune/trace.csv" <<'CSV'
evaluation,phase,"task_control.K_d[0,1,2]",objective,ok,degraded,lost,runs
1,published,200,8.0,1,1,0,2
2,global,300,30,0,0,2,2
3,global,900,1.5,2,0,0,2
4,local,950,1.2,2,0,0,2
CSV
"$python" "$source_dir/scripts/plot_tune.py" "$tmp/tune" >/dev/null || fail "plot_tune.py failed"
[[ $(head -c 8 "$tmp/tune/trace.png" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] ||
  fail "trace.png is not a PNG"

# in s: D 0.4, A 0.5, B 1.0, C 1.8 rank 1-4; in t: D 0.9, C 1.0, B 2.0 rank 1-3 and A, the
# lowest mean (0.5) but 1 of 3 runs finished, not ranked, 4th. Mean ranks: D 1, A 3, B 3,
# C 3: D, then A, B, C by name
mkdir -p "$tmp/ablation"
{
  echo "scenario,controller,metric,mean,std,ci95,n,n_diverged,n_degraded,n_missing,improvement_pct,n_runs,n_ok,n_failed,success_rate,success_low,success_high,ranked"
  for row in s,A,0.5,3,true t,A,0.5,1,false s,B,1.0,3,true t,B,2.0,3,true s,C,1.8,3,true \
    t,C,1.0,3,true s,D,0.4,3,true t,D,0.9,3,true; do
    IFS=, read -r s c mean n ranked <<<"$row"
    echo "$s,$c,rmse,$mean,0.1,0.1,$n,0,0,0,0,3,$n,0,1,0.4,1,$ranked"
  done
} >"$tmp/ablation/table.csv"
out=$("$python" "$source_dir/scripts/plot_leaderboard.py" "$tmp/ablation") ||
  fail "plot_leaderboard.py failed"
[[ $out == *"(rows: D, A, B, C)" ]] || fail "rows not by mean rank: $out"
[[ -s $tmp/ablation/figures/leaderboard.png ]] || fail "no leaderboard.png"
"$python" - "$tmp/ablation/figures/leaderboard.png" "$tmp/tune/trace.png" <<'PY' ||
import sys
import matplotlib.pyplot as plt
import numpy as np

for path in sys.argv[1:]:
    image = plt.imread(path)
    if len(np.unique(image.reshape(-1, image.shape[-1]), axis=0)) < 100:
        sys.exit(f"{path} is (nearly) blank")
PY
  fail "a figure is blank"

for script in plot_tune.py plot_leaderboard.py; do
  set +e
  "$python" "$source_dir/scripts/$script" "$tmp/no_such_dir" 2>/dev/null
  code=$?
  set -e
  [[ $code -eq 2 ]] || fail "$script on a missing folder exits $code, not 2"
done
echo "plot_tune_leaderboard_test: ok"
