#!/bin/sh
# strainwatch run, the nightly job: new records in the inbox are ingested and the span
# periods that received passages are reported; a second run does nothing; new records
# of one period rewrite that period's report only; bad requests exit as documented
# (crash.sh kills it).
BIN=$1
. "$(dirname "$0")/lib/harness.sh"
export SOURCE_DATE_EPOCH=1765000000
NP=12
[ "${SW_QUICK:-0}" = 1 ] && NP=8
"$BIN" -q simulate -o "$T/in/base" --period 2026-09 --passages $NP --seed 1 > /dev/null 2>&1 || bad "simulate baseline"
"$BIN" -q ingest -a "$T/a.db" "$T/in" > /dev/null 2>&1 || bad "ingest baseline"
"$BIN" -q calibrate -a "$T/a.db" --baseline 2026-09 > /dev/null 2>&1 || bad "calibrate"
cp "$T/a.db" "$T/calibrated.db"
"$BIN" -q simulate -o "$T/in/nov" --period 2026-11 --passages $NP --seed 3 \
  --damage span=2,x=4.3,length=1,alpha=0.3 > /dev/null 2>&1 || bad "simulate november"

"$BIN" run -a "$T/a.db" --inbox "$T/in" -o "$T/out" > "$T/paths" 2> "$T/err"
check '[ $? -eq 0 ]' "run exits 0 ($(tail -c 300 "$T/err"))"
check 'grep -q "/span-2/2026-11/fig-5-degradation.png$" "$T/paths" && grep -q "/span-2/2026-09/assessment.json$" "$T/paths"' \
  "the paths of both periods' reports on stdout"
check 'grep -q "^strainwatch run: 2 span period(s) due, 2 reported, 0 not" "$T/err"' "summary line: $(grep "^strainwatch run: [0-9]" "$T/err")"
check 'grep -q "strainwatch run: 1/2 span 2 period 2026-09" "$T/err"' "plain progress lines off a terminal"
check '[ "$(sqlite3 "$T/a.db" "select count(*) from reports")" = 2 ]' "both reports recorded in the archive"
check '[ "$(sqlite3 "$T/a.db" "select count(*) from passages")" = $((2 * NP)) ]' "all passages in"
# nothing new: nothing written
"$BIN" run -a "$T/a.db" --inbox "$T/in" -o "$T/out" > "$T/paths2" 2> "$T/err"
check '[ $? -eq 0 ] && [ ! -s "$T/paths2" ] && grep -q "0 span period(s) due" "$T/err"' "a second run does nothing"
# one new record of november: only november's report is rewritten
"$BIN" -q simulate -o "$T/in/nov2" --period 2026-11 --passages 1 --seed 9 > /dev/null 2>&1 || bad "simulate one more"
sep=$(stat -c %Y "$T/out/yang-zhuang/span-2/2026-09/assessment.json")
"$BIN" run -a "$T/a.db" --inbox "$T/in" -o "$T/out" > "$T/paths3" 2> "$T/err"
check '[ $? -eq 0 ] && grep -q "/2026-11/" "$T/paths3" && ! grep -q "/2026-09/" "$T/paths3"' "a new november record rewrites november only"
check '[ "$(js() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[\"passages\"])" "$1"; }; js "$T/out/yang-zhuang/span-2/2026-11/assessment.json")" = $((NP + 1)) ]' \
  "november's report counts the new passage"

# killed with SIGKILL at many points: tests/cli/crash.sh

# the example nightly wrapper, pointed at this archive (nothing new: exit 0, logged)
"$BIN" config show > "$T/cfg.yaml"
STRAINWATCH="$BIN" CONFIG="$T/cfg.yaml" ARCHIVE="$T/a.db" INBOX="$T/in" REPORTS="$T/out" LOG="$T/log/n.log" \
  sh "$(dirname "$0")/../../examples/nightly/strainwatch-nightly.sh"
check '[ $? -eq 0 ] && grep -q "strainwatch run exit 0" "$T/log/n.log" && grep -q "0 span period(s) due" "$T/log/n.log"' \
  "examples/nightly/strainwatch-nightly.sh runs the job and logs it"

# bad requests
"$BIN" -q run -a "$T/a.db" --inbox "$T/nowhere" -o "$T/out" 2> "$T/err"
check '[ $? -eq 66 ] && grep -q nowhere "$T/err"' "missing inbox: 66, named"
"$BIN" -q run -a "$T/a.db" -o "$T/out" 2> "$T/err"
check '[ $? -eq 64 ]' "no --inbox: 64"
# a span without calibration: named, left due, exit 1
"$BIN" -q simulate -o "$T/in2" --period 2026-09 --passages 3 --seed 1 > /dev/null 2>&1
"$BIN" -q run -a "$T/u.db" --inbox "$T/in2" -o "$T/u" > /dev/null 2> "$T/err"
check '[ $? -eq 1 ] && grep -q "span 2, period 2026-09: not reported" "$T/err" && grep -q calibrate "$T/err"' \
  "uncalibrated: named, exit 1"
check '[ "$(sqlite3 "$T/u.db" "select count(*) from reports")" = 0 ]' "and left due"
# a configured baseline: calibrated by run once a later period has passages
"$BIN" config show | sed 's/^  period: month$/  period: month\n  baseline: "2026-09"/; s/^    alpha_min_pct: 5$/    alpha_min_pct: 10/;
  s/^    alpha_max_pct: 50$/    alpha_max_pct: 40/; s/^    alpha_step_pct: 5$/    alpha_step_pct: 15/; s/^    fit_degree: 2$/    fit_degree: 1/' > "$T/based.yaml"
"$BIN" -q run -c "$T/based.yaml" -a "$T/b.db" --inbox "$T/in2" -o "$T/b" > /dev/null 2> "$T/err"
check '[ $? -eq 1 ] && [ "$(sqlite3 "$T/b.db" "select count(*) from calibrations")" = 0 ]' \
  "baseline period not over yet: no calibration, left due ($(tail -c 200 "$T/err"))"
"$BIN" -q simulate -o "$T/in2" --period 2026-10 --passages 3 --seed 2 > /dev/null 2>&1
"$BIN" -q run -c "$T/based.yaml" -a "$T/b.db" --inbox "$T/in2" -o "$T/b" > "$T/paths" 2> "$T/err"
check '[ $? -eq 0 ] && [ "$(sqlite3 "$T/b.db" "select baseline, span from calibrations")" = "2026-09|2" ] &&
       [ "$(sqlite3 "$T/b.db" "select count(*) from reports")" = 2 ]' \
  "assessment.baseline: run calibrates span 2 once 2026-10 arrived, reports both periods ($(tail -c 300 "$T/err"))"
finish
