#!/usr/bin/env bash
# mmbench report of results/paper loaded in headless Chromium: the screenshot is not blank, the
# DOM holds a cell of table.md and a claim's verdict, and the page loads nothing from outside the
# file (no src= or href= but data: URIs and anchors in the HTML, no request in Chromium's network
# log that the page made).
#
#   report_chromium_test.sh BUILD_DIR SOURCE_DIR [PYTHON]
#
# BUILD_DIR holds mmbench; PYTHON defaults to python3. Exits 77 (ctest: skipped) without chromium,
# or when PYTHON cannot import matplotlib and numpy.
set -euo pipefail

chromium=$(command -v chromium || true)
if [[ -z $chromium ]]; then
  echo "report_chromium_test: SKIP: no chromium on the PATH (Debian's package chromium)" >&2
  exit 77
fi
source "$(dirname "$0")/test_setup.sh"

paper=$source_dir/results/paper
page=$tmp/report.html
"$build_dir/mmbench" report "$paper" --out "$page" 2>"$tmp/stderr" ||
  fail "mmbench report failed: $(cat "$tmp/stderr")"

# nothing to load: every src= and href= a data: URI or an anchor, no CSS url() or @import
outside=$(grep -oiE "(src|href)[[:space:]]*=[[:space:]]*['\"]?[^'\" >]{0,12}" "$page" |
  grep -viE "=[[:space:]]*['\"]?(data:|#)" || true)
[[ -z $outside ]] || fail "the page refers to outside resources: $outside"
! grep -qE 'url\(|@import' "$page" || fail "the page's CSS loads something"
[[ $(grep -c 'src="data:image/png;base64,' "$page") -ge $(ls "$paper"/figures/*.png | wc -l) ]] ||
  fail "not every figure of figures/ is embedded"

# headless Chromium, its own background requests off; a fresh profile
chrome() {
  timeout 120 "$chromium" --headless --no-sandbox --disable-gpu --user-data-dir="$tmp/profile" \
    --no-first-run --disable-background-networking --disable-component-update --disable-sync \
    --disable-extensions "$@" "file://$page" 2>>"$tmp/chromium.log"
}

# the DOM holds table.md's first cell of C4 and claim (a)'s verdict
chrome --log-net-log="$tmp/net.json" --dump-dom >"$tmp/dom.html" ||
  fail "chromium --dump-dom failed: $(tail -5 "$tmp/chromium.log")"
cell=$(awk -F'|' '$2 ~ /^ *C4 *$/ { gsub(/^ +| +$/, "", $3); print $3; exit }' "$paper/table.md")
[[ -n $cell ]] || fail "no row of C4 in $paper/table.md"
grep -qF "<td>$cell</td>" "$tmp/dom.html" || fail "the DOM has no table cell '$cell'"
verdict=$(sed -n '1s/ (a) .*//p' "$paper/claims.txt")
grep -qE "<td class=\"verdict [a-z]+\">$verdict</td><td>\(a\)</td>" "$tmp/dom.html" ||
  fail "the DOM has no verdict $verdict of claim (a)"

# the requests the page made (Chromium's own have no file:// isolation key)
"$python" - "$tmp/net.json" <<'PY' || fail "the page loaded something from outside the file"
import json
import sys

log = json.load(open(sys.argv[1]))
start = log["constants"]["logEventTypes"]["URL_REQUEST_START_JOB"]
for event in log["events"]:
    params = event.get("params", {})
    url = params.get("url", "")
    if event["type"] == start and "file://" in params.get("network_isolation_key", ""):
        if not url.startswith(("file:", "data:")):
            sys.exit(f"the page requested {url}")
PY

# a screenshot that is not blank: many colours, a good part of the pixels not white
chrome --screenshot="$tmp/shot.png" --window-size=1200,1600 >/dev/null ||
  fail "chromium --screenshot failed: $(tail -5 "$tmp/chromium.log")"
"$python" - "$tmp/shot.png" <<'PY' || fail "the screenshot is (nearly) blank"
import sys
import matplotlib.pyplot as plt
import numpy as np

image = plt.imread(sys.argv[1])[..., :3]
if image.shape[:2] != (1600, 1200):
    sys.exit(f"the screenshot is {image.shape[1]}x{image.shape[0]}, not 1200x1600")
colours = len(np.unique(image.reshape(-1, 3), axis=0))
inked = np.mean(image.min(axis=-1) < 0.9)
if colours < 20 or inked < 0.02 or image.std() < 0.02:
    sys.exit(f"{colours} colours, {100 * inked:.1f} % inked, std {image.std():.3f}")
PY

echo "report_chromium_test: ok"
