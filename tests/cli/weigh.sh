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
# and prints the figures for the README. SW_QUICK=1 (the sanitizer build): 20 mixed
# passages and the flags at three speeds (60, 81.6 and 90 m/s): the path, with the same
# checks.
# Usage: sh weigh.sh BIN DATADIR
BIN=$1
. "$(dirname "$0")/lib/harness.sh"
NP=100
SPEEDS="60 65 70 75 78 80 81.6 83 85 90"
if [ "${SW_QUICK:-0}" = 1 ]; then
  NP=20
  SPEEDS="60 81.6 90"
fi

"$BIN" config show | sed 's/^  speed_min_mps: 72$/  speed_min_mps: 60/; s/^  speed_max_mps: 83$/  speed_max_mps: 90/' \
  > "$T/mixed.yaml"
check 'grep -q "speed_min_mps: 60" "$T/mixed.yaml"' "the speed band widened to 60-90 m/s"
"$BIN" simulate -c "$T/mixed.yaml" -o "$T/rec" --period 2026-11 --passages $NP --seed 21 --truth > /dev/null 2>&1 ||
  bad "simulating $NP passages"
"$BIN" ingest -c "$T/mixed.yaml" -a "$T/a.db" "$T/rec" > "$T/ingest.out" 2>&1 || bad "ingesting: $(tail -2 "$T/ingest.out")"

# the errors against the truth, per train, vehicle (its cars: 4 axles) and axle
python3 - "$T" "$NP" > "$T/acc.out" 2>&1 << 'PY'
import glob, sqlite3, statistics as st, sys
from records import header
t, npass = sys.argv[1], int(sys.argv[2])
db = sqlite3.connect(t + "/a.db")
err = {"train": [], "vehicle": [], "axle": []}
z, zv = [], []
speeds = []
for p in sorted(glob.glob(t + "/rec/*.truth.csv")):
    h = header(p)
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
ok = len(err["train"]) == npass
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

# ---- the period's load statistics in the assessment (its "loads" block) ----
# limits inside the traffic's range, so some vehicles and axles are over them
sed 's/^  axle_limit_kN: 0$/  axle_limit_kN: 140/; s/^  vehicle_limit_t: 0$/  vehicle_limit_t: 55/' "$T/mixed.yaml" \
  > "$T/limits.yaml"
check 'grep -q "vehicle_limit_t: 55" "$T/limits.yaml"' "the limits configured"
"$BIN" assess -c "$T/limits.yaml" -a "$T/a.db" --period 2026-11 --baseline 2026-11 -o "$T/assess.json" \
  > /dev/null 2> "$T/assess.err" || bad "assessing 2026-11: $(tail -2 "$T/assess.err")"
"$BIN" passages -a "$T/a.db" --period 2026-11 --json > "$T/passages.json" 2>&1 || bad "passages --json"
python3 - "$T" > "$T/loads.chk" 2>&1 << 'PY'
import glob, json, sqlite3, statistics as st, sys
from records import header
t = sys.argv[1]
g = 9.80665
db = sqlite3.connect(t + "/a.db")
span = [s for s in json.load(open(t + "/assess.json"))["spans"] if s["span"] == 2][0]
lo = span["loads"]
bad = []
def near(what, got, want, rel):
    if got is None or abs(got - want) > rel * abs(want):
        bad.append("%s: got %s, want %.6g" % (what, got, want))
# per train type: the truth files' masses (axle_loads_kN summed over g) and the archive's
truth, weighed = {}, {}
for p in sorted(glob.glob(t + "/rec/*.truth.csv")):
    h = header(p)
    row = db.execute("SELECT train, train_mass_kg FROM passages WHERE passage = ? AND span = 2",
                     (h["passage"],)).fetchone()
    truth.setdefault(row[0], []).append(sum(float(x) for x in h["axle_loads_kN"].split(",")) / g)
    weighed.setdefault(row[0], []).append(row[1] / 1000)
types = {x["train"]: x for x in lo["types"]}
if sorted(types) != sorted(truth):
    bad.append("types %s, want %s" % (sorted(types), sorted(truth)))
for k in sorted(truth):
    x = types.get(k, {})
    if x.get("weighed") != len(truth[k]) or x.get("passages") != len(truth[k]):
        bad.append("%s: %s weighed of %s, want %d" % (k, x.get("weighed"), x.get("passages"), len(truth[k])))
    # the weighed mean within 0.5 % of the true one (the weighing's bias is +0.1 %, its
    # scatter 0.16 % a passage: README, "Weighing"); and exactly the archive's mean
    near(k + " mean vs truth", x.get("mean_mass_t"), st.mean(truth[k]), 0.005)
    near(k + " mean vs archive", x.get("mean_mass_t"), st.mean(weighed[k]), 1e-9)
    near(k + " sd vs archive", x.get("sd_mass_t"), st.stdev(weighed[k]), 1e-6)
    if len(truth[k]) >= 5:  # (SW_QUICK's 20 passages may hold two of a type, alike)
        near(k + " sd vs truth", x.get("sd_mass_t"), st.stdev(truth[k]), 0.1)
    near(k + " max", x.get("max_mass_t"), max(weighed[k]), 1e-9)
    if sum(x.get("histogram", [])) != len(truth[k]):
        bad.append(k + ": histogram holds %s" % x.get("histogram"))
