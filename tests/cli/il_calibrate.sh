#!/bin/sh
# The weighing's influence lines calibrated from baseline passages (issue 21): on the
# preset (default noise, irregularity and traffic), 30 baseline passages of known
# trains simulated, ingested and calibrated, each calibrated line compared with the true
# one written here from the configuration's numbers — span 2 is statically determinate,
# so a soffit gauge's line is M(x_s; x) z_na / (E I sf) averaged over its 0.1 m gauge,
# times the share of a wheel's load the girder takes near its ends, where the rail
# hands it over over +-1.2 m (README, "The model") — at the nodes of the calibration:
#   (a) the model right (the preset's own girder): the calibration's line of the
#       girder (the wheels' load pattern common to every gauge, its wheel_share, taken
#       out: the rail's hand-over near the ends and the wheels' mean dynamic load over
#       the track's profile, which every passage of the baseline runs over) against
#       the beam's line (the true one without the hand-over): at every sensor at least
#       2.5 m from a bearing its least-squares scale on the true one within 1.5 %
#       (measured 0.34-0.73 % on five seeds), its shape (rms of what the scaled line
#       leaves over the true line's peak) within 2 % (0.62-1.09 %), their median within
#       1 % (0.09-0.43 %); nearer a bearing the line's rms error over its own peak
#       within 2.5 % (0.79-1.98 % at the gauges 0.3 m from it, 0.49-1.66 % at the
#       others, 2.07 % at S02 on the girder of (b); 3.1-5.3 % and up to 3.8 % before
#       each line was held at zero over the bearings and its regularisation could
#       reach the model's straight lines); at every sensor the line's rms error within
#       1.4 % of the span's largest true peak (0.44-0.54 %; near a bearing a gauge's own
#       peak is 4-30 % of that); the wheel share 0.4-0.7 at the girder's two ends (the
#       hand-over's true share there 0.5) and 0.9-1.1 from 3 m to 28.5 m (the wheels' dynamic pattern,
#       +-5 % on the preset's track). (Before the sums' design was low-passed as the
#       strain is, and took the wheels beyond the girder's ends, the lines near a
#       bearing were 4.8-8.8 % off their own peak, S01 10 % with noise and
#       irregularity off; the shape elsewhere within 2.1-2.2 %, median 0.8-1.1 %.)
#   (b) the model wrong by 10 % where it matters: the truth simulated with the bottom
#       slab's modulus 20 % down over x = 4..8 m (EI there 9.4 % down, a soffit strain
#       14 % up: written here from the plates), ingest and calibrate given the healthy
#       preset: the global update cannot take up a local change, so at S05-S08 the
#       updated model's line is 12.5 % low; there the calibrated line is closer to the
#       truth and chosen; elsewhere as in (a);
#   (c) a later period's passages on the damaged girder ingested after the
#       calibration of (b) are weighed closer to the truth files' train masses than the
#       same records ingested without it.
# SW_QUICK=1 (the sanitizer build): 8 passages of (b) and 4 of (c), the path only
# (sums stored, the calibration's lines stored and read back, a later ingest weighing
# with them).
# Usage: sh il_calibrate.sh BIN DATADIR
BIN=$1
. "$(dirname "$0")/lib/harness.sh"
QUICK=${SW_QUICK:-0}
N=30
N2=20
[ "$QUICK" = 1 ] && N=8 N2=4
DMG="span=2,x=6.0,length=4.0,alpha=0.20"

# a baseline period simulated (its own seed), ingested and calibrated into DIR
baseline() { # DIR SEED [simulate options]
  d=$1 seed=$2
  shift 2
  "$BIN" simulate -o "$d/rec" --period 2026-11 --passages $N --seed "$seed" --truth "$@" > /dev/null 2>&1 ||
    bad "simulating $d"
  "$BIN" ingest -a "$d/a.db" "$d/rec" > "$d/ingest.out" 2>&1 || bad "ingesting $d: $(tail -2 "$d/ingest.out")"
  "$BIN" calibrate -a "$d/a.db" --baseline 2026-11 > "$d/cal.out" 2>&1 || bad "calibrating $d: $(tail -2 "$d/cal.out")"
}

