#!/bin/sh
# strainwatch ingest: good records in, bad ones turned away with file, line, column
# and reason, duplicates recognised, Windows exports and logger dialects read, and a
# kill -9 in the middle repaired by a rerun.
BIN=$1
. "$(dirname "$0")/lib/harness.sh"
q() { sqlite3 "$1" "$2"; }

"$BIN" -q simulate -o "$T/rec" --period 2026-11 --passages 3 --seed 11 --truth > /dev/null 2>&1 || bad "simulate"
"$BIN" ingest -a "$T/a.db" "$T/rec" > "$T/out" 2> "$T/err"
check '[ $? -eq 0 ]' "ingest of good records exits 0 ($(cat "$T/err"))"
check 'grep -q "^ingested=3 duplicates=0 rejected=0 skipped=3$" "$T/out"' "3 passages in, truth files skipped: $(cat "$T/out")"
check '[ "$(q "$T/a.db" "select count(*) from passages")" -eq 3 ]' "3 passages archived"
check '[ "$(q "$T/a.db" "select count(*) from sensor_features")" -eq 96 ]' "32 sensor rows each"
check '[ "$(q "$T/a.db" "pragma integrity_check")" = ok ]' "integrity"
check '[ "$(q "$T/a.db" "select count(*) from passages where train = declared_train")" -eq 3 ]' "trains identified as declared"
check '[ "$(q "$T/a.db" "select count(*) from passages where period = '"'"'2026-11'"'"'")" -eq 3 ]' "period assigned"
# the same files again, and a renamed copy: nothing new
"$BIN" ingest -a "$T/a.db" "$T/rec" > "$T/out" 2>&1
check 'grep -q "ingested=0 duplicates=3 rejected=0" "$T/out"' "rerun is a no-op"
one=$(ls "$T"/rec/*span2*.csv | head -1)
mkdir -p "$T/renamed" && cp "$one" "$T/renamed/other-name.csv"
"$BIN" ingest -a "$T/a.db" "$T/renamed" > "$T/out" 2>&1
check 'grep -q "ingested=0 duplicates=1" "$T/out"' "renamed copy recognised by content"
check '[ "$(q "$T/a.db" "select count(*) from passages")" -eq 3 ]' "still 3 passages"

# a Windows export: byte-order mark and CRLF line ends
mkdir -p "$T/win"
printf '\357\273\277' > "$T/win/w.csv"
sed 's/$/\r/' "$one" >> "$T/win/w.csv"
"$BIN" ingest -a "$T/w.db" "$T/win" > "$T/out" 2> "$T/err"
check 'grep -q "ingested=1" "$T/out"' "BOM and CRLF read ($(cat "$T/err"))"

# broken records: exit 1, the reason with file and line, the others still in
mkdir -p "$T/bad"
n=0
mk() { n=$((n + 1)); f="$T/bad/$1.csv"; shift; eval "$*" > "$f"; }
expect() { # name fragment
  n=$((n + 1))
  db="$T/b-$1-$n.db"
  "$BIN" ingest -a "$db" "$T/bad/$1.csv" > "$T/out" 2> "$T/err"
  rc=$?
  [ "$rc" -eq 1 ] && ok || bad "$1: exit $rc, expected 1"
  grep -qF -- "$2" "$T/err" && ok || bad "$1: no \"$2\" in: $(cat "$T/err")"
  grep -qF -- "$T/bad/$1.csv" "$T/err" && ok || bad "$1: the message does not name the file"
  [ "$(q "$db" "select count(*) from rejections")" -eq 1 ] && ok || bad "$1: rejection not archived"
  [ "$(q "$db" "select count(*) from passages")" -eq 0 ] && ok || bad "$1: a passage went in"
}
hdr=$(grep -c '^#' "$one")                # header lines
first=$((hdr + 2))                        # first data line
mk empty ': '
expect empty "empty file"
mk truncated "head -c 200000 '$one'"
expect truncated "truncated"
mk no-start "grep -v '^# start_utc' '$one'"
expect no-start "missing header field 'start_utc'"
mk bad-start "sed 's/^# start_utc: .*/# start_utc: yesterday/' '$one'"
expect bad-start "start_utc: 'yesterday'"
mk no-format "sed 1d '$one'"
expect no-format "strainwatch-record"
mk text-cell "awk -F, -v OFS=, 'NR==$first+100 {\$5=\"abc\"} {print}' '$one'"
expect text-cell ":$((first + 100)):"
expect text-cell "'abc' is not a number"
mk nan-cell "awk -F, -v OFS=, 'NR==$first+7 {\$3=\"NaN\"} {print}' '$one'"
expect nan-cell "NaN"
expect nan-cell ":$((first + 7)):"
mk columns "awk -F, -v OFS=, 'NR==$first+9 {NF=NF-1} {print}' '$one'"
expect columns ":$((first + 9)): 32 columns, expected 33"
mk time-order "awk -F, -v OFS=, 'NR==$first+20 {\$1=\"0.0100\"} {print}' '$one'"
expect time-order "expected time increasing"
mk time-gap "awk -F, -v OFS=, 'NR==$first+20 {\$1=sprintf(\"%.4f\", \$1+0.0015)} {print}' '$one'"
expect time-gap "sample missing or duplicated"
mk time-rate "awk -F, -v OFS=, 'NR>=$first+20 {\$1=sprintf(\"%.4f\", \$1+0.5)} {print}' '$one'"
expect time-rate "time column advances at"
mk rate "sed 's/^# sample_rate_hz: 400/# sample_rate_hz: 500/' '$one'"
expect rate "sample-rate mismatch"
mk rate-config "awk -F, -v OFS=, '/^# sample_rate_hz/ {print \"# sample_rate_hz: 200\"; next} /^[0-9]/ {\$1=sprintf(\"%.4f\", \$1*2)} {print}' '$one'"
expect rate-config "records.rate_hz"
mk unknown-sensor "sed 's/^time_s,S01,/time_s,S99,/' '$one'"
expect unknown-sensor "unknown sensor column 'S99'"
mk short "head -n 3000 '$one'"
expect short "shorter than one passage"
mk no-train "head -n 1800 '$one'"
expect no-train "no train in the record"
mk binary "head -c 5000 /dev/urandom"
expect binary "$T/bad/binary.csv"

# a faulty channel is left out, the passage kept
mkdir -p "$T/faulty"
awk -F, -v OFS=, -v first="$first" 'NR>=first {$8="1.000"} {print}' "$one" > "$T/faulty/f.csv"
"$BIN" ingest -a "$T/f.db" "$T/faulty" > "$T/out" 2> "$T/err"
check '[ $? -eq 0 ]' "a flat channel does not reject the passage"
check 'grep -q "sensor S07 left out" "$T/err"' "the flat channel is named: $(cat "$T/err")"
check '[ "$(q "$T/f.db" "select count(*) from faulty_sensors")" -eq 1 ]' "faulty sensor archived"

# good and bad together: the good go in, exit 1
mkdir -p "$T/mixed"
cp "$T"/rec/*.csv "$T/mixed/" && cp "$T/bad/nan-cell.csv" "$T/bad/columns.csv" "$T/mixed/"
"$BIN" ingest -a "$T/m.db" "$T/mixed" > "$T/out" 2> "$T/err"
check '[ $? -eq 1 ]' "mixed folder exits 1"
check 'grep -q "ingested=3 duplicates=0 rejected=2" "$T/out"' "3 in, 2 rejected: $(cat "$T/out")"

# a logger's dialect: semicolons, decimal comma, "name [unit]" columns in nanostrain,
# its own time column and header keys, and the trigger time in a sidecar file
"$BIN" config show > "$T/dialect.yaml"
cat >> "$T/dialect.yaml" <<'EOF'
dialects:
  - name: logger-x
    files: "*.dat"
    delimiter: ";"
    decimal: ","
    header_lines: 2
    comment_prefix: ""
    unit_in_names: true
    unit: nanostrain
    time_column: "Zeit"
    span: 2
    keys: {start_utc: "Startzeit", train: "Zug", speed_mps: "v", passage: "Ereignis", rate_hz: "Rate"}
    sidecar: ".meta"
    columns:
EOF
for k in $(seq 1 32); do printf '      - {column: "DMS%02d", sensor: S%02d}\n' "$k" "$k" >> "$T/dialect.yaml"; done
mkdir -p "$T/logger"
start=$(sed -n 's/^# start_utc: //p' "$one")
{
  echo "Messung Brücke Yang Zhuang"
  echo "Rate=400"
  printf 'Zeit [s]'; for k in $(seq 1 32); do printf ';DMS%02d [nm/m]' "$k"; done; echo
  grep -v '^#' "$one" | tail -n +2 | awk -F, '{ printf "%s", $1; for (i = 2; i <= NF; i++) printf ";%.1f", $i * 1000; print "" }' | sed 's/\./,/g'
} > "$T/logger/ev1.dat"
printf 'Startzeit: %s\nZug: CRH2\nEreignis: logger-0001\n' "$start" > "$T/logger/ev1.meta"
"$BIN" ingest -c "$T/dialect.yaml" -a "$T/d.db" "$T/logger" > "$T/out" 2> "$T/err"
check 'grep -q "ingested=1" "$T/out"' "logger dialect read: $(cat "$T/out" "$T/err")"
check '[ "$(q "$T/d.db" "select train from passages")" = CRH2 ]' "the logger's passage identified as CRH2"
check '[ "$(q "$T/d.db" "select passage from passages")" = logger-0001 ]' "passage id from the sidecar"
rm "$T/logger/ev1.meta"
"$BIN" ingest -c "$T/dialect.yaml" -a "$T/d2.db" "$T/logger" > "$T/out" 2> "$T/err"
check 'grep -q "needs its sidecar" "$T/err"' "missing sidecar named: $(cat "$T/err")"

# a monitoring export: tab-separated, CRLF, a date and a time column day first with
# milliseconds in local time (+08:00), strain in m/m named "G01 (m/m)", columns nobody
# needs (one named in the map as ignored, one unknown); rate (400 Hz) and start from
# the stamps
"$BIN" config show > "$T/export.yaml"
cat >> "$T/export.yaml" <<'EOF'
dialects:
  - name: monitor
    files: "*.txt"
    delimiter: tab
    header_lines: 1
    unit_in_names: true
    time_columns: [Date, Time]
    time_format: "%d-%m-%Y %H:%M:%S"
    time_zone: "+08:00"
    span: 2
    ignore_unknown_columns: true
    columns:
      - {column: "Battery (V)", kind: ignore}
EOF
for k in $(seq 1 32); do printf '      - {column: "G%02d (m/m)", id: S%02d}\n' "$k" "$k" >> "$T/export.yaml"; done
mkdir -p "$T/export"
day=$(date -u -d "$start + 8 hours" +%d-%m-%Y)
nextday=$(date -u -d "$start + 32 hours" +%d-%m-%Y)
sod=$(( $(date -u -d "$start + 8 hours" +%s) % 86400 ))
{
  printf 'Station Yang Zhuang\tExport\r\n'
  printf 'Date\tTime\tBattery (V)'; for k in $(seq 1 32); do printf '\tG%02d (m/m)' "$k"; done; printf '\tT_box\r\n'
  grep -v '^#' "$one" | tail -n +2 | awk -F, -v day="$day" -v nd="$nextday" -v sod="$sod" '{
    ms = int($1 * 1000 + 0.5); s = sod + int(ms / 1000); d = day
    if (s >= 86400) { s -= 86400; d = nd }
    printf "%s\t%02d:%02d:%02d.%03d\t12.5", d, int(s / 3600), int(s / 60) % 60, s % 60, ms % 1000
    for (i = 2; i <= NF; i++) printf "\t%.6e", $i * 1e-6
    printf "\t21.5\r\n" }'
} > "$T/export/ev1.txt"
"$BIN" ingest -c "$T/export.yaml" -a "$T/x.db" "$T/export" > "$T/out" 2> "$T/err"
check 'grep -q "ingested=1" "$T/out"' "monitoring export read: $(cat "$T/out" "$T/err")"
check '[ "$(q "$T/x.db" "select start_utc from passages")" = "$start" ]' "start from the stamps, +08:00 taken off: $(q "$T/x.db" "select start_utc from passages") for $start"
check '[ "$(q "$T/x.db" "select train from passages")" = CRH2 ]' "the export's passage identified as CRH2"

# a train the archive does not know (a custom one simulated, ingested with the
# preset's library): the passage is kept, named as not recognised
"$BIN" config show > "$T/emu.yaml"
cat >> "$T/emu.yaml" <<'EOF'
trains:
  - name: EMU3
    cars:
      - {length_m: 20, axles_m: [2.0, 4.0, 16.0, 18.0], axle_loads_N: [110000, 110000, 110000, 110000]}
      - {length_m: 20, axles_m: [2.0, 4.0, 16.0, 18.0], axle_loads_N: [110000, 110000, 110000, 110000]}
      - {length_m: 20, axles_m: [2.0, 4.0, 16.0, 18.0], axle_loads_N: [110000, 110000, 110000, 110000]}
EOF
"$BIN" -q simulate -c "$T/emu.yaml" -o "$T/emu" --passages 1 --train EMU3 --speed 70 > /dev/null 2>&1 || bad "simulate EMU3"
"$BIN" ingest -a "$T/u.db" "$T/emu" > "$T/out" 2> "$T/err"
check '[ $? -eq 0 ]' "an unknown train is not a rejection: $(cat "$T/err")"
check 'grep -q "declared train EMU3, identified unknown" "$T/err"' "the train in no library is named: $(cat "$T/err")"
check 'grep -q "a train in no library, measured: " "$T/err"' "what was measured is said: $(cat "$T/err")"
check '[ "$(q "$T/u.db" "select count(*) from passages where train = '"'unknown'"' and abs(speed_mps - 70) < 1.4 and speed_u_mps > 0 and method like '"'measured%'"'")" -eq 1 ]' "kept as unknown, its speed measured within 2 %: $(q "$T/u.db" "select train, speed_mps, method from passages")"
"$BIN" ingest -c "$T/emu.yaml" -a "$T/u2.db" "$T/emu" > "$T/out" 2> "$T/err"
check '[ "$(q "$T/u2.db" "select train from passages")" = EMU3 ]' "known to a configuration that has it"

# kill -9 in the middle, then a rerun: the same archive as an uninterrupted run
"$BIN" -q simulate -o "$T/many" --period 2026-12 --passages 12 --seed 5 > /dev/null 2>&1 || bad "simulate 12"
"$BIN" -q ingest -a "$T/ref.db" --jobs 2 "$T/many" > /dev/null 2>&1
# two workers share one extractor's tables (the trains' templates, the influence
# lines: sw_extractor_create_like): the same features as one worker's own
"$BIN" -q ingest -a "$T/j1.db" --jobs 1 "$T/many" > /dev/null 2>&1
all="select passage, train, speed_mps, t_enter_s, f1_hz, load_index, d_max_m, train_mass_kg, train_mass_u_kg,
     hex(axle_m) from passages order by passage"
sf="select p.passage, s.* from sensor_features s join passages p on p.id = s.passage_id order by p.passage, s.sensor"
check '[ -n "$(q "$T/j1.db" "$all")" ] && [ "$(q "$T/j1.db" "$all")" = "$(q "$T/ref.db" "$all")" ] &&
       [ "$(q "$T/j1.db" "$sf" | cut -d"|" -f1,3-)" = "$(q "$T/ref.db" "$sf" | cut -d"|" -f1,3-)" ]' \
  "one worker and two give the same passages and sensor features"
for delay in 0.3 0.6 1.0; do
  rm -f "$T/k.db" "$T/k.db-wal" "$T/k.db-shm"
  "$BIN" -q ingest -a "$T/k.db" --jobs 2 "$T/many" > /dev/null 2>&1 &
  pid=$!
  sleep "$delay"
  kill -9 "$pid" 2> /dev/null
  wait "$pid" 2> /dev/null
  "$BIN" -q ingest -a "$T/k.db" "$T/many" > /dev/null 2>&1
  check '[ "$(q "$T/k.db" "pragma integrity_check")" = ok ]' "integrity after kill -9 at $delay s"
  sel="select passage, train, speed_mps, f1_hz, load_index, n_sensors from passages order by passage"
  check '[ "$(q "$T/k.db" "$sel")" = "$(q "$T/ref.db" "$sel")" ]' "same passages after kill -9 at $delay s and rerun"
  check '[ "$(q "$T/k.db" "select count(*) from sensor_features")" -eq 384 ]' "every passage complete after kill at $delay s"
done

finish
