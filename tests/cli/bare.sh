#!/bin/sh
# Bare exports of data-acquisition software: comment lines naming the device and the
# sample rate, then numbers only, separated by runs of blanks and tabs, no line of
# column names; one gauge's channel as a quarter bridge's output in mV/V. Written here
# from simulated passages of two- and three-car railcars at 250 and 500 Hz:
#   - on the preset's 32 m span, five gauges 1 m apart at mid-span, the railcars in
#     the configuration: identified with their axle count, speed within 2 %, the
#     bridge channel's strain as the record's own;
#   - on a 16 m span of ten gauges, the railcars in no library: measured, with their
#     exact axle count and speed within 2 %;
#   - broken files rejected with their reason, the others still archived.
# Usage: sh bare.sh BIN DATADIR
BIN=$1
. "$(dirname "$0")/lib/harness.sh"
q() { sqlite3 "$1" "$2" 2>&1; }

railcars='trains:
  - name: DMU2
    cars:
      - {length_m: 24.0, axles_m: [3.0, 5.6, 18.4, 21.0], axle_loads_N: [147099.8, 147099.8, 147099.8, 147099.8]}
      - {length_m: 24.0, axles_m: [3.0, 5.6, 18.4, 21.0], axle_loads_N: [127486.5, 127486.5, 127486.5, 127486.5]}
  - name: DMU3
    cars:
      - {length_m: 24.0, axles_m: [3.0, 5.6, 18.4, 21.0], axle_loads_N: [147099.8, 147099.8, 147099.8, 147099.8]}
      - {length_m: 24.0, axles_m: [3.0, 5.6, 18.4, 21.0], axle_loads_N: [127486.5, 127486.5, 127486.5, 127486.5]}
      - {length_m: 24.0, axles_m: [3.0, 5.6, 18.4, 21.0], axle_loads_N: [147099.8, 147099.8, 147099.8, 147099.8]}'

# to_bare RECORD OUT RATE COLS: the record (strainwatch-record 1) as the DAQ writes it:
# its start and rate in comment lines, then "t c1 c2 ..." with the columns COLS
# (1-based among the record's channels; "b" before a number: that channel as a
# quarter bridge's output ratio in mV/V at gauge factor 2.08, r = x / (2 (2 + x)), x =
# GF ε; "v": a battery voltage nobody maps), blanks and tabs between
to_bare() {
  start=$(sed -n 's/^# start_utc: //p' "$1")
  awk -F, -v start="$start" -v rate="$3" -v cols="$4" 'BEGIN {
      printf "# DAQ-9000 firmware 4.2, serial 4711\r\n# Start: %s\r\n", start
      printf "# %d channels sampled at %d Hz, 24 bit\r\n", split(cols, c, " "), rate }
    /^#/ || /^time_s/ { next }
    { printf "%10.4f", $1
      for (i = 1; i in c; i++) {
        if (c[i] == "v") { printf "\t12.6"; continue }
        if (substr(c[i], 1, 1) == "b") { x = 2.08 * $(substr(c[i], 2) + 1) * 1e-6; printf "  %.9f", 1e3 * x / (2 * (2 + x)); continue }
        printf " %9.3f", $(c[i] + 1) }
      printf "\r\n" }' "$1" > "$2"
}

# ---- the preset's span: railcars the configuration knows, five gauges close together ----
"$BIN" config show > "$T/base.yaml"
for rate in 250 500; do
  sed "s/^  rate_hz: 400/  rate_hz: $rate/" "$T/base.yaml" > "$T/p$rate.yaml"
  printf '%s\n' "$railcars" >> "$T/p$rate.yaml"
  cat >> "$T/p$rate.yaml" << EOF
dialects:
  - name: daq9000
    files: "*.dat"
    delimiter: whitespace
    comment_prefix: "#"
    rate_from: "sampled at %f Hz"
    time_index: 1
    span: 2
    keys: {start_utc: Start}
    columns:
      - {index: 2, id: S14}
      - {index: 3, id: S15}
      - {index: 4, id: S16, unit: mV/V, bridge: quarter, gauge_factor: 2.08}
      - {index: 5, kind: ignore}
      - {index: 6, id: S17}
      - {index: 7, id: S18}
