#!/usr/bin/env bash
# The paper's tables regenerated in full: the ablation (2 scenarios x C1-C4 x 10 seeds) and the
# rigid-wall experiment must equal results/paper/table.md, paired.md and
# results/paper/experiment/table.md byte for byte, and check-claims must print results/paper/claims.txt, but for the git commit
# named in the provenance lines (the committed tables name the commit that made them).
# Usage: paper_tables_test.sh BIN_DIR SOURCE_DIR
set -euo pipefail
mmbench="$1/mmbench"
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

same() {  # same FILE EXPECTED: equal once the git commits are masked
  if ! diff <(sed -E 's/\(git [^)]*\)/(git *)/' "$2") <(sed -E 's/\(git [^)]*\)/(git *)/' "$1"); then
    echo "FAIL: $1 differs from $2" >&2
    exit 1
  fi
}

"$mmbench" ablation --out "$tmp/paper" --timeseries none --jobs "$(nproc)" >/dev/null 2>"$tmp/log" ||
  { cat "$tmp/log" >&2; exit 1; }
same "$tmp/paper/table.md" "$src/results/paper/table.md"
same "$tmp/paper/paired.md" "$src/results/paper/paired.md"
status=0
"$mmbench" check-claims "$tmp/paper" >"$tmp/claims.txt" || status=$?
[[ $status -le 1 ]] || { echo "FAIL: check-claims exited $status" >&2; exit 1; }
same "$tmp/claims.txt" "$src/results/paper/claims.txt"

"$mmbench" ablation "$src/scenarios/paper/experiment_rigid_wall.yaml" --controllers C1,C4 \
  --out "$tmp/experiment" --timeseries none --jobs "$(nproc)" >/dev/null 2>"$tmp/log" ||
  { cat "$tmp/log" >&2; exit 1; }
same "$tmp/experiment/table.md" "$src/results/paper/experiment/table.md"
echo "the paper's table, claims and rigid-wall experiment reproduce results/paper/"
