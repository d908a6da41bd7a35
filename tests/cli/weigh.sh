#!/bin/sh
# Weighing every passage (issue 21) on simulated records, judged the way weigh-in-motion
# is (COST 323: the 95 % interval of the relative error per quantity):
#   - 100 passages of the preset's mixed traffic (CRH2 and CRH380A, empty to full) at
#     60-90 m/s, default noise and irregularity: the train's mass within +-1 %, each
#     vehicle's within +-2 %, each axle's within +-5 % of the truth files'
#     axle_loads_kN; the train mass's stated uncertainty of the size of its error;
#   - no heavy bogie flagged on those 100 ordinary trains;
#   - two trains of plain axle forces in no library, 20 m cars (whose second harmonic
#     meets the girder's first frequency, 8.16 Hz, at 81.6 m/s), at ten speeds from 60
#     to 90 m/s, two passages each: one with an axle 20 % over the rest (its bogie
#     flagged, no other), one with a shifted load (a car's front bogie 15 % over its
#     rear, +7.5 % / -7.5 %: that bogie flagged, no other);
# and prints the figures for the README.
# Usage: sh weigh.sh BIN DATADIR
BIN=$1
. "$(dirname "$0")/lib/harness.sh"

"$BIN" config show | sed 's/^  speed_min_mps: 72$/  speed_min_mps: 60/; s/^  speed_max_mps: 83$/  speed_max_mps: 90/' \
  > "$T/mixed.yaml"
check 'grep -q "speed_min_mps: 60" "$T/mixed.yaml"' "the speed band widened to 60-90 m/s"
"$BIN" simulate -c "$T/mixed.yaml" -o "$T/rec" --period 2026-11 --passages 100 --seed 21 --truth > /dev/null 2>&1 ||
  bad "simulating 100 passages"
"$BIN" ingest -c "$T/mixed.yaml" -a "$T/a.db" "$T/rec" > "$T/ingest.out" 2>&1 || bad "ingesting: $(tail -2 "$T/ingest.out")"

# the errors against the truth, per train, vehicle (its cars: 4 axles) and axle
python3 - "$T" > "$T/acc.out" 2>&1 << 'PY'
import glob, sqlite3, statistics as st, sys
t = sys.argv[1]
db = sqlite3.connect(t + "/a.db")
err = {"train": [], "vehicle": [], "axle": []}
z, zv = [], []
speeds = []
for p in sorted(glob.glob(t + "/rec/*.truth.csv")):
    h = {}
    for line in open(p):
        if not line.startswith("#"):
            break
        k, _, v = line[2:].partition(":")
        h[k.strip()] = v.strip()
    truth = [float(x) * 1e3 for x in h["axle_loads_kN"].split(",")]
    row = db.execute("SELECT id, train_mass_kg, train_mass_u_kg, speed_mps FROM passages WHERE passage = ?",
                     (h["passage"],)).fetchone()
    if row is None or row[1] is None:
        print("not weighed:", h["passage"])
        continue
    ax = db.execute("SELECT load_N, vehicle FROM axles WHERE passage_id = ? ORDER BY idx", (row[0],)).fetchall()
    if len(ax) != len(truth):
        print("axle count", h["passage"], len(ax), len(truth))
        continue
    speeds.append(row[3])
    mass = sum(truth) / 9.80665
    err["train"].append(row[1] / mass - 1)
    z.append((row[1] - mass) / row[2])
    err["axle"] += [l / w - 1 for (l, _), w in zip(ax, truth)]
    for v in sorted(set(x[1] for x in ax)):
        got = sum(l for l, vv in ax if vv == v)
        want = sum(w for (l, vv), w in zip(ax, truth) if vv == v)
        err["vehicle"].append(got / want - 1)
        u = db.execute("SELECT mass_u_kg FROM vehicles WHERE passage_id = ? AND idx = ?", (row[0], v)).fetchone()
        zv.append((got - want) / 9.80665 / u[0] if u and u[0] else float("inf"))
limits = {"train": 0.01, "vehicle": 0.02, "axle": 0.05}
ok = len(err["train"]) == 100
for k in ("train", "vehicle", "axle"):
    e = sorted(err[k])
    n = len(e)
    lo, hi = e[int(0.025 * n)], e[min(n - 1, int(0.975 * n))]
    print("%-7s %4d: 95 %% of the errors in [%+.2f, %+.2f] %% (mean %+.2f %%, sd %.2f %%), limit +-%.0f %%"
          % (k, n, 100 * lo, 100 * hi, 100 * st.mean(e), 100 * st.pstdev(e), 100 * limits[k]))
    ok = ok and -limits[k] <= lo and hi <= limits[k]
