#!/bin/sh
# strainwatch report: every figure of a span's report from a simulated, calibrated
# period — the PNGs exist and are pictures (many colours), the PDFs embed their fonts
# and carry their labels, the degradation map and calibration name the located
# sensor, the folder appears complete (no temporary left), a rerun gives the same
# bytes, bad requests exit with the documented codes.
BIN=$1
. "$(dirname "$0")/lib/harness.sh"
"$BIN" -q simulate -o "$T/base" --period 2026-09 --passages 12 --seed 1 > /dev/null 2>&1 || bad "simulate baseline"
"$BIN" -q simulate -o "$T/dam" --period 2026-11 --passages 12 --seed 3 \
  --damage span=2,x=4.3,length=1,alpha=0.3 > /dev/null 2>&1 || bad "simulate degraded"
"$BIN" -q ingest -a "$T/a.db" "$T/base" "$T/dam" > /dev/null 2>&1 || bad "ingest"
"$BIN" -q calibrate -a "$T/a.db" --baseline 2026-09 > /dev/null 2>&1 || bad "calibrate"
# a record of november whose channels are all flat: rejected, and named with its reason in the report
flat_record "$T/dam" "$T/flat"
"$BIN" -q ingest -a "$T/a.db" "$T/flat" > /dev/null 2>&1
"$BIN" -q assess -a "$T/a.db" --period 2026-09 -o "$T/base.json" 2> /dev/null || bad "assess the baseline"

export SOURCE_DATE_EPOCH=1765000000
"$BIN" -q report -a "$T/a.db" --period 2026-11 -o "$T/out" > "$T/paths" 2> "$T/err"
check '[ $? -eq 0 ]' "report exits 0 ($(head -c 300 "$T/err"))"
D="$T/out/yang-zhuang/span-2/2026-11"
for f in fig-1-strain-history fig-2-spectrum fig-3-deflection fig-4-strain-envelope fig-5-degradation \
  fig-6-strain-modes fig-7-calibration-S05 fig-8-trends; do
  check '[ -s "$D/$f.png" ] && [ -s "$D/$f.pdf" ]' "$f: PNG and PDF written"
  check '[ "$(identify -format "%w %h %k" "$D/$f.png")" != "" ] && [ "$(identify -format %k "$D/$f.png")" -gt 50 ]' \
    "$f.png is a picture ($(identify -format "%wx%h, %k colours" "$D/$f.png" 2> /dev/null))"
  check '! pdffonts "$D/$f.pdf" | tail -n +3 | grep -qv " yes "' "$f.pdf: every font embedded"
  check 'grep -qx "$D/$f.png" "$T/paths"' "$f.png printed on stdout"
done
check '[ "$(identify -format "%wx%h" "$D/fig-9-girder.png")" = 1600x1000 ] && [ "$(identify -format %k "$D/fig-9-girder.png")" -gt 1000 ]' \
  "the 3-D girder: 1600x1000, $(identify -format %k "$D/fig-9-girder.png") colours"
check 'pdftotext "$D/fig-5-degradation.pdf" - | grep -q "S05"' "the degradation map names S05"
check 'pdftotext "$D/report.pdf" - | grep -q "flat.csv: .*sensors usable"' "the report names the rejected record and why"
check 'pdftotext "$D/fig-5-degradation.pdf" - | grep -q "Position along the span"' "its axis label is text in the PDF"
check 'pdftotext "$D/fig-7-calibration-S05.pdf" - | grep -q "α = "' "the calibration figure gives the estimate"
check '[ "$(ls "$D" | grep -c "^fig-7-")" = 2 ]' "one calibration figure per finding (S05 only)"
check 'python3 -c "import json,sys; s=json.load(open(sys.argv[1])); assert s[\"span\"] == 2 and s[\"damage\"][0][\"sensor\"] == \"S05\"" "$D/assessment.json"' \
  "assessment.json is the span's assessment"
check '[ -z "$(ls "$T/out/yang-zhuang/span-2" | grep -v "^2026-11$")" ]' "no temporary folder left"
# the line overview: every span's latest condition, with the path of its report
I="$T/out/yang-zhuang"
check 'python3 -c "import json,sys,os; d=json.load(open(sys.argv[1])); s=d[\"spans\"]; assert d[\"bridge\"] == \"yang-zhuang\" and [x[\"span\"] for x in s] == [2] and s[0][\"period\"] == \"2026-11\" and s[0][\"condition\"] in (\"watch\", \"alert\") and os.path.exists(os.path.join(os.path.dirname(sys.argv[1]), s[0][\"report\"]))" "$I/index.json"' \
  "index.json: span 2's latest period and condition, its report path exists"
check 'pdftotext "$I/index.pdf" - | grep -q "S05" && pdftotext "$I/index.pdf" - | grep -qE "alert|watch"' \
  "index.pdf names the condition and the finding"
check 'grep -qx "$I/index.pdf" "$T/paths"' "index paths printed"
cp "$I/index.pdf" "$T/index1.pdf"
# the same bytes again (PDF dates from SOURCE_DATE_EPOCH)
cp -r "$D" "$T/first"
"$BIN" -q report -a "$T/a.db" --period 2026-11 -o "$T/out" > /dev/null 2>&1
check 'diff -r "$T/first" "$D" > /dev/null && cmp -s "$T/index1.pdf" "$I/index.pdf"' "a rerun writes the same bytes (index too)"
check '[ -z "$(ls "$T/out/yang-zhuang/span-2" | grep -v "^2026-11$")" ]' "the rerun replaced the folder, nothing left over"
# the records moved away: the history and spectrum are left out with a warning, the rest is written
mv "$T/dam" "$T/dam-moved"
"$BIN" report -a "$T/a.db" --period 2026-11 -o "$T/out2" > /dev/null 2> "$T/err"
check '[ $? -eq 0 ] && grep -q "figure 1, 2 (strain history, spectrum) left out" "$T/err"' \
  "record gone: figures 1 and 2 left out with a warning ($(grep -c "left out" "$T/err"))"
check '[ ! -e "$T/out2/yang-zhuang/span-2/2026-11/fig-1-strain-history.png" ] && [ -s "$T/out2/yang-zhuang/span-2/2026-11/fig-9-girder.png" ]' \
  "and the other figures written"
mv "$T/dam-moved" "$T/dam"
# bad requests
"$BIN" -q report -a "$T/none.db" --period 2026-11 -o "$T/o2" 2> "$T/err"
check '[ $? -eq 66 ] && [ ! -e "$T/o2" ]' "missing archive: 66, nothing written"
"$BIN" -q report -a "$T/a.db" --period 2026-11 2> "$T/err"
check '[ $? -eq 64 ] && grep -q -- "-o DIR" "$T/err"' "no -o: 64"
"$BIN" -q report -a "$T/a.db" --period 2025-01 -o "$T/o3" 2> "$T/err"
check '[ $? -eq 65 ] && grep -q "no passages of period 2025-01" "$T/err"' "empty period: 65"
touch "$T/file"
"$BIN" -q report -a "$T/a.db" --period 2026-11 -o "$T/file" 2> "$T/err"
check '[ $? -eq 73 ] && grep -q "$T/file" "$T/err"' "output under a file: 73, named"
finish
