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
  fig-6-strain-modes fig-7-calibration-S05 fig-8-trends fig-11-fatigue fig-12-loads; do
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
check '[ -z "$(ls "$T/out/yang-zhuang/span-2" | grep -v -e "^2026-11$" -e "^index.html$" -e "^trends.svg$")" ]' "no temporary folder left"
# the line overview: every span's latest condition, with the path of its report
I="$T/out/yang-zhuang"
check 'python3 -c "import json,sys,os; d=json.load(open(sys.argv[1])); s=d[\"spans\"]; assert d[\"bridge\"] == \"yang-zhuang\" and [x[\"span\"] for x in s] == [2] and s[0][\"period\"] == \"2026-11\" and s[0][\"condition\"] in (\"watch\", \"alert\") and os.path.exists(os.path.join(os.path.dirname(sys.argv[1]), s[0][\"report\"]))" "$I/index.json"' \
  "index.json: span 2's latest period and condition, its report path exists"
check 'pdftotext "$I/index.pdf" - | grep -q "S05" && pdftotext "$I/index.pdf" - | grep -qE "alert|watch"' \
  "index.pdf names the condition and the finding"
check 'grep -qx "$I/index.pdf" "$T/paths"' "index paths printed"
check 'pdftotext "$I/index.pdf" - | grep -q "Life (a)" && pdftotext "$I/index.pdf" - | grep -q "> 1000"' \
  "index.pdf has the governing fatigue detail's life, capped"
check 'python3 -c "import json,sys; s=json.load(open(sys.argv[1]))[\"spans\"][0]; assert s[\"fatigue_governing\"] and s[\"fatigue_life_capped\"] is True" "$I/index.json"' \
  "index.json: the governing fatigue detail and its capped life"
cp "$I/index.pdf" "$T/index1.pdf"
# the same bytes again (PDF dates from SOURCE_DATE_EPOCH)
cp -r "$D" "$T/first"
"$BIN" -q report -a "$T/a.db" --period 2026-11 -o "$T/out" > /dev/null 2>&1
check 'diff -r -x .site-cache "$T/first" "$D" > /dev/null && cmp -s "$T/index1.pdf" "$I/index.pdf"' "a rerun writes the same bytes (index too)"
check '[ -z "$(ls "$T/out/yang-zhuang/span-2" | grep -v -e "^2026-11$" -e "^index.html$" -e "^trends.svg$")" ]' "the rerun replaced the folder, nothing left over"
# the records moved away: the history and spectrum are left out with a warning, the rest is written
mv "$T/dam" "$T/dam-moved"
"$BIN" report -a "$T/a.db" --period 2026-11 -o "$T/out2" > /dev/null 2> "$T/err"
check '[ $? -eq 0 ] && grep -q "figure 1, 2 (strain history, spectrum) left out" "$T/err"' \
  "record gone: figures 1 and 2 left out with a warning ($(grep -c "left out" "$T/err"))"
check '[ ! -e "$T/out2/yang-zhuang/span-2/2026-11/fig-1-strain-history.png" ] && [ -s "$T/out2/yang-zhuang/span-2/2026-11/fig-9-girder.png" ]' \
  "and the other figures written"
# no record has a girder temperature: the calibration has no temperature model, figure 10 is left out
check 'grep -q "figure 10 (f1 against temperature) left out: .*no temperature model" "$T/err" && [ ! -e "$T/out2/yang-zhuang/span-2/2026-11/fig-10-temperature.png" ]' \
  "no temperature model: figure 10 left out with a warning"
check 'pdftotext "$T/out2/yang-zhuang/span-2/2026-11/report.pdf" - | grep -q "compared as measured"' \
  "and the report says f1 is compared as measured"
