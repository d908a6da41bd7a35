#!/bin/sh
# The gauges' health (issue 24): over a healthy baseline and two later periods, S05's
# noise tripled and S09's zero walking 50 µε a month (simulate --sensor-fault, from the
# first later period): the assessments' sensors[] name exactly those two, with their
# reasons and values against the simulated truth; no degradation is found at either
# (none at all); the report has the gauges' page and figure 14; the overview names them
# (index.json, index.pdf, the site's line index). 30 passages a period (SW_QUICK=1, the
# sanitizer build: 10, the path and not the statistics).
BIN=$1
. "$(dirname "$0")/lib/harness.sh"
# the statistics' tolerances (below) at 30 passages; SW_QUICK's 10 get wider ones
N=30 TN=0.03 TW=6 TS=0.03
[ "${SW_QUICK:-0}" = 1 ] && N=10 TN=0.08 TW=15 TS=0.06
js() { python3 -c "import json,sys; s=json.load(open(sys.argv[1]))['spans'][0]; print($2)" "$1"; }

# the preset's noise: the healthy gauges' level, tripled at S05
"$BIN" config show > "$T/preset.yaml" 2> "$T/err" || bad "config show: $(cat "$T/err")"
noise=$(python3 -c "
import re, sys
t = open(sys.argv[1]).read()
m = re.search(r'^records:\n(?:  .*\n)*?  noise_ue: ([0-9.eE+-]+)', t, re.M)
print(m.group(1) if m else '')" "$T/preset.yaml")
check '[ -n "$noise" ]' "the preset's records.noise_ue read ($noise)"

F="--sensor-fault S05:noise=3,from=2026-10 --sensor-fault S09:drift=50,from=2026-10"
sim() { # DIR PERIOD SEED [ARGS]
  d=$1 p=$2 s=$3
  shift 3
  "$BIN" -q simulate -o "$T/$d" --period "$p" --passages "$N" --seed "$s" --truth "$@" > /dev/null 2> "$T/err" ||
    bad "simulate $p: $(cat "$T/err")"
}
sim base 2026-09 1
# shellcheck disable=SC2086
sim p1 2026-10 2 $F
# shellcheck disable=SC2086
sim p2 2026-11 3 $F
"$BIN" -q ingest -a "$T/a.db" "$T/base" "$T/p1" "$T/p2" > /dev/null 2> "$T/err" || bad "ingest: $(cat "$T/err")"
for p in 2026-10 2026-11; do
  "$BIN" -q assess -a "$T/a.db" --period $p --baseline 2026-09 -o "$T/$p.json" 2> "$T/err" ||
    bad "assess $p: $(cat "$T/err")"
done

for p in 2026-10 2026-11; do
  j="$T/$p.json"
  check '[ "$(js "$j" "sorted(g[\"id\"] for g in s[\"sensors\"] if g[\"attention\"])")" = "['"'"'S05'"'"', '"'"'S09'"'"']" ]' \
    "$p: sensors[] names exactly S05 and S09: $(js "$j" "[(g['id'], g['attention_why']) for g in s['sensors'] if g['attention']]")"
  check '[ "$(js "$j" "[g[\"attention_reasons\"] for g in s[\"sensors\"] if g[\"id\"] in (\"S05\", \"S09\")]")" = "[['"'"'noise'"'"'], ['"'"'offset_drift'"'"']]" ]' \
    "$p: S05 for its noise, S09 for its zero's walk"
  check '[ "$(js "$j" "len(s[\"sensors\"]) == 32 and s[\"health\"][\"n_attention\"] == 2")" = True ]' \
    "$p: all 32 gauges in sensors[], two needing attention"
  check '[ "$(js "$j" "[d[\"sensor\"] for d in s[\"damage\"]]")" = "[]" ]' \
    "$p: no degradation found: $(js "$j" "[(d['sensor'], round(d['z_score'], 1)) for d in s['damage']]")"
  check '[ "$(js "$j" "s[\"condition\"]")" = good ]' "$p: the span good ($(js "$j" "s['condition_reasons']"))"
  # the noise against the simulated truth: the preset's level, S05 three times it (the
  # median of 30 rms of ~2000 samples: well within 3 %)
  check '[ "$(js "$j" "all(abs(g[\"noise_ue\"] / ((3 if g[\"id\"] == \"S05\" else 1) * $noise) - 1) < $TN for g in s[\"sensors\"])")" = True ]' \
    "$p: every gauge's noise the preset's $noise ue, S05's three times: $(js "$j" "[round(g['noise_ue'], 3) for g in s['sensors'] if g['id'] in ('S04', 'S05')]")"
  for k in usable_share unusable offset_ue offset_drift_ue_per_month noise_ue sensitivity_model sensitivity_neighbours attention attention_reasons; do
    check '[ "$(js "$j" "all(\"$k\" in g for g in s[\"sensors\"])")" = True ]' "$p: sensors[] has $k"
  done
  check '[ "$(js "$j" "all(g[\"usable_share\"] == 1 for g in s[\"sensors\"])")" = True ]' "$p: every gauge usable throughout"
done

# S09's walk against the truth: the truth files' offset of the fault at each passage,
# the medians' change between the periods over the months between their median times
# (the per-passage zero of a healthy gauge scatters by the preset's offset_ue, so 6 µε a
# month is allowed: a few standard errors of two medians of 30)
truth=$(python3 - "$T" << 'PY'
import calendar, glob, statistics, sys
MONTH = 365.2425 / 12 * 86400
def period(d):
    ts, off = [], []
    for p in glob.glob(sys.argv[1] + "/" + d + "/*.truth.csv"):
        h = {}
        for line in open(p):
            if not line.startswith("#"): break
            k, _, v = line[2:].rstrip("\n").partition(": ")
            h.setdefault(k, []).append(v)
        s = h["start_utc"][0]
        ts.append(calendar.timegm((int(s[0:4]), int(s[5:7]), int(s[8:10]), int(s[11:13]), int(s[14:16]), int(s[17:19]))))
        off.append([float(f.split("offset_ue=")[1].split()[0]) for f in h["sensor_fault"] if f.startswith("S09 ")][0])
    return statistics.median(ts), statistics.median(off)
t1, o1 = period("p1")
t2, o2 = period("p2")
print((o2 - o1) / ((t2 - t1) / MONTH))
PY
)
check '[ "$(js "$T/2026-11.json" "abs([g for g in s[\"sensors\"] if g[\"id\"] == \"S09\"][0][\"offset_drift_rel_ue_per_month\"] - $truth) < $TW")" = True ]' \
  "2026-11: S09's walk $(js "$T/2026-11.json" "round([g for g in s['sensors'] if g['id'] == 'S09'][0]['offset_drift_rel_ue_per_month'], 1)") ue a month, the truth's $truth"
check '[ "$(js "$T/2026-11.json" "all(abs(g[\"offset_drift_rel_ue_per_month\"]) < $TW for g in s[\"sensors\"] if g[\"id\"] != \"S09\")")" = True ]' \
  "2026-11: every other gauge's zero still (within $TW ue a month)"
# the healthy sensitivities: within 3 % of the baseline's where judged
check '[ "$(js "$T/2026-11.json" "all(abs(g[k] / g[k + \"_baseline\"] - 1) < $TS for g in s[\"sensors\"] for k in (\"sensitivity_model\", \"sensitivity_neighbours\") if g[k] is not None)")" = True ]' \
  "2026-11: every sensitivity within $TS of the baseline's"

# the report: the gauges' page and figure 14, the overview naming them
"$BIN" -q report -a "$T/a.db" --period 2026-11 --baseline 2026-09 -o "$T/rep" > /dev/null 2> "$T/err" ||
  bad "report: $(cat "$T/err")"
R="$T/rep/yang-zhuang/span-2/2026-11"
check '[ -s "$R/fig-14-health.png" ] && [ -s "$R/fig-14-health.pdf" ]' "figure 14 written"
pdftotext "$R/report.pdf" "$T/report.txt" 2> /dev/null
tr '\n' ' ' < "$T/report.txt" > "$T/report.line"
check 'grep -q "^The gauges$" "$T/report.txt" && grep -q "Gauges needing attention: S05, S09\." "$T/report.line"' \
  "the report's page names the two gauges"
check 'grep -q "Why S05: noise" "$T/report.txt" && grep -q "Why S09: zero level walking" "$T/report.txt"' \
  "the health table's notes give each one's reason"
check 'grep -q "Figure 14" "$T/report.txt"' "the report places figure 14"
check '[ "$(python3 -c "import json,sys; print([g[\"id\"] for g in json.load(open(sys.argv[1]))[\"spans\"][0][\"gauges_attention\"]])" "$T/rep/yang-zhuang/index.json")" = "['"'"'S05'"'"', '"'"'S09'"'"']" ]' \
  "index.json names S05 and S09"
pdftotext "$T/rep/yang-zhuang/index.pdf" "$T/index.txt" 2> /dev/null
check 'grep -q "Gauge S05 of span 2 needs attention: noise" "$T/index.txt" && grep -q "Gauge S09 of span 2 needs attention: zero level" "$T/index.txt"' \
  "index.pdf names both with their reasons"
check 'grep -q "<td data-v=\"2\">S05, S09</td>" "$T/rep/index.html"' "the site's line index names them"
finish
