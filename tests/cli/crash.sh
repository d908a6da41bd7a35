#!/bin/sh
# Crash safety of the nightly job. 'run' (ingest, calibration against the configured
# baseline, assessment and reports of two periods) is killed with SIGKILL at many
# points, each found by what it has printed so far, and run again: the archive
# passes PRAGMA integrity_check, holds every passage once, and the reports equal an
# uninterrupted run's. Two runs started at once on one archive: one refuses, naming
# the other, and nothing is corrupted. A full disk and a file size limit give a
# clear error, exit 74, a consistent archive and no half-written report.
BIN=$1
. "$(dirname "$0")/lib/harness.sh"
export SOURCE_DATE_EPOCH=1765000000
P=5
[ "${SW_QUICK:-0}" = 1 ] && P=4
make_line "$T/l" 1 1
# 7 degrees and 0.2 m elements: a calibration of some 0.7 s, long enough to hit on a
# loaded machine (with the default mesh it took 0.09 s, and a kill 'calibrating 0'
# could land after it)
sed -i 's/alpha_step_pct: 15/alpha_step_pct: 5/' "$T/l/bridge-1.yaml"
printf 'mesh:\n  max_element_m: 0.2\n  modes: 10\n' >> "$T/l/bridge-1.yaml"
CFG="$T/l/bridge-1.yaml"
simulate_line "$T/l" "$T/in" 1 $P || bad "simulate"
run() { "$BIN" run -c "$CFG" -a "$1" --inbox "$T/in" -o "$2"; }

run "$T/ref.db" "$T/ref" > /dev/null 2> "$T/ref.err"
check '[ $? -eq 0 ] && grep -q "calibrating against baseline 2026-10" "$T/ref.err" && [ -f "$T/ref/viaduct-1/span-1/2026-11/report.pdf" ]' \
  "an uninterrupted run calibrates and reports both periods ($(tail -c 300 "$T/ref.err"))"

# the archive is whole: integrity, every passage once, one calibration, both reports
whole() {
  [ "$(sqlite3 "$1" "pragma integrity_check")" = ok ] &&
    [ "$(sqlite3 "$1" "select count(*), count(distinct passage) from passages")" = "$((2 * P))|$((2 * P))" ] &&
    [ "$(sqlite3 "$1" "select count(*) from sensor_features")" = "$((2 * P * 5))" ] &&
    [ "$(sqlite3 "$1" "select count(*) from calibrations")" = 1 ] &&
    [ "$(sqlite3 "$1" "select count(*) from reports")" = 2 ]
}
check 'whole "$T/ref.db"' "the reference archive is whole"

# kill points: "MARKER DELAY" = when stderr shows MARKER (- : at once), wait DELAY s
# (the ingest of the ten records takes 0.02-0.2 s, the calibration about 0.7 s: 0.1 s
# is inside the ingest or the calibration's start)
points="- 0.1|- 0.2|- 0.5|calibrating 0|calibrating 0.4|1/2 0|1/2 1|2/2 0|2/2 1.2|2/2 3"
# the sanitizer build (SW_QUICK): one point in each phase (ingest, calibration, each
# report), the recovery's path under the sanitizers; the release build runs them all
[ "${SW_QUICK:-0}" = 1 ] && points="- 0.1|calibrating 0|1/2 0.5|2/2 0"
phases=""
IFS='|'
for pt in $points; do
  IFS=' '
  set -- $pt
  marker=$1
  delay=$2
  rm -rf "$T/k" "$T/k.db"*
  # the program itself in the background (not a shell function: $! must be its pid)
  "$BIN" run -c "$CFG" -a "$T/k.db" --inbox "$T/in" -o "$T/k" > /dev/null 2> "$T/k.err" &
  pid=$!
  if [ "$marker" != - ]; then
    i=0
    while ! grep -q "$marker" "$T/k.err" && kill -0 $pid 2> /dev/null && [ $i -lt 6000 ]; do sleep 0.01; i=$((i + 1)); done
  fi
  sleep "$delay"
  kill -9 $pid 2> /dev/null
  wait $pid 2> /dev/null
  # the phase it was in when killed
  if grep -q "span period(s) due" "$T/k.err"; then phase=finished
  elif grep -q "2/2 span" "$T/k.err"; then phase=report-2
  elif grep -q "1/2 span" "$T/k.err"; then phase=report-1
  elif grep -q "calibrating" "$T/k.err"; then phase=calibration
  else phase=ingest; fi
  phases="$phases $phase"
  run "$T/k.db" "$T/k" > /dev/null 2> "$T/k2.err"
  check '[ $? -eq 0 ]' "rerun after SIGKILL in $phase ($marker +$delay s) exits 0 ($(tail -c 200 "$T/k2.err"))"
  check 'whole "$T/k.db"' "archive whole after SIGKILL in $phase ($marker +$delay s): $(sqlite3 "$T/k.db" "pragma integrity_check; select count(*) from passages; select count(*) from calibrations" | tr "\n" " ")"
  check 'diff -r -x .site-cache -x "run-summary*.json" "$T/ref" "$T/k" > "$T/d"' "reports equal the uninterrupted run after SIGKILL in $phase ($marker +$delay s): $(head -3 "$T/d" 2> /dev/null)"
  check '[ -z "$(find "$T/k" -name "*.tmp-*" -o -name "*.old-*" -o -name ".*.tmp*")" ]' "no temporary left ($phase)"
  IFS='|'