hb = lo["histogram"]
if not (8 <= hb["bins"] <= 20):
    bad.append("histogram bins %d" % hb["bins"])
# the heaviest vehicles and the counts over the limits from the archive's axle loads
veh = db.execute("SELECT p.passage, a.vehicle, SUM(a.load_N) FROM axles a JOIN passages p ON p.id = a.passage_id "
                 "WHERE p.period = '2026-11' AND p.span = 2 GROUP BY a.passage_id, a.vehicle").fetchall()
vm = sorted((m / g / 1000 for _, _, m in veh), reverse=True)
near("heaviest vehicle", lo["heaviest_vehicles"][0]["mass_t"], vm[0], 1e-9)
near("tenth vehicle", lo["heaviest_vehicles"][9]["mass_t"], vm[9], 1e-9)
if lo["vehicles_over_limit"] != sum(m > 55 for m in vm):
    bad.append("vehicles over 55 t: %s, want %d" % (lo["vehicles_over_limit"], sum(m > 55 for m in vm)))
ax = [l / 1000 for (l,) in db.execute("SELECT a.load_N FROM axles a JOIN passages p ON p.id = a.passage_id "
                                      "WHERE p.period = '2026-11' AND p.span = 2")]
if lo["axles_over_limit"] != sum(l > 140 for l in ax):
    bad.append("axles over 140 kN: %s, want %d" % (lo["axles_over_limit"], sum(l > 140 for l in ax)))
near("heaviest axle", lo["heaviest_axles"][0]["load_kN"], max(ax), 1e-9)
# the heavy-bogie flags as 'passages' lists them; every bogie joined on the preset
flags = sum(1 for p in json.load(open(t + "/passages.json")) if p["span"] == 2
            for f in p["flags"] if f.startswith("heavy-bogie:"))
if lo["heavy_bogies"]["count"] != flags:
    bad.append("heavy bogies %s, want %d" % (lo["heavy_bogies"]["count"], flags))
im = lo["imbalance"]
if im["observable"] or im["statement"] != "not observable: the data separated no bogie's axles":
    bad.append("imbalance: %s" % im)
print("types %s; vehicles over 55 t: %d, axles over 140 kN: %d" % (
    ", ".join("%s %d (%.1f t)" % (k, len(truth[k]), st.mean(truth[k])) for k in sorted(truth)),
    lo["vehicles_over_limit"], lo["axles_over_limit"]))
print("\n".join(bad) if bad else "ok")
PY
check 'tail -1 "$T/loads.chk" | grep -qx ok' "the loads block: $(cat "$T/loads.chk")"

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
for v in $SPEEDS; do
  for tr in HEAVY SHIFT; do
    seed=$((seed + 1))
    "$BIN" simulate -c "$T/sim.yaml" -o "$T/heavy" --period 2026-12 --passages 2 --train $tr --speed $v \
      --seed $seed > /dev/null 2>&1 || bad "simulating $tr at $v m/s"
  done
done
# the trains in the configuration: identified by their signatures
"$BIN" ingest -c "$T/sim.yaml" -a "$T/a.db" "$T/heavy" > /dev/null 2>&1 || bad "ingesting the heavy trains"
"$BIN" passages -a "$T/a.db" --period 2026-12 > "$T/heavy.out" 2>&1
python3 - "$T/heavy.out" "$(($(echo $SPEEDS | wc -w) * 4))" > "$T/heavy.chk" << 'PY'
import sys
rows = [l.split() for l in open(sys.argv[1]) if l.startswith("2026-12")]
want = {"HEAVY": "heavy-bogie:2.1+", "SHIFT": "heavy-bogie:3.1+"}
bad = []
for r in rows:
    flags = [f for f in r[-1].split(",") if f.startswith("heavy-bogie:")]
    if r[3] not in want or len(flags) != 1 or not flags[0].startswith(want[r[3]]):
        bad.append(" ".join(r[3:5] + r[-1:]))
print("ok" if len(rows) == int(sys.argv[2]) and not bad else "%d passages; wrong: %s" % (len(rows), "; ".join(bad)))
PY
check 'grep -qx ok "$T/heavy.chk"' "the heavy axle's and the shifted load's bogie flagged, no other: $(cat "$T/heavy.chk")"
# the flag's level from the configuration: at 20 % neither the heavy axle's bogie (+7 to +11 %) nor the
# shifted load's (+14 to +18 %) is flagged
sed 's/^  heavy_bogie_pct: 7$/  heavy_bogie_pct: 20/' "$T/sim.yaml" > "$T/level.yaml"
check 'grep -q "heavy_bogie_pct: 20" "$T/level.yaml"' "the flag's level set to 20 %"
"$BIN" passages -c "$T/level.yaml" -a "$T/a.db" --period 2026-12 > "$T/level.out" 2>&1 || bad "passages -c"
check '[ "$(grep -c "^2026-12" "$T/level.out")" = "$(($(echo $SPEEDS | wc -w) * 4))" ] && ! grep -q "heavy-bogie:" "$T/level.out"' \
  "passages -c with heavy_bogie_pct 20: no bogie flagged ($(grep -o "heavy-bogie:[^ ,]*" "$T/level.out" | head -3))"
finish