# the lines against the truth: one row per sensor, then "ok" or FAILED
compare() { # DB ZONE(a,b,alpha or "") QUICK
  python3 - "$@" << 'PY'
import json, math, sqlite3, sys
db = sqlite3.connect(sys.argv[1])
zone = [float(v) for v in sys.argv[2].split(",")] if sys.argv[2] else None
quick = sys.argv[3] == "1"
n = db.execute("SELECT count(*) FROM influence_sums s JOIN passages p ON p.id = s.passage_id "
               "WHERE p.span = 2").fetchone()[0]
cal = json.loads(db.execute("SELECT parameters FROM calibrations WHERE span = 2 ORDER BY id DESC LIMIT 1")
                 .fetchone()[0])
il = cal["influence_lines"]
x = il["node_m"]
# the preset's numbers: span 31.5 m, girder 32.6 m (0.55 m overhangs), E 3.55e10 Pa,
# stiffness factor 2.392, the plates (width, thickness, centroid above the soffit),
# sensors S01..S32 at 0.3 + k m on the soffit, gauges 0.1 m
L, x0, x1, E, sf, gauge, d = 31.5, -0.55, 32.05, 3.55e10, 2.392, 0.1, 1.2
plates = [(12.0, 0.353, 2.8735, "top"), (1.274, 2.409, 1.4925, "web"), (5.5, 0.288, 0.144, "bottom")]
def section(alpha):  # the bottom slab's modulus reduced by alpha
    e = [1 - alpha if role == "bottom" else 1 for (_, _, _, role) in plates]
    ea = sum(k * w * t for k, (w, t, _, _) in zip(e, plates))
    zna = sum(k * w * t * z for k, (w, t, z, _) in zip(e, plates)) / ea
    ei = sum(k * (w * t ** 3 / 12 + w * t * (z - zna) ** 2) for k, (w, t, z, _) in zip(e, plates))
    return zna, E * ei * sf
def moment(xs, xl):  # per newton at xl, section xs; an overhang continues the line
    return xl * (L - xs) / L if xl <= xs else xs * (L - xl) / L
def truth(xs, xl, hand=True):  # ue per kN; hand: with the rail's hand-over
    a = zone[2] if zone and zone[0] <= xs <= zone[1] else 0.0
    zna, ei = section(a)
    m = sum(moment(xs - gauge / 2 + gauge * i / 20, xl) for i in range(21)) / 21
    share = min(1.0, (xl - x0 + d) / (2 * d)) * min(1.0, (x1 + d - xl) / (2 * d)) if hand else 1.0
    return share * m * zna / ei * 1e9
w = [0.5 * (x[min(i + 1, len(x) - 1)] - x[max(i - 1, 0)]) for i in range(len(x))]
def fit(g, t):  # scale of g on t, rms of g - scale t over t's peak, rms of g - t over it
    s = sum(a * b * c for a, b, c in zip(w, g, t)) / sum(a * b * b for a, b in zip(w, t))
    pk = max(abs(b) for b in t)
    r = math.sqrt(sum(a * (b - s * c) ** 2 for a, b, c in zip(w, g, t)) / sum(w)) / pk
    e = math.sqrt(sum(a * (b - c) ** 2 for a, b, c in zip(w, g, t)) / sum(w)) / pk
    return s, r, e
ok = len(il["lines"]) == 32 and il["passages"] == n and n >= (8 if quick else 30)
print("%d passages with sums, %d in the calibration; model ratio %.4f" % (n, il["passages"], il["model_ratio"]))
worst = {"scale": 0, "shape": 0, "abs": 0}
shapes = []
ws = il.get("wheel_share")
ok = ok and ws is not None and len(ws) == len(x)
ws = ws or [1.0] * len(x)
# the largest peak of the span's true lines (the gauge nearest mid-span's)
top = max(abs(truth(0.3 + k, xi, False)) for k in range(32) for xi in x)
for k, l in enumerate(il["lines"]):
    xs = 0.3 + k
    t = [truth(xs, xi) for xi in x]
    tb = [truth(xs, xi, False) for xi in x]  # the girder's own line: the beam's
    g = l["calibrated_ue_per_kN"]
    sc, rc, ec = fit(g, tb)
    sm, rm, em = fit(l["model_ue_per_kN"], tb)
    # the weighing's line (the girder's times the wheels' share) against the truth
    sp_, rp_, ep_ = fit([a * b for a, b in zip(g, ws)], t)
    # the girder line's rms error over the span's largest peak
    ea = math.sqrt(sum(a * (b - c) ** 2 for a, b, c in zip(w, g, tb)) / sum(w)) / top
    wrong = bool(zone) and zone[0] <= xs <= zone[1]
    inner = 2.5 <= xs <= L - 2.5
    print("%s x %5.2f %-10s held-out %.3f/%.3f ue (model/calibrated); calibrated: scale %.4f shape %.2f %% "
          "error %.2f %% (%.2f %% of the largest peak); times the share: error %.2f %%; model: scale %.4f "
          "error %.2f %%%s" % (l["sensor"], xs, l["chosen"], l["cv_model_ue"], l["cv_calibrated_ue"], sc,
          100 * rc, 100 * ec, 100 * ea, 100 * ep_, sm, 100 * em, " (model wrong)" if wrong else ""))
    if quick:
        ok = ok and l["chosen"] in ("model", "calibrated") and l["passages"] >= 5
        continue
    worst["abs"] = max(worst["abs"], ea)
    ok = ok and ea <= 0.014
    if inner:
        worst["scale"] = max(worst["scale"], abs(sc - 1))
        worst["shape"] = max(worst["shape"], rc)
        shapes.append(rc)
        ok = ok and abs(sc - 1) <= 0.015 and rc <= 0.02
    else:  # near a bearing: the line's error over its own peak
        edge = min(xs, L - xs) < 0.5
        worst["edge" if edge else "near"] = max(worst.get("edge" if edge else "near", 0), ec)
        ok = ok and ec <= 0.025
    if wrong:
        ok = ok and ec < em and l["chosen"] == "calibrated"
if not quick:
    shapes.sort()
    med = shapes[len(shapes) // 2] if shapes else 1
    ok = ok and med <= 0.01
    ok = ok and all(0.4 <= ws[i] <= 0.7 for i in (0, len(x) - 1))
    ok = ok and all(0.9 <= v <= 1.1 for xi, v in zip(x, ws) if 3 <= xi <= 28.5)
    print("sensors 2.5 m or more from a bearing: calibrated scale within %.2f %%, shape within %.2f %% (median "
          "%.2f %%) of the true line; nearer: error within %.2f %% (0.3 m from it) and %.2f %% of their own peak; "
          "every line within %.2f %% of the largest peak" % (100 * worst["scale"], 100 * worst["shape"], 100 * med,
          100 * worst.get("edge", 0), 100 * worst.get("near", 0), 100 * worst["abs"]))
    print("wheel share: " + " ".join("%.2f:%.3f" % (a, b) for a, b in zip(x, ws)))
print("ok" if ok else "FAILED")
PY
}

# ---- (a) the model right ----
if [ "$QUICK" != 1 ]; then
  mkdir -p "$T/a"
  baseline "$T/a" 5
  compare "$T/a/a.db" "" 0 > "$T/a/cmp.out" 2>&1
  cat "$T/a/cmp.out"
  check 'tail -1 "$T/a/cmp.out" | grep -qx ok' "(a) the model right: $(tail -3 "$T/a/cmp.out")"
fi

# ---- (b) the model wrong by 10 % over 4 m ----
mkdir -p "$T/b"
baseline "$T/b" 6 --damage "$DMG"
check 'grep -q "influence lines (weighing): [0-9]* passages; calibrated at" "$T/b/cal.out"' \
  "calibrate says which lines it chose: $(grep influence "$T/b/cal.out")"
compare "$T/b/a.db" "4.0,8.0,0.20" "$QUICK" > "$T/b/cmp.out" 2>&1
cat "$T/b/cmp.out"
check 'tail -1 "$T/b/cmp.out" | grep -qx ok' "(b) the model wrong at S05-S08: $(tail -3 "$T/b/cmp.out")"

# ---- (c) the weighing after the calibration ----
"$BIN" simulate -o "$T/c" --period 2026-12 --passages $N2 --seed 7 --truth --damage "$DMG" > /dev/null 2>&1 ||
  bad "simulating 2026-12"
cp "$T/b/a.db" "$T/before.db"
sqlite3 "$T/before.db" "DELETE FROM calibrations" 2> /dev/null || python3 -c "
import sqlite3, sys; db = sqlite3.connect(sys.argv[1]); db.execute('DELETE FROM calibrations'); db.commit()" "$T/before.db"
"$BIN" ingest -a "$T/before.db" "$T/c" > "$T/c.before.out" 2>&1 || bad "ingesting 2026-12 uncalibrated"
"$BIN" ingest -a "$T/b/a.db" "$T/c" > "$T/c.after.out" 2>&1 || bad "ingesting 2026-12 calibrated"
check 'grep -q "span 2: weighing with the influence lines of the calibration against 2026-11" "$T/c.after.out"' \
  "ingest says it weighs with the calibration's lines: $(cat "$T/c.after.out")"
python3 - "$T/c" "$T/before.db" "$T/b/a.db" "$QUICK" > "$T/c.out" 2>&1 << 'PY'
import glob, sqlite3, sys
from records import header
rec, quick = sys.argv[1], sys.argv[4] == "1"
def rms(db):
    db = sqlite3.connect(db)
    e = []
    for p in sorted(glob.glob(rec + "/*.truth.csv")):
        h = header(p)
        mass = sum(float(v) for v in h["axle_loads_kN"].split(",")) * 1e3 / 9.80665
        row = db.execute("SELECT train_mass_kg FROM passages WHERE passage = ? AND span = 2",
                         (h["passage"],)).fetchone()
        if row and row[0]:
            e.append(row[0] / mass - 1)
    return len(e), (sum(v * v for v in e) / max(1, len(e))) ** 0.5, sum(e) / max(1, len(e))
n0, r0, m0 = rms(sys.argv[2])
n1, r1, m1 = rms(sys.argv[3])
print("train mass error over %d passages: rms %.3f %% (mean %+.3f %%) with the model's lines, %.3f %% (mean %+.3f %%) "
      "with the calibration's" % (n1, 100 * r0, 100 * m0, 100 * r1, 100 * m1))
ok = n0 == n1 and n1 >= (1 if quick else 20) and (quick or r1 < r0)
print("ok" if ok else "FAILED")
PY
cat "$T/c.out"
check 'tail -1 "$T/c.out" | grep -qx ok' "(c) the weighing after the calibration: $(cat "$T/c.out")"
finish
