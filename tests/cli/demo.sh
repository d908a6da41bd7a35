#!/bin/sh
# strainwatch demo: the whole pipeline on the built-in bridge finds the two simulated
# zones with their degrees and grades the span; a folder holding an earlier demo is
# refused. The sanitizer build skips it (every step has its own test there).
BIN=$1
. "$(dirname "$0")/lib/harness.sh"
if [ "${SW_QUICK:-0}" = 1 ]; then
  echo "demo: skipped in the quick (sanitizer) run; its steps are tested one by one" >&2
  finish
  exit 0
fi
"$BIN" demo -o "$T/d" > "$T/out" 2> "$T/err"
check '[ $? -eq 0 ]' "demo exits 0 ($(tail -c 300 "$T/err"))"
R="$T/d/reports/yang-zhuang/span-2"
check 'grep -qx "$R/2026-11/" "$T/out" && grep -qx "$R/2026-09/" "$T/out"' "prints where the reports are"
js() { python3 -c "import json,sys; s=json.load(open(sys.argv[1])); print($2)" "$1"; }
check '[ "$(js "$R/2026-09/assessment.json" "s[\"condition\"], len(s[\"damage\"])")" = "good 0" ]' \
  "the healthy month: good, nothing located"
check '[ "$(js "$R/2026-11/assessment.json" "sorted(d[\"sensor\"] for d in s[\"damage\"])")" = "['"'"'S05'"'"', '"'"'S17'"'"']" ]' \
  "the degraded month: S05 and S17 located"
check '[ "$(js "$R/2026-11/assessment.json" "all(abs(d[\"alpha_pct\"] - {\"S05\": 15, \"S17\": 30}[d[\"sensor\"]]) <= 5 for d in s[\"damage\"])")" = True ]' \
  "their degrees within 5 points of 15 and 30 %: $(js "$R/2026-11/assessment.json" "[(d['sensor'], round(d['alpha_pct'], 1)) for d in s['damage']]")"
check '[ "$(js "$R/2026-11/assessment.json" "s[\"condition\"]")" = alert ]' "graded alert"
check '[ -s "$R/2026-11/fig-9-girder.png" ] && [ -s "$R/2026-11/fig-7-calibration-S17.pdf" ]' "its figures written"
check 'pdftotext "$R/2026-11/report.pdf" - | grep -q "S05" && pdftotext "$R/2026-11/report.pdf" - | grep -q "S17"' \
  "the degraded month's report.pdf names S05 and S17"
check 'pdftotext "$R/2026-11/report.pdf" - | grep -q "Methods"' "and has its methods section"
# the static site of the reports (issue 22): valid, links inside, both months within three clicks
python3 "$(dirname "$0")/lib/site_check.py" "$T/d/reports" en > "$T/site" 2>&1
check '[ $? -eq 0 ] && grep -q "2 span-period(s), 0 problem" "$T/site"' "the site of the demo: $(tail -3 "$T/site")"
check 'grep -q "S05 [0-9]" "$T/d/reports/index.html" && grep -q "S17 [0-9]" "$T/d/reports/index.html" && [ -s "$R/trends.svg" ] && grep -q "<svg" "$R/trends.svg"' \
  "the line index names the degraded month's findings; the span's trends as SVG"
# and in a real browser: no console message, the sort and filter work; screenshots
# kept in the build folder's test-output/site/ for a person to look at
. "$(dirname "$0")/lib/browser_check.sh"
browser_check "$T/d/reports" "$(cd "$(dirname "$BIN")" && pwd)/test-output/site"
"$BIN" -q demo -o "$T/d" 2> "$T/err"
check '[ $? -eq 73 ] && grep -q "earlier demo" "$T/err"' "a folder with an earlier demo: 73"
finish
