#!/usr/bin/env bash
# report_browser_test.sh: renders report.html in headless chromium and checks the rendered DOM,
# the console and a screenshot.
#   report_browser_test.sh SAMPLE_EXE OUT_DIR     (SAMPLE_EXE writes OUT_DIR/report.html)
#   report_browser_test.sh --html FILE OUT_DIR    (an existing report, e.g. of a real batch)
# Exit 0 pass, 1 fail, 77 skipped (no chromium).
set -uo pipefail

chromium_bin=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$chromium_bin" ]; then
  echo "report_browser_test: chromium not installed: skipped (apt-get install chromium)"
  exit 77
fi

if [ "${1:-}" = "--html" ]; then
  html=$(realpath "$2")
  out=$3
  mkdir -p "$out"
else
  sample=$1
  out=$2
  rm -rf "$out"
  mkdir -p "$out"
  "$sample" "$out/batch" || { echo "FAIL: $sample did not write the report"; exit 1; }
  html=$(realpath "$out/batch/report.html")
fi
[ -s "$html" ] || { echo "FAIL: $html missing or empty"; exit 1; }

profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
flags=(--headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking
       --disable-component-update --disable-sync --disable-dev-shm-usage --user-data-dir="$profile"
       --enable-logging=stderr --v=0)

fail=0
# the rendered DOM: every chart is there
timeout 120 "$chromium_bin" "${flags[@]}" --dump-dom "file://$html" >"$out/dom.html" 2>"$out/dom.log"
for id in fall-rate slips model-health cone-health comparisons return-maps fall-sites strobe; do
  if ! grep -q "<section id=\"$id\"" "$out/dom.html"; then
    echo "FAIL: section #$id not in the rendered DOM"
    fail=1
  fi
done
# self-contained: nothing in the rendered page points outside it
if grep -qiE "https?://|<script[^>]* src=|<link[ >]" "$out/dom.html"; then
  echo "FAIL: the rendered page refers to something outside it:"
  grep -oiE ".{0,40}(https?://|<script[^>]* src=|<link[ >]).{0,40}" "$out/dom.html" | head -5
  fail=1
fi
n_svg=$(grep -o "<svg" "$out/dom.html" | wc -l)
echo "rendered DOM: $(wc -c <"$out/dom.html") bytes, $n_svg svg elements"
[ "$n_svg" -ge 6 ] || { echo "FAIL: only $n_svg svg elements rendered"; fail=1; }

# the screenshot at laptop width
timeout 120 "$chromium_bin" "${flags[@]}" --hide-scrollbars --window-size=1280,4000 \
  --screenshot="$out/report.png" "file://$html" >"$out/shot.log" 2>&1
if [ ! -s "$out/report.png" ]; then
  echo "FAIL: no screenshot"
  fail=1
else
  echo "screenshot: $out/report.png ($(wc -c <"$out/report.png") bytes)"
fi

# console messages (the page has no script: any console message is a problem, e.g. a failed load)
if grep -h "CONSOLE" "$out/dom.log" "$out/shot.log"; then
  echo "FAIL: console messages above"
  fail=1
fi
# the page must not try to load anything from the network
if grep -hiE "net::ERR|Failed to load resource" "$out/dom.log" "$out/shot.log"; then
  echo "FAIL: the page tried to load something"
  fail=1
fi
[ $fail -eq 0 ] && echo "report_browser_test: passed"
exit $fail