done
IFS=' '
for want in ingest calibration report-1 report-2; do
  check 'echo "$phases" | grep -q "$want"' "killed at least once during $want (phases hit:$phases)"
done
# a kill between a file's writing and its rename (seen on a slow disk: in the fsync of
# run-summary.json, the run's last file) leaves ".NAME.tmpPID": the file's next
# writing removes it, as it does any killed writer's temporary of that file
sh -c 'exit 0' &
gone=$!
wait $gone
: > "$T/ref/.run-summary.json.tmp$gone"
run "$T/ref.db" "$T/ref" > /dev/null 2> "$T/ref2.err"
check '[ $? -eq 0 ] && [ ! -e "$T/ref/.run-summary.json.tmp$gone" ] && [ -s "$T/ref/run-summary.json" ]' \
  "a killed writer's temporary of run-summary.json removed by the next run ($(tail -c 200 "$T/ref2.err"))"

# two runs started at once on one archive
rm -rf "$T/c" "$T/c.db"*
"$BIN" run -c "$CFG" -a "$T/c.db" --inbox "$T/in" -o "$T/c" > /dev/null 2> "$T/c1.err" &
p1=$!
"$BIN" run -c "$CFG" -a "$T/c.db" --inbox "$T/in" -o "$T/c" > /dev/null 2> "$T/c2.err" &
p2=$!
wait $p1
r1=$?
wait $p2
r2=$?
check '{ [ $r1 -eq 0 ] && [ $r2 -eq 75 ]; } || { [ $r1 -eq 75 ] && [ $r2 -eq 0 ]; }' "two runs at once: one works (0), one refuses (75): $r1 $r2"
check 'cat "$T/c1.err" "$T/c2.err" | grep -q "another strainwatch process (pid [0-9]*) is at work on it; this one stops"' \
  "the refusal names the other process: $(cat "$T/c1.err" "$T/c2.err" | grep -m1 "another")"
check 'whole "$T/c.db" && diff -r -x .site-cache -x "run-summary*.json" "$T/ref" "$T/c" > /dev/null' "nothing corrupted: the archive whole, the reports as uninterrupted"

# a file size limit while writing the reports (the archive keeps them due); sh's
# ulimit -f counts 512-byte blocks: 250 KB, more than the archive, less than a report
rm -rf "$T/f" "$T/f.db"*
cp "$T/ref.db" "$T/f.db"
sqlite3 "$T/f.db" "delete from reports"
(ulimit -f 500 && run "$T/f.db" "$T/f") > /dev/null 2> "$T/f.err"
check '[ $? -eq 74 ] && grep -q "File too large" "$T/f.err"' "ulimit -f: exit 74, 'File too large' ($(grep -m1 error "$T/f.err"))"
check '[ "$(sqlite3 "$T/f.db" "pragma integrity_check")" = ok ] && [ "$(sqlite3 "$T/f.db" "select count(*) from reports")" = 0 ]' \
  "the archive intact, the reports still due"
check '[ -z "$(find "$T/f" -name "*.tmp-*" -o -name ".*.tmp*")" ] && [ -z "$(find "$T/f" -name report.pdf)" ]' "no half-written report"
run "$T/f.db" "$T/f" > /dev/null 2>&1
check '[ $? -eq 0 ] && whole "$T/f.db" && diff -r -x .site-cache -x "run-summary*.json" "$T/ref" "$T/f" > /dev/null' "without the limit the rerun completes them, as uninterrupted"

# a full disk: the archive, then the reports, on a small tmpfs (needs root to mount)
if [ "$(id -u)" -eq 0 ] && mkdir -p "$T/tfs" && mount -t tmpfs -o size=160k tmpfs "$T/tfs" 2> /dev/null; then
  trap 'umount "$T/tfs" 2> /dev/null; rm -rf "$T"' EXIT
  "$BIN" -q ingest -c "$CFG" -a "$T/tfs/a.db" "$T/in" > /dev/null 2> "$T/t.err"
  check '[ $? -eq 74 ] && grep -q "disk full" "$T/t.err"' "archive on a full disk: exit 74, 'disk full' ($(grep -m1 error "$T/t.err"))"
  n=$(sqlite3 "$T/tfs/a.db" "select count(*) from passages")
  check '[ "$(sqlite3 "$T/tfs/a.db" "pragma integrity_check")" = ok ] && [ "$n" -lt $((2 * P)) ] &&
         [ "$(sqlite3 "$T/tfs/a.db" "select count(*) from sensor_features")" = $((n * 5)) ]' \
    "consistent: $n whole passages, none half-stored"
  umount "$T/tfs"
  mount -t tmpfs -o size=400k tmpfs "$T/tfs"
  cp "$T/ref.db" "$T/r.db"
  sqlite3 "$T/r.db" "delete from reports"
  run "$T/r.db" "$T/tfs/out" > /dev/null 2> "$T/t.err"
  check '[ $? -eq 74 ] && grep -q "No space left on device" "$T/t.err"' "reports on a full disk: exit 74, 'No space left on device' ($(grep -m1 error "$T/t.err"))"
  check '[ -z "$(find "$T/tfs/out" -name "*.tmp-*" -o -name ".*.tmp*")" ] && [ "$(sqlite3 "$T/r.db" "select count(*) from reports")" -lt 2 ]' \
    "no half-written report, the unwritten ones still due"
  umount "$T/tfs"
else
  echo "note: not root or no tmpfs: the full-disk cases are left out"
fi
finish