print("speeds %.1f-%.1f m/s; train mass error / its uncertainty: mean %.2f, sd %.2f" % (min(speeds), max(speeds), st.mean(z), st.pstdev(z)))
print("vehicle mass error / its uncertainty: mean %.2f, sd %.2f" % (st.mean(zv), st.pstdev(zv)))
ok = ok and min(speeds) < 65 and max(speeds) > 85 and 0.5 < st.pstdev(z) < 2 and 0.5 < st.pstdev(zv) < 2
print("ok" if ok else "FAILED")
PY
cat "$T/acc.out"
check 'tail -1 "$T/acc.out" | grep -qx ok' "weighing accuracy: $(cat "$T/acc.out")"

"$BIN" passages -a "$T/a.db" --period 2026-11 > "$T/mixed.out" 2>&1
check '! grep -q "heavy-bogie:" "$T/mixed.out"' "a heavy bogie flagged on an ordinary train: $(grep heavy-bogie "$T/mixed.out")"

# ---- one axle 20 % over the rest; a shifted load: trains in no library ----
cat > "$T/heavy.yaml" << 'EOF'
trains:
  - name: HEAVY
    cars:
      - {length_m: 20.0, axles_m: [2.5, 4.9, 15.1, 17.5], axle_loads_N: [150000, 150000, 150000, 150000]}
      - {length_m: 20.0, axles_m: [2.5, 4.9, 15.1, 17.5], axle_loads_N: [150000, 180000, 150000, 150000]}
      - {length_m: 20.0, axles_m: [2.5, 4.9, 15.1, 17.5], axle_loads_N: [150000, 150000, 150000, 150000]}
      - {length_m: 20.0, axles_m: [2.5, 4.9, 15.1, 17.5], axle_loads_N: [150000, 150000, 150000, 150000]}
  - name: SHIFT
    cars:
      - {length_m: 20.0, axles_m: [2.5, 4.9, 15.1, 17.5], axle_loads_N: [150000, 150000, 150000, 150000]}
      - {length_m: 20.0, axles_m: [2.5, 4.9, 15.1, 17.5], axle_loads_N: [150000, 150000, 150000, 150000]}
      - {length_m: 20.0, axles_m: [2.5, 4.9, 15.1, 17.5], axle_loads_N: [161250, 161250, 138750, 138750]}
      - {length_m: 20.0, axles_m: [2.5, 4.9, 15.1, 17.5], axle_loads_N: [150000, 150000, 150000, 150000]}
EOF
cat "$T/mixed.yaml" "$T/heavy.yaml" > "$T/sim.yaml"
# the speeds about the resonance of the 20 m cars' second harmonic (81.6 m/s) and
# either side; the seeds are not those the README's figures were measured with
seed=100
for v in 60 65 70 75 78 80 81.6 83 85 90; do
  for tr in HEAVY SHIFT; do
    seed=$((seed + 1))
    "$BIN" simulate -c "$T/sim.yaml" -o "$T/heavy" --period 2026-12 --passages 2 --train $tr --speed $v \
      --seed $seed > /dev/null 2>&1 || bad "simulating $tr at $v m/s"
  done
done
# the trains in the configuration: identified by their signatures
"$BIN" ingest -c "$T/sim.yaml" -a "$T/a.db" "$T/heavy" > /dev/null 2>&1 || bad "ingesting the heavy trains"
"$BIN" passages -a "$T/a.db" --period 2026-12 > "$T/heavy.out" 2>&1
python3 - "$T/heavy.out" > "$T/heavy.chk" << 'PY'
import sys
rows = [l.split() for l in open(sys.argv[1]) if l.startswith("2026-12")]
want = {"HEAVY": "heavy-bogie:2.1+", "SHIFT": "heavy-bogie:3.1+"}
bad = []
for r in rows:
    flags = [f for f in r[-1].split(",") if f.startswith("heavy-bogie:")]
    if r[3] not in want or len(flags) != 1 or not flags[0].startswith(want[r[3]]):
        bad.append(" ".join(r[3:5] + r[-1:]))
print("ok" if len(rows) == 40 and not bad else "%d passages; wrong: %s" % (len(rows), "; ".join(bad)))
PY
check 'grep -qx ok "$T/heavy.chk"' "the heavy axle's and the shifted load's bogie flagged, no other: $(cat "$T/heavy.chk")"
finish
