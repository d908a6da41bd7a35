#!/bin/sh
# strainwatch simulate: determinism, record format, pinned mixes, bad arguments.
BIN=$1
. "$(dirname "$0")/lib/harness.sh"

# same seed, same bytes; another seed, other noise
"$BIN" -q simulate -o "$T/a" --period 2026-11 --passages 3 --seed 7 --truth > "$T/a.list" 2> "$T/err" || bad "simulate a: $(cat "$T/err")"
"$BIN" -q simulate -o "$T/b" --period 2026-11 --passages 3 --seed 7 --truth --jobs 1 > "$T/b.list" 2>&1 || bad "simulate b"
"$BIN" -q simulate -o "$T/c" --period 2026-11 --passages 3 --seed 8 > /dev/null 2>&1 || bad "simulate c"
check '[ "$(wc -l < "$T/a.list")" -eq 6 ]' "3 records and 3 truth files listed on stdout"
for f in "$T"/a/*.csv; do
  g="$T/b/$(basename "$f")"
  check 'cmp -s "$f" "$g"' "same seed, same bytes (2 threads vs 1): $(basename "$f")"
done
a1=$(ls "$T"/a/*span2*.csv | head -1)
c1=$(ls "$T"/c/*span2*.csv | head -1)
check '! cmp -s "$a1" "$c1"' "different seeds give different records"

# the record dialect of the README (Record formats)
check 'head -1 "$a1" | grep -qx "# strainwatch-record: 1"' "first line names the dialect"
for key in bridge span passage start_utc sample_rate_hz unit train speed_mps; do
  check 'grep -q "^# $key: " "$a1"' "header has $key"
done
check 'grep -q "^# unit: microstrain$" "$a1"' "unit microstrain"
check 'grep -q "^time_s,S01,S02,.*,S32$" "$a1"' "column line names the 32 sensors"
lines=$(grep -vc '^#' "$a1")
check '[ "$lines" -eq 16001 ]' "40 s at 400 Hz: 16000 samples plus the column line (got $lines)"
check 'ls "$T"/a/*.truth.csv > /dev/null 2>&1' "--truth writes truth files"
tr1=$(ls "$T"/a/*.truth.csv | head -1)
check 'head -1 "$tr1" | grep -qx "# strainwatch-truth: 1"' "truth file is marked"
check 'grep -q "defl_mid_mm_span2" "$tr1"' "truth has mid-span deflection"
check '[ -z "$(ls -A "$T/a" | grep "^\.")" ]' "no temporary files left"

# clean run: no noise, drift or irregularity: the record starts at zero strain
"$BIN" -q simulate -o "$T/d" --passages 1 --period 2026-11-03 --noise 0 --drift 0 --offset 0 --irregularity none --train CRH380A --speed 80 --load full > /dev/null 2>&1 || bad "clean simulate"
d1=$(ls "$T"/d/*.csv | head -1)
check 'grep -q "^# train: CRH380A$" "$d1"' "--train pins the train"
check 'grep -q "^# speed_mps: 80.00$" "$d1"' "--speed pins the speed"
check 'sed -n "/^time_s/{n;p;q}" "$d1" | grep -q "^0.0000,0.000,0.000"' "clean record starts at 0"
check 'grep -q "^# passage: 2026-11-03T" "$d1"' "passages fall in the period"
"$BIN" -q simulate -o "$T/h" --passages 1 --train HSLM-A4 --speed 70 > /dev/null 2>&1 && ok || bad "HSLM-A4 simulates"
"$BIN" -q simulate -o "$T/dm" --passages 1 --damage span=2,x=15.75,length=1.0,alpha=0.3 --truth > /dev/null 2>&1 && ok || bad "--damage simulates"
check 'grep -q "^# damage: span=2,x=15.75,length=1.0,alpha=0.3$" "$(ls "$T"/dm/*.truth.csv)"' "truth names the damage"

# bad arguments: exit code, one-line reason, nothing written
expect() {
  code=$1
  shift
  out="$T/bad"
  rm -rf "$out"
  "$BIN" simulate -o "$out" --passages 2 "$@" > "$T/stdout" 2> "$T/stderr"
  rc=$?
  [ "$rc" -eq "$code" ] && ok || bad "simulate $*: exit $rc, expected $code ($(cat "$T/stderr"))"
  [ -s "$T/stderr" ] && ok || bad "simulate $*: no reason given"
  [ ! -e "$out" ] || [ -z "$(ls -A "$out")" ] && ok || bad "simulate $*: left files behind"
}
expect 64 --speed 0
expect 64 --speed -5
expect 64 --speed 200
expect 64 --speed abc
expect 64 --train TGV
expect 64 --load crowded
expect 64 --damage span=2,x=40,length=1,alpha=0.3
expect 64 --damage span=2,x=15,length=1,alpha=0.99
expect 64 --damage span=4,x=15,length=1,alpha=0.3
expect 64 --damage span=2,x=15
expect 64 --irregularity bumpy
expect 64 --period 2026-13
expect 64 --noise -1
expect 64 --passages 0
printf 'bridge: [\n' > "$T/broken.yaml"
expect 78 -c "$T/broken.yaml"
# an output folder that cannot be created (a file stands in the way)
touch "$T/file"
"$BIN" simulate -o "$T/file/sub" --passages 1 > /dev/null 2> "$T/stderr"
rc=$?
[ "$rc" -eq 73 ] && ok || bad "unwritable DIR: exit $rc, expected 73"
grep -q "cannot create" "$T/stderr" && ok || bad "unwritable DIR: reason"

finish
