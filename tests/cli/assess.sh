#!/bin/sh
# strainwatch assess: a healthy period against a healthy baseline reports nothing, a
# period with a 30 % degradation at 4.3 m reports it there and only there; the
# deflection from strain agrees with the simulator's truth; bad requests exit with
# the documented codes and leave no output file.
BIN=$1
. "$(dirname "$0")/lib/harness.sh"
# a value from the first span of an assessment: js FILE EXPR (python on s = the span)
js() { python3 -c "import json,sys; s=json.load(open(sys.argv[1]))['spans'][0]; print($2)" "$1"; }

"$BIN" -q simulate -o "$T/base" --period 2026-09 --passages 30 --seed 1 > /dev/null 2>&1 || bad "simulate baseline"
"$BIN" -q simulate -o "$T/ok" --period 2026-10 --passages 30 --seed 2 --truth > /dev/null 2>&1 || bad "simulate healthy"
"$BIN" -q simulate -o "$T/dam" --period 2026-11 --passages 30 --seed 3 \
  --damage span=2,x=4.3,length=1,alpha=0.3 > /dev/null 2>&1 || bad "simulate degraded"
"$BIN" -q ingest -a "$T/a.db" "$T/base" "$T/ok" "$T/dam" > /dev/null 2>&1 || bad "ingest"

# healthy against healthy
"$BIN" -q assess -a "$T/a.db" --period 2026-10 --baseline 2026-09 -o "$T/ok.json" 2> "$T/err"
check '[ $? -eq 0 ]' "healthy assessment exits 0 ($(cat "$T/err"))"
check 'python3 -m json.tool "$T/ok.json" > /dev/null' "valid JSON"
for k in span passages_used f1_hz f1_baseline_hz damping_ratio d_max_mm code_checks damage condition; do
  check '[ "$(js "$T/ok.json" "\"$k\" in s")" = True ]' "key $k in the span's assessment"
done
check '[ "$(js "$T/ok.json" "len(s[\"damage\"])")" = 0 ]' "healthy: no degradation reported"
check '[ "$(js "$T/ok.json" "s[\"condition\"]")" = good ]' "healthy: condition good ($(js "$T/ok.json" "s['condition_reasons']"))"
check '[ "$(js "$T/ok.json" "abs(s[\"f1_hz\"] / 8.158 - 1) < 0.005")" = True ]' "f1 within 0.5 % of the preset's 8.158 Hz"
check '[ "$(js "$T/ok.json" "s[\"passages_used\"] >= 15")" = True ]' "most passages matched"
check '[ "$(js "$T/ok.json" "all(c[\"pass\"] in (True, None) for c in s[\"code_checks\"] if not c[\"informative\"])")" = True ]' \
  "healthy: the normative code checks pass"
# 8.16 Hz lies above the EN 1991-2 band's upper edge (94.76 L^-0.748 = 7.18 Hz at the 31.5 m calculation span): reported, informative
check '[ "$(js "$T/ok.json" "[round(c[\"limit\"], 2) for c in s[\"code_checks\"] if c[\"informative\"] and c[\"pass\"] is False]")" = "[7.18]" ]' \
  "the EN band's upper edge reported as exceeded"
# deflection from strain against the simulator's truth: the median of the passages'
# peaks. The assessment fits the deflection to the low-passed strain history of each
# passage (its largest mid-span value); the truth is the simulator's dynamic
# mid-span deflection (vibration and irregularity on top): within 3 % (the issue).
truth=$(python3 - "$T/ok" << 'PY'
import csv, glob, statistics, sys
peaks = []
for p in glob.glob(sys.argv[1] + "/*.truth.csv"):
    rows = [l for l in open(p) if not l.startswith("#")]
    r = csv.reader(rows)
    h = next(r)
    i = h.index("defl_mid_mm_span2")
    peaks.append(max(abs(float(x[i])) for x in r))
print(statistics.median(peaks))
PY
)
check '[ "$(js "$T/ok.json" "abs(s[\"d_max_mm\"] / $truth - 1) < 0.03")" = True ]' \
  "d_max $(js "$T/ok.json" "s['d_max_mm']") mm within 3 % of the truth's median peak $truth mm"

# the degraded period: found at S05 (4.3 m) and nowhere else
"$BIN" -q assess -a "$T/a.db" --period 2026-11 --baseline 2026-09 -o "$T/dam.json" 2> "$T/err"
check '[ $? -eq 0 ]' "degraded assessment exits 0 ($(cat "$T/err"))"
check '[ "$(js "$T/dam.json" "[d[\"sensor\"] for d in s[\"damage\"]]")" = "[${Q}'"'"'S05'"'"'${Q}]" ]' \
  "degradation at S05 only: $(js "$T/dam.json" "[(d['sensor'], round(d['z_score'], 1)) for d in s['damage']]")"
