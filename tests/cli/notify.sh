#!/bin/sh
# Telling someone (issue 24): run with a notify section whose command is a script
# that records every call (its SW_ variables, a file a call) and whose mail goes to a
# sendmail stand-in (its arguments and the message). A healthy baseline month and a
# month with a 30 % zone at S01 (run.sh's degradation): the change of span 2 from
# good is told exactly once, with the variables of the assessment run wrote; a second
# run over the same records tells nobody, nor does a re-assessment of the month that
# keeps its condition; a failing command and a missing sendmail are logged, recorded
# in the summary and leave run's exit code 0. The night's summary is checked with
# python3. Usage: sh notify.sh BIN DATADIR
BIN=$1
. "$(dirname "$0")/lib/harness.sh"
export SOURCE_DATE_EPOCH=1765000000
NP=8
[ "${SW_QUICK:-0}" = 1 ] && NP=6

cat > "$T/rec.sh" << 'EOF'
#!/bin/sh
# one file per call: the SW_ variables of its environment, sorted
n=$(ls "$REC_DIR" | grep -c '^call-')
env | grep '^SW_' | sort > "$REC_DIR/call-$((n + 1)).env"
printf 'args:%s\n' "$*" >> "$REC_DIR/call-$((n + 1)).env"
echo "rec.sh: call $((n + 1))"
exit "${REC_EXIT:-0}"
EOF
cat > "$T/sendmail" << 'EOF'
#!/bin/sh
n=$(ls "$REC_DIR" | grep -c '^mail-.*\.txt$')
echo "$@" > "$REC_DIR/mail-$((n + 1)).args"
cat > "$REC_DIR/mail-$((n + 1)).txt"
EOF
chmod +x "$T/rec.sh" "$T/sendmail"
mkdir -p "$T/calls"
export REC_DIR="$T/calls"

# run calibrates span 2 on the baseline once the later month has passages (run.sh's small grid)
"$BIN" config show | sed 's/^  period: month$/  period: month\n  baseline: "2026-09"/; s/^    alpha_min_pct: 5$/    alpha_min_pct: 10/;
  s/^    alpha_max_pct: 50$/    alpha_max_pct: 40/; s/^    alpha_step_pct: 5$/    alpha_step_pct: 15/; s/^    fit_degree: 2$/    fit_degree: 1/' |
  sed '/^notify:$/,$d' > "$T/base.yaml"
# the condition's events only: a gauge the month's degradation leaves undecided would be
# told of too (its path: tests/test_notify.c)
notify_cfg() { # notify_cfg COMMAND-LIST SENDMAIL > FILE
  cat "$T/base.yaml"
  printf 'notify:\n  command: %s\n  events: [condition]\n  timeout_s: 20\n  mail:\n    to: [duty@example.org, bridges@example.org]\n    from: strainwatch@example.org\n    sendmail: "%s"\n' "$1" "$2"
}
notify_cfg "[\"$T/rec.sh\", \"first arg\", \"--x\"]" "$T/sendmail" > "$T/cfg.yaml"
"$BIN" -q simulate -o "$T/in/sep" --period 2026-09 --passages $NP --seed 1 > /dev/null 2>&1 || bad "simulate baseline"
"$BIN" -q simulate -o "$T/in/nov" --period 2026-11 --passages $NP --seed 3 \
  --damage span=2,x=4.3,length=1,alpha=0.3 > /dev/null 2>&1 || bad "simulate november"

"$BIN" run -c "$T/cfg.yaml" -a "$T/a.db" --inbox "$T/in" -o "$T/out" > "$T/paths" 2> "$T/err"
check '[ $? -eq 0 ]' "run exits 0 ($(tail -c 300 "$T/err"))"
A=$T/out/yang-zhuang/span-2/2026-11/assessment.json
js() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" "$@"; }
new=$(js "$A" condition)
why=$(js "$A" condition_reasons)
check '[ "$new" != good ] && [ -n "$new" ]' "the damaged month is not good ($new): a change to tell"
check '[ "$(ls "$T/calls" | grep -c "^call-")" = 1 ]' "one call for the one change: $(ls "$T/calls")"
C=$T/calls/call-1.env
var() { sed -n "s/^$1=//p" "$C"; }
check '[ "$(var SW_EVENT)" = condition ] && [ "$(var SW_BRIDGE)" = yang-zhuang ] && [ "$(var SW_SPAN)" = 2 ] &&
       [ "$(var SW_PERIOD)" = 2026-11 ]' "event, bridge, span and period: $(cat "$C")"
