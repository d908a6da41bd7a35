#!/bin/sh
# A monitoring system's export as it comes (issue 16), from a steel railway bridge,
# written here the way such a logger writes it: tab-separated, one row a sample at
# 250 Hz, a date and a time column day first with milliseconds, three displacement
# transducers in mm, twenty strain gauges in m/m with the unit in parentheses, half
# of them above the neutral axis (in compression), one broken and reading about
# 16 000 ue; a freight train of a six-axle locomotive and seven four-axle wagons at
# 40 and 70 km/h that is in no library of the configuration that ingests it. The
# export is ingested without conversion: the speed, the axles, their loads, the
# stages and the displacements measured.
# Usage: sh export.sh BIN DATADIR
BIN=$1
. "$(dirname "$0")/lib/harness.sh"
q() { sqlite3 "$1" "$2" 2>&1; }

# the bridge: a steel one, one 24 m span of two plate girders under the deck (its
# strain under a freight train 100-300 ue, as the issue's), the preset's other
# settings at 250 Hz, the recording starting when the train is 100 m away; the
# logger's gauges G01-G10 on the bottom flanges, G11-G20 on the top flanges, three
# transducers
"$BIN" config show 2> /dev/null | awk '/^[a-z]/ { top = $1 } top != "bridge:" && top != "sensors:" && top != "fatigue:"' \
  | sed 's/^  rate_hz: 400$/  rate_hz: 250/; s/^  trigger_distance_m: .*/  trigger_distance_m: 100/' > "$T/base.yaml"
cat > "$T/bridge.yaml" << 'EOF'
bridge:
  name: "nord"
  joint_gap_m: 0.1
  section:
    plates:
      - {name: "top flanges", role: top, width_m: 1.2, thickness_m: 0.04, z_m: 1.78, E_Pa: 210000000000}
      - {name: "webs", role: web, width_m: 0.032, thickness_m: 1.7, z_m: 0.93, E_Pa: 210000000000}
      - {name: "bottom flanges", role: bottom, width_m: 1.2, thickness_m: 0.05, z_m: 0.025, E_Pa: 210000000000}
    mass_kg_m: 4500
    damping_ratio: 0.01
  spans:
    - {length_m: 24.6, span_m: 24, bearings: {start: fixed, end: sliding}}
sensors:
EOF
for k in $(seq 1 10); do
  printf '  - {id: "G%02d", span: 1, x_m: %s, fibre: "bottom", gauge_m: 0.1}\n' "$k" "$(echo "$k" | awk '{ print 1.2 + ($1 - 1) * 2.4 }')"
  printf '  - {id: "G%02d", span: 1, x_m: %s, fibre: 1.78, gauge_m: 0.1}\n' $((k + 10)) "$(echo "$k" | awk '{ print 2.0 + ($1 - 1) * 2.3 }')"
done >> "$T/bridge.yaml"
for k in 1 2 3; do printf '  - {id: "D%d", span: 1, x_m: %d, kind: displacement}\n' "$k" $((k * 6)); done >> "$T/bridge.yaml"
cat "$T/base.yaml" >> "$T/bridge.yaml"
# the simulation's configuration: the freight train added to the library
cp "$T/bridge.yaml" "$T/sim.yaml"
cat >> "$T/sim.yaml" << 'EOF'
trains:
  - name: FRT
    cars:
      - {length_m: 20, axles_m: [2.0, 3.8, 5.6, 14.4, 16.2, 18.0], axle_loads_N: [230000, 230000, 230000, 230000, 230000, 230000]}
EOF
for w in 1 2 3 4 5 6 7; do
  echo '      - {length_m: 14, axles_m: [1.5, 3.3, 10.7, 12.5], axle_loads_N: [200000, 200000, 200000, 200000]}' >> "$T/sim.yaml"
done
"$BIN" -q simulate -c "$T/sim.yaml" -o "$T/sim1" --passages 1 --train FRT --speed 11.1 --seed 3 > /dev/null 2> "$T/err" \
  || bad "simulate at 11.1 m/s: $(cat "$T/err")"
"$BIN" -q simulate -c "$T/sim.yaml" -o "$T/sim2" --passages 1 --train FRT --speed 19.4 --seed 4 > /dev/null 2> "$T/err" \
  || bad "simulate at 19.4 m/s: $(cat "$T/err")"