check '[ "$(js "$T/dam.json" "abs(s[\"damage\"][0][\"x_m\"] - 4.3) <= 1.0")" = True ]' "within one sensor spacing of 4.3 m"
check '[ "$(js "$T/dam.json" "s[\"condition\"] != \"good\"")" = True ]' "degraded: not good"

# the load normalisation (weighing.normalise): by default each passage by its median
# ratio; by the weighed train mass over the speed when asked and every weighing is
# trusted. The damaged gauge's own strain weighs in the weighing, so the weighed
# normalisation finds the same sensor with a change a little smaller (under 15 % of
# it); with a trusted share no weighing meets, the median ratio again, said why.
check '[ "$(js "$T/dam.json" "s[\"load_normalisation\"]")" = median_ratio ]' "the default load normalisation: median_ratio"
"$BIN" config show | sed 's/^  normalise: median_ratio$/  normalise: weighed/' > "$T/weighed.yaml"
sed 's/^  trusted_u_pct: 1$/  trusted_u_pct: 0.01/' "$T/weighed.yaml" > "$T/strict.yaml"
"$BIN" -q assess -c "$T/weighed.yaml" -a "$T/a.db" --period 2026-11 --baseline 2026-09 -o "$T/dw.json" 2> "$T/err" ||
  bad "assess with the weighed normalisation: $(cat "$T/err")"
check '[ "$(js "$T/dw.json" "(s[\"load_normalisation\"], [d[\"sensor\"] for d in s[\"damage\"]])")" = "('"'weighed'"', ['"'S05'"'])" ]' \
  "weighed: S05 found by the weighed normalisation ($(js "$T/dw.json" "(s['load_normalisation'], s['load_normalisation_note'])"))"
check '[ "$(python3 -c "import json; m, w = (json.load(open(f))['"'spans'"'][0]['"'damage'"'][0]['"'change_pct'"'] for f in ('"'$T/dam.json'"', '"'$T/dw.json'"')); print(0 < m - w < 0.15 * m)")" = True ]' \
  "weighed: the change at S05 a little below the median ratio's ($(js "$T/dw.json" "s['damage'][0]['change_pct']") against $(js "$T/dam.json" "s['damage'][0]['change_pct']") %)"
"$BIN" -q assess -c "$T/strict.yaml" -a "$T/a.db" --period 2026-11 --baseline 2026-09 -o "$T/ds.json" 2> "$T/err" ||
  bad "assess with a strict trusted share: $(cat "$T/err")"
check '[ "$(js "$T/ds.json" "s[\"load_normalisation\"] == \"median_ratio\" and \"not weighed within 0.01 %\" in s[\"load_normalisation_note\"]")" = True ]' \
  "no weighing trusted: the median ratio, said why ($(js "$T/ds.json" "s['load_normalisation_note']"))"

# beta from the joint strain modes of all passages (weak free vibrations included),
# with its uncertainty; it estimates the local section's strain ratio as the
# quasi-static change does (within 3 sigma); without a calibration no alpha from it
check '[ "$(js "$T/dam.json" "(lambda d: d[\"beta_sigma_pct\"] > 0 and abs(d[\"beta_pct\"] - d[\"change_pct\"]) <= 3 * d[\"beta_sigma_pct\"])(s[\"damage\"][0])")" = True ]' \
  "beta $(js "$T/dam.json" "(round(s['damage'][0]['beta_pct'], 1), round(s['damage'][0]['beta_sigma_pct'], 1))") against the strain change $(js "$T/dam.json" "round(s['damage'][0]['change_pct'], 1)") % (f1_from_weak $(js "$T/dam.json" "s['f1_from_weak']"))"
check '[ "$(js "$T/dam.json" "(lambda m: m[\"passages\"] + m[\"passages_left_out\"] == 30 and m[\"passages\"] >= 25 and m[\"baseline_passages\"] + m[\"baseline_passages_left_out\"] == 30 and m[\"baseline_passages\"] >= 25)(s[\"strain_mode\"]) and s[\"damage\"][0][\"alpha_from_beta_pct\"] is None")" = True ]' \
  "the joint fits of the 30 and 30 passages, those of another mode left out ($(js "$T/dam.json" "(s['strain_mode']['passages'], s['strain_mode']['baseline_passages'])")); no alpha from beta uncalibrated ($(js "$T/dam.json" "s['damage'][0]['beta_basis']"))"