check '[ "$(var SW_OLD_CONDITION)" = good ] && [ "$(var SW_NEW_CONDITION)" = "$new" ]' \
  "old good, new the assessment's $new: $(grep CONDITION "$C")"
check '[ "$(var SW_REASONS)" = "$why" ] && [ -n "$why" ]' "the reasons, one line: $(var SW_REASONS)"
nr=$(python3 -c "import sys; print(len(sys.argv[1].split('; ')))" "$why")
check '[ "$(var SW_REASON_COUNT)" = "$nr" ]' "their count $nr: $(var SW_REASON_COUNT)"
check '[ "$(var SW_REPORT)" = "$T/out/yang-zhuang/span-2/2026-11/report.pdf" ] && [ -s "$(var SW_REPORT)" ] &&
       [ "$(var SW_ASSESSMENT)" = "$A" ]' "the report's and the assessment's paths: $(var SW_REPORT) $(var SW_ASSESSMENT)"
check '[ -z "$(var SW_SENSOR)" ] && grep -q "^args:first arg --x$" "$C"' "no sensor; the arguments as configured, no shell"
check 'grep -q "^rec.sh: call 1$" "$T/err" && ! grep -q "rec.sh" "$T/paths"' "the command's output on stderr, not among the paths"
# the mail: sendmail -t -oi, the headers and the body
M=$T/calls/mail-1.txt
check '[ "$(ls "$T/calls" | grep -c "^mail-.*txt$")" = 1 ] && [ "$(cat "$T/calls/mail-1.args")" = "-t -oi" ]' \
  "one mail through sendmail -t -oi: $(cat "$T/calls/mail-1.args" 2> /dev/null)"
check 'head -1 "$M" | grep -qx "To: duty@example.org, bridges@example.org" && grep -qx "From: strainwatch@example.org" "$M"' \
  "To: and From: ($(head -3 "$M"))"
check 'grep -qx "Subject: strainwatch: yang-zhuang span 2 2026-11: $new" "$M"' "the subject names bridge, span, period and $new"
# shellcheck disable=SC2034 # used in the check below
first=$(python3 -c "import sys; print(sys.argv[1].split('; ')[0])" "$why")
check 'sed "1,/^$/d" "$M" | grep -qxF -- "- $first" && sed "1,/^$/d" "$M" | grep -qx "Report: $T/out/yang-zhuang/span-2/2026-11/report.pdf"' \
  "the body lists the reasons and the report"
# the summary
S=$T/out/run-summary.json
python3 - "$S" "$NP" "$new" > "$T/sum" 2>&1 << 'PY'
import json, sys
s, n, new = json.load(open(sys.argv[1])), int(sys.argv[2]), sys.argv[3]
def want(ok, what):
    print("ok" if ok else "bad " + what)
ing = s["ingested"]
want(ing["files"] == 2 * n and ing["passages"] == 2 * n and ing["rejected"] == 0, "ingested %s" % ing)
want(sorted((x["period"], x["passages"]) for x in ing["spans"]) == [("2026-09", n), ("2026-11", n)],
     "passages per span and period %s" % ing["spans"])
want([(a["period"], a["condition"]) for a in s["assessed"]] == [("2026-09", "good"), ("2026-11", new)],
     "assessed %s" % s["assessed"])
want([(c["period"], c["old_condition"], c["new_condition"]) for c in s["changed"]] == [("2026-11", "good", new)],
     "changed %s" % s["changed"])
nt = s["notified"]
want(len(nt) == 1 and nt[0]["event"] == "condition" and nt[0]["command"]["exit_status"] == 0 and
     nt[0]["mail"]["exit_status"] == 0, "notified %s" % nt)