EOF
done
# the configuration reads back as it was written
"$BIN" config show -c "$T/p250.yaml" > "$T/shown.yaml" 2> "$T/err"
check '[ $? -eq 0 ]' "config show of the dialect: $(cat "$T/err")"
"$BIN" config show -c "$T/shown.yaml" > "$T/shown2.yaml" 2> "$T/err"
tail -n +3 "$T/shown.yaml" > "$T/body1"
tail -n +3 "$T/shown2.yaml" > "$T/body2"
check 'cmp -s "$T/body1" "$T/body2"' "config show reads back what it wrote (all but its source line): $(diff "$T/body1" "$T/body2" | head -5)"
check 'grep -q "bridge: quarter" "$T/shown.yaml" && grep -q "rate_from:" "$T/shown.yaml"' "the dialect's keys shown: $(grep -A12 daq9000 "$T/shown.yaml")"

# a MATLAB dialect too: shown without the CSV keys, read back the same
cp "$T/base.yaml" "$T/m.yaml"
cat >> "$T/m.yaml" << 'EOF'
dialects:
  - name: campaign
    files: "*.mat"
    format: matlab
    span: 2
    unit_in_names: true
    matlab: {labels: rec.labels, data: rec.data, rate: rec.fs, start: rec.start}
    columns:
      - {column: SG01, id: S01}
      - {column: SG16, id: S16, unit: V/V, bridge: half-poisson, gauge_factor: 2.0, poisson: 0.3, linearised: true}
EOF
"$BIN" config show -c "$T/m.yaml" > "$T/m1.yaml" 2> "$T/err"
check '[ $? -eq 0 ]' "config show of a MATLAB dialect: $(cat "$T/err")"
"$BIN" config show -c "$T/m1.yaml" > "$T/m2.yaml" 2> "$T/err"
tail -n +3 "$T/m1.yaml" > "$T/body1"
tail -n +3 "$T/m2.yaml" > "$T/body2"
check 'cmp -s "$T/body1" "$T/body2"' "a MATLAB dialect reads back as shown: $(cat "$T/err"; diff "$T/body1" "$T/body2" | head -5)"
check '! sed -n "/^dialects:/,/^assessment:/p" "$T/m1.yaml" | grep -q "delimiter\|time_column\|keys:"' "no CSV key shown in a MATLAB dialect: $(sed -n '/^dialects:/,/^assessment:/p' "$T/m1.yaml")"