# noise-free: the free vibration is trusted, and the strain-mode index beta at the
# degraded sensor agrees with the quasi-static change there (both are the local
# section's strain ratio) within 3 points
"$BIN" -q simulate -o "$T/qb" --period 2026-07 --passages 12 --seed 1 --noise 0 --irregularity none > /dev/null 2>&1
"$BIN" -q simulate -o "$T/qd" --period 2026-08 --passages 12 --seed 1 --noise 0 --irregularity none \
  --damage span=2,x=4.3,length=1,alpha=0.3 > /dev/null 2>&1
"$BIN" -q ingest -a "$T/q.db" "$T/qb" "$T/qd" > /dev/null 2>&1 || bad "ingest noise-free"
"$BIN" -q assess -a "$T/q.db" --period 2026-08 --baseline 2026-07 -o "$T/q.json" 2> "$T/err" || bad "assess noise-free"
check '[ "$(js "$T/q.json" "[d[\"sensor\"] for d in s[\"damage\"]]")" = "[${Q}'"'"'S05'"'"'${Q}]" ]' "noise-free: S05 only"
check '[ "$(js "$T/q.json" "s[\"damage\"][0][\"beta_pct\"] is not None and abs(s[\"damage\"][0][\"beta_pct\"] - s[\"damage\"][0][\"change_pct\"]) < 3")" = True ]' \
  "beta $(js "$T/q.json" "s['damage'][0]['beta_pct']") % against the strain change $(js "$T/q.json" "s['damage'][0]['change_pct']") %"
check '[ "$(js "$T/q.json" "s[\"f1_hz\"] < s[\"f1_baseline_hz\"]")" = True ]' "noise-free: f1 lower with the degradation"

# the same archive, the same bytes
"$BIN" -q assess -a "$T/a.db" --period 2026-11 --baseline 2026-09 > "$T/dam2.json" 2> /dev/null
check 'cmp -s "$T/dam.json" "$T/dam2.json"' "deterministic, the same on stdout as in the file"

# bad requests
"$BIN" -q assess -a "$T/none.db" --period 2026-11 --baseline 2026-09 -o "$T/x.json" 2> "$T/err"
check '[ $? -eq 66 ] && grep -q "none.db" "$T/err" && [ ! -e "$T/x.json" ]' "missing archive: 66, named, no output"
"$BIN" -q assess -a "$T/a.db" --period 2026-11 -o "$T/x.json" 2> "$T/err"
check '[ $? -eq 65 ] && grep -q -- "calibrate" "$T/err" && [ ! -e "$T/x.json" ]' \
  "no baseline given and none calibrated: 65, says to calibrate, no output"
"$BIN" -q assess -a "$T/a.db" --period 2026-13 --baseline 2026-09 2> "$T/err"
check '[ $? -eq 64 ] && grep -q "2026-13" "$T/err"' "bad period id: 64, named"
"$BIN" -q assess -a "$T/a.db" --period 2025-01 --baseline 2026-09 -o "$T/x.json" 2> "$T/err"
check '[ $? -eq 65 ] && grep -q "no passages of period 2025-01" "$T/err" && [ ! -e "$T/x.json" ]' \
  "empty period: 65, no output"
"$BIN" -q assess -a "$T/a.db" --period 2026-11 --baseline 2026-09 -o "$T/no/dir/x.json" 2> "$T/err"
check '[ $? -eq 73 ]' "unwritable output: 73"
check '[ -z "$(ls "$T" | grep -v "^\(base\|ok\|dam\|a.db.*\|q.db.*\|qb\|qd\|q.json\|ok.json\|dam.json\|dam2.json\|err\|dw.json\|ds.json\|weighed.yaml\|strict.yaml\)$")" ]' \
  "no stray files: $(ls "$T" | tr '\n' ' ')"

# a record of the degraded period whose header reads but whose channels are all flat:
# rejected, and counted in the period's assessment
flat_record "$T/dam" "$T/flat"
"$BIN" -q ingest -a "$T/a.db" "$T/flat" > /dev/null 2> "$T/err"
check '[ $? -eq 1 ] && [ "$(sqlite3 "$T/a.db" "select span || '"'"' '"'"'  || period from rejections")" = "2 2026-11" ]' \
  "the flat record is rejected with its span and period ($(head -c 200 "$T/err"))"

# ---- calibrate, then assess without --baseline: alpha with its interval ----
"$BIN" -q calibrate -a "$T/a.db" --baseline 2026-09 --jobs 2 > "$T/cal.out" 2> "$T/err"
check '[ $? -eq 0 ]' "calibrate exits 0 ($(cat "$T/err"))"
check 'grep -q "^span 2: baseline 2026-09, 30 passages" "$T/cal.out"' "calibrate names the span and baseline"
check 'grep -q "stiffness factor 2.3920 -> " "$T/cal.out" && grep -q "f1 measured" "$T/cal.out"' \
  "calibrate reports the factors and f1"