mv "$T/dam-moved" "$T/dam"
# girder temperatures on the archived passages (the simulator has no seasons yet): a
# baseline from 5 to 27 degC, november from 0 to 8, below it; calibrated again, the
# report has figure 10, the temperature table, f1 at 15 degC in the trends and the overview
if command -v sqlite3 > /dev/null; then
  sqlite3 "$T/a.db" "UPDATE passages SET temperature_c = 5.0 + (id * 37) % 23, temperature_source = 'header' WHERE period = '2026-09';
    UPDATE passages SET temperature_c = 0.5 + (id * 53) % 8, temperature_source = 'header' WHERE period = '2026-11';"
  "$BIN" -q calibrate -a "$T/a.db" --baseline 2026-09 > /dev/null 2>&1 || bad "calibrate with temperatures"
  "$BIN" report -a "$T/a.db" --period 2026-11 -o "$T/out3" > "$T/paths3" 2> "$T/err3"
  check '[ $? -eq 0 ] && ! grep -q "figure 10" "$T/err3"' "with temperatures: report exits 0, figure 10 not left out"
  D3="$T/out3/yang-zhuang/span-2/2026-11"
  check '[ -s "$D3/fig-10-temperature.png" ] && [ -s "$D3/fig-10-temperature.pdf" ] && grep -qx "$D3/fig-10-temperature.pdf" "$T/paths3"' \
    "fig-10-temperature: PNG and PDF written and printed"
  check '[ "$(identify -format %k "$D3/fig-10-temperature.png")" -gt 50 ] && ! pdffonts "$D3/fig-10-temperature.pdf" | tail -n +3 | grep -qv " yes "' \
    "fig-10 is a picture, its PDF embeds its fonts"
  pdftotext "$D3/fig-10-temperature.pdf" "$T/f10.txt"
  check 'grep -q "Girder temperature" "$T/f10.txt" && grep -q "freezing knee 0.0 °C (configured)" "$T/f10.txt" && grep -q "reference 15.0 °C" "$T/f10.txt" && grep -q "beyond the baseline" "$T/f10.txt"' \
    "fig-10: axis, knee, reference and the extrapolation note ($(tr '\n' ' ' < "$T/f10.txt" | head -c 200))"
  check 'python3 -c "import json,sys; s=json.load(open(sys.argv[1])); t=s[\"temperature\"]; assert t[\"normalised\"] and s[\"temperature_extrapolated\"] and t[\"period_c\"][\"max\"] <= 8 and t[\"baseline_c\"][\"min\"] >= 5" "$D3/assessment.json"' \
    "assessment.json: normalised, extrapolated, the temperatures given"
  pdftotext "$D3/report.pdf" "$T/r3.txt"
  check 'grep -q "Temperature and f₁" "$T/r3.txt" && grep -q "at the reference temperature, median (Hz)" "$T/r3.txt" && grep -q "Temperature extrapolated: the period lies" "$T/r3.txt" && grep -q "Figure 9. f1 against the girder temperature" "$T/r3.txt"' \
    "report.pdf: the temperature table, the extrapolation note and figure 9 with its caption"
  check 'pdftotext "$D3/fig-8-trends.pdf" - | grep -q "at 15 °C"' "the trends add f1 at 15 °C"
  check 'pdftotext "$T/out3/yang-zhuang/index.pdf" - | grep -q "f1 ref" && python3 -c "import json,sys; s=json.load(open(sys.argv[1]))[\"spans\"][0]; assert s[\"f1_normalised_hz\"] > 0 and s[\"temperature_c\"] <= 8" "$T/out3/yang-zhuang/index.json"' \
    "the overview: f1 at the reference temperature and the period's temperature"
  "$BIN" -q report -a "$T/a.db" --period 2026-11 -o "$T/out4" --lang zh-CN > /dev/null 2> "$T/err4"
  check '[ $? -eq 0 ] && pdftotext "$T/out4/yang-zhuang/span-2/2026-11/report.pdf" - | grep -q "梁体温度与 f₁"' \
    "the Chinese report has the temperature table ($(head -c 200 "$T/err4"))"
fi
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