want(s["errors"] == [] and s["rejected"] == [] and s["waiting"] == [], "no errors %s" % s["errors"])
want(s["generated"] == "2025-12-06 05:46 UTC" and s["bridge"] == "yang-zhuang", "generated from SOURCE_DATE_EPOCH")
PY
check '! grep -v "^ok$" "$T/sum"' "the summary: $(grep -v '^ok$' "$T/sum")"
check '[ "$(sqlite3 "$T/a.db" "select kind, period, old_condition, new_condition, command from notifications")" = "condition|2026-11|good|$new|exit 0" ]' \
  "the archive keeps what was told"

# the same records again: nobody is told
cp "$S" "$T/summary-1.json"
"$BIN" run -c "$T/cfg.yaml" -a "$T/a.db" --inbox "$T/in" -o "$T/out" > /dev/null 2> "$T/err"
check '[ $? -eq 0 ] && [ "$(ls "$T/calls" | wc -l)" = 3 ]' "a second run calls nothing: $(ls "$T/calls")"
check 'python3 -c "import json,sys; s = json.load(open(sys.argv[1])); sys.exit(s[\"notified\"] or s[\"assessed\"] or s[\"ingested\"][\"duplicates\"] != 2 * int(sys.argv[2]))" "$S" "$NP"' \
  "its summary: duplicates, nothing assessed or notified"
# one more record of november: re-assessed, the same condition, nobody told
"$BIN" -q simulate -o "$T/in/nov2" --period 2026-11 --passages 1 --seed 9 \
  --damage span=2,x=4.3,length=1,alpha=0.3 > /dev/null 2>&1 || bad "simulate one more"
"$BIN" run -c "$T/cfg.yaml" -a "$T/a.db" --inbox "$T/in" -o "$T/out" > /dev/null 2> "$T/err"
again=$(js "$A" condition)
check '[ "$again" = "$new" ] && [ "$(ls "$T/calls" | wc -l)" = 3 ]' \
  "a re-assessment keeping its condition ($again) calls nothing: $(ls "$T/calls")"

# a failing command and a missing sendmail: logged, in the summary, exit 0; the
# archive forgets november's notification and report, so it is told again
sqlite3 "$T/a.db" "delete from notifications; delete from reports where period = '2026-11'"
notify_cfg "[\"$T/rec.sh\"]" "$T/no-sendmail" > "$T/fail.yaml"
REC_EXIT=3 "$BIN" run -c "$T/fail.yaml" -a "$T/a.db" --inbox "$T/in" -o "$T/out" > /dev/null 2> "$T/err"
check '[ $? -eq 0 ]' "a failing notification leaves the exit code 0 ($(tail -c 300 "$T/err"))"
check 'grep -q "period 2026-11: the notify command failed (condition event): exit 3" "$T/err" &&
       grep -q "the notify mail failed (condition event): not found" "$T/err"' "both failures named on stderr: $(grep notify "$T/err")"
check '[ "$(ls "$T/calls" | grep -c "^call-")" = 2 ] && [ "$(ls "$T/calls" | grep -c "^mail-.*txt$")" = 1 ]' \
  "the command called once more, no mail sent: $(ls "$T/calls")"
check 'python3 -c "import json,sys; s = json.load(open(sys.argv[1])); n = s[\"notified\"]; sys.exit(not (len(n) == 1 and n[0][\"command\"][\"exit_status\"] == 3 and n[0][\"mail\"][\"exit_status\"] is None and len(s[\"errors\"]) == 2 and s[\"notifications\"] == {\"sent\": 1, \"failed\": 2}))" "$S"' \
  "the summary's notified and errors: $(python3 -c "import json,sys; s = json.load(open(sys.argv[1])); print(s['notified'], s['errors'])" "$S")"
check '[ "$(sqlite3 "$T/a.db" "select command, mail from notifications")" = "exit 3|not found: No such file or directory" ]' \
  "the archive records what they came to"

# the README's example command on a recorded call's variables: one line in its log
(
  while IFS= read -r kv; do
    case $kv in SW_*) export "${kv?}" ;; esac
  done < "$T/calls/call-1.env"
  SW_NEW_CONDITION=watch NOTIFY_LOG="$T/notify.log" sh "$(dirname "$0")/../../examples/nightly/notify-duty.sh"
)
check '[ $? -eq 0 ] && grep -q "yang-zhuang span 2 2026-11: good -> watch" "$T/notify.log"' \
  "examples/nightly/notify-duty.sh logs the event: $(cat "$T/notify.log" 2> /dev/null)"
finish