sq() { sqlite3 "$T/a.db" "$1"; }
check '[ "$(sq "select count(*) from baselines where id = '"'"'2026-09'"'"' and span = 2")" = 1 ]' "baseline marked"
check '[ "$(sq "select count(*) from calibrations where span = 2")" = 1 ]' "calibration stored"
# the updated stiffness and mass stay within 3 % of the preset's (the simulator's truth)
check '[ "$(sq "select abs(json_extract(parameters, '"'"'$.model_update.stiffness_factor'"'"') / 2.392 - 1) < 0.03 and abs(json_extract(parameters, '"'"'$.model_update.mass_kg_m'"'"') / 35000 - 1) < 0.03 from calibrations")" = 1 ]' \
  "updated stiffness and mass within 3 % of the truth: $(sq "select json_extract(parameters, '$.model_update.stiffness_factor'), json_extract(parameters, '$.model_update.mass_kg_m') from calibrations")"
check '[ "$(sq "select count(*) from calibrations c, json_each(c.parameters, '"'"'$.curves'"'"') where json_extract(value, '"'"'$.beta_fit.correlation'"'"') >= 0.99 and json_extract(value, '"'"'$.x_m'"'"') between 3 and 28.5")" = 26 ]' \
  "beta(alpha) correlation >= 0.99 at the 26 sensors away from the bearings"
"$BIN" -q assess -a "$T/a.db" --period 2026-11 -o "$T/cal.json" 2> "$T/err"
check '[ $? -eq 0 ]' "assess with the calibrated baseline exits 0 ($(cat "$T/err"))"
check '[ "$(js "$T/cal.json" "s[\"baseline\"]")" = 2026-09 ]' "the calibration's baseline is used"
check '[ "$(js "$T/cal.json" "s[\"passages_rejected\"]")" = 1 ]' "the rejected record is counted"
check '[ "$(js "$T/cal.json" "abs(s[\"damage\"][0][\"alpha_pct\"] - 30) <= 5")" = True ]' \
  "alpha at S05 within 5 points of 30 %: $(js "$T/cal.json" "(s['damage'][0]['alpha_pct'], s['damage'][0]['alpha_ci_pct'], s['damage'][0]['alpha_basis'])")"
check '[ "$(js "$T/cal.json" "s[\"damage\"][0][\"alpha_ci_pct\"][0] <= 30 <= s[\"damage\"][0][\"alpha_ci_pct\"][1]")" = True ]' \
  "the interval holds the truth"
check '[ "$(js "$T/cal.json" "s[\"condition\"]")" = alert ]' "30 % is an alert ($(js "$T/cal.json" "s['condition_reasons']"))"
check '[ "$(sq "select condition from assessments where period = '"'"'2026-11'"'"' and baseline = '"'"'2026-09'"'"'")" = alert ]' \
  "the assessment is stored in the archive"
# rules from the configuration: alert only from 40 %
"$BIN" config show > "$T/cfg.yaml"
sed -i 's/^  alert_alpha_pct: 25$/  alert_alpha_pct: 40/' "$T/cfg.yaml"
"$BIN" -q assess -c "$T/cfg.yaml" -a "$T/a.db" --period 2026-11 -o "$T/cal40.json" 2> "$T/err"
check '[ "$(js "$T/cal40.json" "s[\"condition\"]")" = watch ]' "alert_alpha_pct 40 in the configuration: watch"
# calibrate's bad requests
"$BIN" -q calibrate -a "$T/none.db" --baseline 2026-09 2> "$T/err"
check '[ $? -eq 66 ] && grep -q none.db "$T/err" && [ ! -e "$T/none.db" ]' "calibrate, missing archive: 66, none created"
"$BIN" -q calibrate -a "$T/a.db" 2> "$T/err"
check '[ $? -eq 64 ] && grep -q -- "--baseline" "$T/err"' "calibrate without --baseline: 64"
"$BIN" -q calibrate -a "$T/a.db" --baseline 2024-01 2> "$T/err"
check '[ $? -eq 65 ] && grep -q "no passages of period 2024-01" "$T/err"' "calibrate on an empty period: 65"
"$BIN" -q calibrate -a "$T/a.db" --baseline 2026-09 --jobs 0 2> "$T/err"
check '[ $? -eq 64 ] && grep -q -- "--jobs" "$T/err"' "calibrate --jobs 0: 64"
check '[ "$(sq "select count(*) from calibrations")" = 1 ]' "failed calibrations stored nothing"
finish