one1=$(ls "$T"/sim1/*.csv 2> /dev/null | sed -n 1p)
one2=$(ls "$T"/sim2/*.csv 2> /dev/null | sed -n 1p)
[ -n "$one1" ] && [ -n "$one2" ] || { bad "no simulated records"; finish; exit 1; }

# the exports, written as the logger writes them (its own clock at UTC+01:00); the
# transducers read the girder's deflection at the quarter points and midspan, here
# 0.02 mm for every microstrain of the soffit's mean strain, with 5 um of noise; the
# value of each at its largest departure from the quiet level is noted beside
mkdir -p "$T/export"
export_of() { # RECORD OUT EXPECTED
  python3 - "$1" "$2" "$3" << 'PY'
import random, sys, time, calendar
src, out, exp = sys.argv[1:4]
rows, start = [], None
for line in open(src):
    if line.startswith("# start_utc:"):
        start = calendar.timegm(time.strptime(line.split(": ")[1].strip(), "%Y-%m-%dT%H:%M:%SZ"))
    elif line.startswith("time_s"):
        names = line.strip().split(",")[1:]
    elif not line.startswith("#"):
        rows.append([float(v) for v in line.split(",")])
rnd = random.Random(7)
gauges = ["G%02d" % k for k in range(1, 21)]
col = {n: i + 1 for i, n in enumerate(names)}
shape = [0.71, 1.0, 0.71]
disp = []
for r in rows:
    soffit = sum(r[col["G%02d" % k]] for k in range(1, 11)) / 10
    disp.append([0.02 * soffit * shape[d] + rnd.gauss(0, 0.005) for d in range(3)])
with open(exp, "w") as e:
    for d in range(3):
        quiet = sorted(x[d] for x, r in zip(disp, rows) if r[0] < 2.0)
        med = quiet[len(quiet) // 2]
        e.write("D%d %.6f\n" % (d + 1, med + max((x[d] - med for x in disp), key=abs)))
with open(out, "w", newline="") as o:
    o.write("Bridge monitoring export\tlogger 3\tUTC+01:00\r\n")
    o.write("Date\tTime\t" + "\t".join("D%d (mm)" % (d + 1) for d in range(3)) + "\t" +
            "\t".join("%s (m/m)" % g for g in gauges) + "\r\n")
    for r, x in zip(rows, disp):
        ms = int(round(r[0] * 1000))
        t = start + 3600 + ms // 1000
        stamp = time.strftime("%d/%m/%Y\t%H:%M:%S", time.gmtime(t)) + ".%03d" % (ms % 1000)
        vals = ["%.6e" % ((16000.0 + rnd.gauss(0, 2) if g == "G07" else r[col[g]]) * 1e-6) for g in gauges]
        o.write(stamp + "\t" + "\t".join("%.4f" % v for v in x) + "\t" + "\t".join(vals) + "\r\n")
PY
}
export_of "$one1" "$T/export/slow.txt" "$T/slow.exp" || bad "export of the 11.1 m/s record"
export_of "$one2" "$T/export/fast.txt" "$T/fast.exp" || bad "export of the 19.4 m/s record"
head -3 "$T/export/slow.txt" | cut -c1-200
# the configuration that ingests it: the bridge, no freight train, the logger's dialect
cp "$T/bridge.yaml" "$T/ingest.yaml"
cat >> "$T/ingest.yaml" << 'EOF'
dialects:
  - name: monitor
    files: "*.txt"
    delimiter: tab
    header_lines: 1
    unit_in_names: true
    time_columns: [Date, Time]
    time_format: "%d/%m/%Y %H:%M:%S"
    time_zone: "+01:00"
    span: 1
    columns:
      - {column: "D1 (mm)", kind: displacement, id: D1}
      - {column: "D2 (mm)", kind: displacement, id: D2}
      - {column: "D3 (mm)", kind: displacement, id: D3}
EOF
for k in $(seq 1 20); do printf '      - {column: "G%02d (m/m)", id: G%02d}\n' "$k" "$k" >> "$T/ingest.yaml"; done
"$BIN" ingest -c "$T/ingest.yaml" -a "$T/x.db" "$T/export" > "$T/out" 2> "$T/err"
rc=$?
check '[ $rc -eq 0 ]' "the export ingested (exit $rc, expected 0): $(cat "$T/out" "$T/err")"
check 'grep -q "ingested=2 duplicates=0 rejected=0" "$T/out"' "both passages in: $(cat "$T/out" "$T/err")"
# per passage (the slow one started later in the year's clock: by speed): the train
# in no library measured. The layout: 6 + 7 x 4 = 34 axles in 8 vehicles; the first
# axle on to the last off the span, (axles' extent 114.5 m + span 24 m) / v, within
# two axle spacings' time (each stage within one); every axle within 0.2 m of where
# the train has it, every axle load within 15 % of its own
for v in 11.1 19.4; do
  row=$(q "$T/x.db" "select train, speed_mps, speed_u_mps, n_axles, n_vehicles, t_leave_s - t_enter_s, method from passages where abs(speed_mps - $v) < 0.5")
  check '[ -n "$row" ]' "a passage near $v m/s: $(q "$T/x.db" "select train, speed_mps from passages")"
  check 'echo "$row" | awk -F"|" -v v=$v "{ exit !(\$1 == \"unknown\" && \$2 > 0.98 * v && \$2 < 1.02 * v && \$3 > 0) }"' \
    "$v m/s: train unknown, speed within 2 %, its uncertainty given: $row"
  check 'echo "$row" | awk -F"|" "{ exit !(\$4 == 34 && \$5 == 8) }"' "$v m/s: 34 axles in 8 vehicles: $row"
  check 'echo "$row" | awk -F"|" -v v=$v "{ exit !(\$6 > (138.5 - 3.6) / v && \$6 < (138.5 + 3.6) / v) }"' \
    "$v m/s: time on the span (first axle on to last off) within two axle spacings' time of $(echo $v | awk '{ printf "%.2f", 138.5 / $1 }') s: $row"
  got=$(q "$T/x.db" "select group_concat(printf('%.3f %.0f', a.position_m, a.load_N), ' ') from (select a.* from axles a join passages p on p.id = a.passage_id where abs(p.speed_mps - $v) < 0.5 order by a.idx) a")
  check 'echo "$got" | awk "{
      n = split(\"0 1.8 3.6 12.4 14.2 16.0\", x, \" \"); for (i = 1; i <= n; i++) P[i] = 230000
      for (w = 0; w < 7; w++) { x[++n] = 19.5 + 14 * w; x[++n] = 21.3 + 14 * w; x[++n] = 28.7 + 14 * w; x[++n] = 30.5 + 14 * w
        for (i = n - 3; i <= n; i++) P[i] = 200000 }
      if (NF != 2 * n) exit 1
      for (i = 1; i <= n; i++) { d = \$(2 * i - 1) - x[i]; e = \$(2 * i) / P[i] - 1
        if (d > 0.2 || d < -0.2 || e > 0.15 || e < -0.15) exit 1 }
    }"' "$v m/s: the axles at 0, 1.8, 3.6, 12.4 ... 114.5 m (within 0.2 m) with 230 and 200 kN (within 15 %): $got"
  check 'echo "$row" | grep -q "|measured: speed from [0-9]* gauge-pair lags"' "$v m/s: the method noted: $row"
done
# weighed (issue 21) at its measured axles: the train's mass within 1 %, each
# vehicle's within 2 %, each axle's within 5 % of what was simulated (230 kN on the
# locomotive's six axles, 200 kN on the wagons')
python3 - "$T/x.db" > "$T/weigh.out" << 'PY'
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
P = [230000] * 6 + [200000] * 28
veh = [0] * 6 + [1 + i // 4 for i in range(28)]
for pid, v, m in db.execute("select id, speed_mps, train_mass_kg from passages order by speed_mps"):
    ax = [r[0] for r in db.execute("select load_N from axles where passage_id = ? order by idx", (pid,))]
    want = sum(P) / 9.80665
    et = m / want - 1 if m else float("inf")
    ev = [sum(a for a, w in zip(ax, veh) if w == k) / sum(p for p, w in zip(P, veh) if w == k) - 1 for k in range(8)]
    ea = [a / p - 1 for a, p in zip(ax, P)]
    ok = len(ax) == 34 and abs(et) <= 0.01 and max(map(abs, ev)) <= 0.02 and max(map(abs, ea)) <= 0.05
    print("%.1f m/s: train %+.2f %%, vehicles within %.2f %%, axles within %.2f %%: %s"
          % (v, 100 * et, 100 * max(map(abs, ev)), 100 * max(map(abs, ea)), "ok" if ok else "FAILED"))
PY
check '[ "$(grep -c "ok$" "$T/weigh.out")" -eq 2 ]' "the freight train weighed: $(cat "$T/weigh.out")"
# the broken gauge left out with its reason, the others in; the gauges under the top
# slab read compression, none said to disagree with its fibre
check '[ "$(q "$T/x.db" "select count(*) from sensor_features where sensor = '"'G07'"' and faulty = 1")" -eq 2 ]' \
  "G07 left out of both: $(q "$T/x.db" "select sensor, fault from sensor_features where sensor = 'G07'")"
check '[ "$(q "$T/x.db" "select count(*) from sensor_features where faulty = 1")" -eq 2 ]' \
  "no other gauge left out: $(q "$T/x.db" "select sensor, fault from sensor_features where faulty = 1")"
check '[ "$(q "$T/x.db" "select count(*) from sensor_features where sensor >= '"'G11'"' and peak_ue < -1")" -eq 20 ]' \
  "the top-slab gauges in compression: $(q "$T/x.db" "select sensor, peak_ue from sensor_features where sensor >= 'G11'")"
check '! grep -q "disagree\|turned round" "$T/err"' "no gauge said to be reversed: $(cat "$T/err")"
# the transducers: kept per passage as displacements, each at its largest departure
# from its quiet level within 0.01 mm of what was written
for sp in slow:11.1 fast:19.4; do
  name=${sp%%:*} v=${sp#*:}
  for d in D1 D2 D3; do
    want=$(sed -n "s/^$d //p" "$T/$name.exp")
    got=$(q "$T/x.db" "select a.peak from aux_features a join passages p on p.id = a.passage_id where a.channel = '$d' and a.kind = 'displacement' and abs(p.speed_mps - $v) < 0.5")
    check 'awk -v a="$got" -v b="$want" "BEGIN { exit !(a != \"\" && a - b < 0.01 && b - a < 0.01) }"' "$name $d: peak $got mm, written $want mm"
  done
done
finish