mkdir -p "$T/p" "$T/in"
"$BIN" -q simulate -c "$T/p250.yaml" -o "$T/p" --period 2026-03 --passages 1 --train DMU3 --speed 25 --seed 1 > /dev/null 2>&1 || bad "simulate DMU3"
"$BIN" -q simulate -c "$T/p250.yaml" -o "$T/p" --period 2026-03 --passages 1 --train DMU2 --speed 35 --seed 2 > /dev/null 2>&1 || bad "simulate DMU2"
"$BIN" -q simulate -c "$T/p500.yaml" -o "$T/p5" --period 2026-04 --passages 1 --train DMU2 --speed 20 --seed 3 > /dev/null 2>&1 || bad "simulate DMU2 at 500 Hz"
n=0
for f in "$T"/p/*.csv; do
  n=$((n + 1))
  to_bare "$f" "$T/in/run$n.dat" 250 "14 15 b16 v 17 18"
done
mkdir -p "$T/in5"
to_bare "$(ls "$T"/p5/*.csv)" "$T/in5/run3.dat" 500 "14 15 b16 v 17 18"
check 'grep -q "^    0.0040 " "$T/in/run1.dat" && ! grep -q "S14" "$T/in/run1.dat"' "the bare file is numbers only: $(sed -n 4p "$T/in/run1.dat")"
"$BIN" ingest -c "$T/p250.yaml" -a "$T/p.db" "$T/in" > "$T/out" 2> "$T/err"
check '[ $? -eq 0 ]' "bare exports ingested: $(cat "$T/out" "$T/err")"
check 'grep -q "ingested=2" "$T/out"' "two passages: $(cat "$T/out")"
"$BIN" ingest -c "$T/p500.yaml" -a "$T/p.db" "$T/in5" > "$T/out" 2> "$T/err"
check 'grep -q "ingested=1" "$T/out"' "the 500 Hz export: $(cat "$T/out" "$T/err")"
check '[ "$(q "$T/p.db" "select count(*) from passages where train = '"'DMU3'"' and n_axles = 12 and abs(speed_mps - 25) < 0.5")" = 1 ]' "DMU3 at 25 m/s, 250 Hz: 12 axles, speed within 2 %: $(q "$T/p.db" "select train, n_axles, speed_mps, rate_hz from passages")"
check '[ "$(q "$T/p.db" "select count(*) from passages where train = '"'DMU2'"' and n_axles = 8 and abs(speed_mps - 35) < 0.7")" = 1 ]' "DMU2 at 35 m/s, 250 Hz: 8 axles, speed within 2 %: $(q "$T/p.db" "select train, n_axles, speed_mps from passages")"
check '[ "$(q "$T/p.db" "select count(*) from passages where train = '"'DMU2'"' and n_axles = 8 and abs(speed_mps - 20) < 0.4 and start_utc like '"'2026-04%'"'")" = 1 ]' "DMU2 at 20 m/s, 500 Hz: 8 axles, speed within 2 %: $(q "$T/p.db" "select train, n_axles, speed_mps, start_utc from passages")"
check '[ "$(q "$T/p.db" "select group_concat(sensor) from (select sensor from sensor_features where passage_id = (select min(id) from passages) order by sensor)")" = "S14,S15,S16,S17,S18" ]' "the mapped gauges, the battery left out: $(q "$T/p.db" "select sensor from sensor_features limit 8")"
# the bridge channel's strain is the simulated one: its peak as when the same record
# is read in strainwatch's own dialect with the same five gauges
mkdir -p "$T/own"
f=$(grep -l "^# train: DMU3" "$T"/p/*.csv)
awk -F, 'BEGIN { OFS = "," } /^#/ { print; next } { print $1, $15, $16, $17, $18, $19 }' "$f" > "$T/own/own.csv"
"$BIN" -q ingest -c "$T/p250.yaml" -a "$T/own.db" "$T/own" > /dev/null 2>&1
own=$(q "$T/own.db" "select peak_ue from sensor_features where sensor = 'S16'")
bare=$(q "$T/p.db" "select f.peak_ue from sensor_features f join passages p on f.passage_id = p.id where f.sensor = 'S16' and p.train = 'DMU3'")
check 'awk -v a="$own" -v b="$bare" "BEGIN { d = a - b; exit !(a > 5 && d < 0.01 && d > -0.01) }"' "S16 from mV/V through the quarter bridge: peak $bare ue, in microstrain $own ue"

# ---- a 16 m span, ten gauges, 500 Hz: railcars in no library, measured ----
cat > "$T/short.yaml" << 'EOF'
bridge:
  name: test-short
  section:
    plates:
      - {name: top slab, role: top, width_m: 8.0, thickness_m: 0.3, z_m: 1.35, E_Pa: 3.45e10}
      - {name: webs, role: web, width_m: 1.2, thickness_m: 1.0, z_m: 0.7, E_Pa: 3.45e10}
      - {name: bottom slab, role: bottom, width_m: 4.0, thickness_m: 0.2, z_m: 0.1, E_Pa: 3.45e10}
    mass_kg_m: 14000
    damping_ratio: 0.02
  spans:
    - {length_m: 16.6, span_m: 16.0, bearings: {start: fixed, end: sliding}}
sensors:
  - {id: B02, span: 1, x_m: 2.0, gauge_m: 0.2}
  - {id: B04, span: 1, x_m: 4.0, gauge_m: 0.2}
  - {id: B06, span: 1, x_m: 6.0, gauge_m: 0.2}
  - {id: B08, span: 1, x_m: 8.0, gauge_m: 0.2}
  - {id: B10, span: 1, x_m: 10.0, gauge_m: 0.2}
  - {id: B12, span: 1, x_m: 12.0, gauge_m: 0.2}
  - {id: B14, span: 1, x_m: 14.0, gauge_m: 0.2}
  - {id: T04, span: 1, x_m: 4.0, fibre: "1.45", gauge_m: 0.2}
  - {id: T08, span: 1, x_m: 8.0, fibre: "1.45", gauge_m: 0.2}
  - {id: T12, span: 1, x_m: 12.0, fibre: "1.45", gauge_m: 0.2}
mesh: {max_element_m: 0.4, modes: 6}
records: {rate_hz: 500}
EOF
{ cat "$T/short.yaml"; printf '%s\n' "$railcars"; } > "$T/shortsim.yaml"
# the rate from the time column this time, the fields in another order
cat >> "$T/short.yaml" << 'EOF'
dialects:
  - name: asc
    files: "*.asc"
    delimiter: whitespace
    comment_prefix: "#"
    time_index: 1
    span: 1
    keys: {start_utc: Start}
    columns:
EOF
k=1
for id in B14 B12 B10 B08 B06 B04 B02 T12 T08 T04; do
  k=$((k + 1))
  printf '      - {index: %d, id: %s}\n' "$k" "$id" >> "$T/short.yaml"
done
"$BIN" -q simulate -c "$T/shortsim.yaml" -o "$T/s" --period 2026-05 --passages 1 --train DMU2 --speed 20 --seed 4 > /dev/null 2>&1 || bad "simulate DMU2 short"
"$BIN" -q simulate -c "$T/shortsim.yaml" -o "$T/s" --period 2026-06 --passages 1 --train DMU3 --speed 30 --seed 5 > /dev/null 2>&1 || bad "simulate DMU3 short"
mkdir -p "$T/sin"
n=0
for f in "$T"/s/*.csv; do
  n=$((n + 1))
  to_bare "$f" "$T/sin/pass$n.asc" 500 "7 6 5 4 3 2 1 10 9 8"
done
"$BIN" ingest -c "$T/short.yaml" -a "$T/s.db" "$T/sin" > "$T/out" 2> "$T/err"
check 'grep -q "ingested=2" "$T/out"' "the short span's bare exports: $(cat "$T/out" "$T/err")"
check '[ "$(q "$T/s.db" "select count(*) from passages where train = '"'unknown'"' and n_axles = 8 and abs(speed_mps - 20) < 0.4")" = 1 ]' "DMU2 in no library at 20 m/s: 8 axles measured, speed within 2 %: $(q "$T/s.db" "select train, n_axles, speed_mps, method from passages")"
check '[ "$(q "$T/s.db" "select count(*) from passages where train = '"'unknown'"' and n_axles = 12 and abs(speed_mps - 30) < 0.6")" = 1 ]' "DMU3 in no library at 30 m/s: 12 axles measured, speed within 2 %: $(q "$T/s.db" "select train, n_axles, speed_mps, method from passages")"

# ---- broken bare files: rejected with the reason, the sound one archived ----
mkdir -p "$T/bad"
cp "$T/in/run1.dat" "$T/bad/good.dat"
grep -v "sampled at" "$T/in/run2.dat" > "$T/bad/norate.dat"
awk 'NR == 40 { sub(/[ \t]+[^ \t]+\r$/, "\r") } { print }' "$T/in/run2.dat" > "$T/bad/short-row.dat"
"$BIN" ingest -c "$T/p250.yaml" -a "$T/b.db" "$T/bad" > "$T/out" 2> "$T/err"
rc=$?
check '[ $rc -eq 1 ]' "rejections are exit 1: $rc"
check 'grep -q "ingested=1 .*rejected=2" "$T/out"' "one in, two rejected: $(cat "$T/out")"
check 'grep -q "norate.dat: no header line matches rate_from \"sampled at %f Hz\" of dialect daq9000" "$T/err"' "the missing rate line named: $(cat "$T/err")"
check 'grep -q "short-row.dat:40: 6 fields, expected 7 as on the first data line 4" "$T/err"' "the short row named by its line: $(cat "$T/err")"
check '[ "$(q "$T/b.db" "select count(*) from rejections")" = 2 ]' "both reasons archived"

finish
