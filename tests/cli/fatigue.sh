#!/bin/sh
# Fatigue of details from the measured strain (issue 20), end to end:
#   - a simulated steel span (the preset's girder with steel plates) and three details:
#     a gauge on the bottom flange (EN 1993-1-9 category 71), plane sections at the
#     soffit at mid-span (a user-defined single-slope curve) and a detail exactly at the
#     neutral axis; a month of passages, and the next month holding each of them twice;
#   - the period's damage equals the sum over its passages, computed here from the
#     archive's histograms with the curves written out in this file; twice the
#     passages, twice the damage; the neutral axis counts no cycle; the largest range at
#     the gauge is E times the gauge's own largest strain swing in the record files; the
#     equivalent range and the remaining life against their closed forms;
#   - a faulty gauge counts nothing (and says why), the plane sections go on without it;
#   - on the preset (prestressed concrete), the tendon's damage is negligible and its
#     life capped, said so in the JSON; a damage watch level below it raises the
#     condition to watch with the reason.
# Usage: sh fatigue.sh BIN DATADIR
BIN=$1
. "$(dirname "$0")/lib/harness.sh"

# ---- the steel span: plates of steel, its neutral axis computed here ----
"$BIN" config show > "$T/base.yaml"
python3 - "$T" << 'PY'
import re, sys
t = sys.argv[1]
s = open(t + "/base.yaml").read()
# a steel box: deck plate 5.0 x 0.02 m, two webs 12 mm x 2.2 m, bottom flange 2.5 x 0.02 m
plates = [("deck", "top", 5.0, 0.02, 2.39), ("webs", "web", 0.024, 2.2, 1.2), ("bottom flange", "bottom", 2.5, 0.02, 0.01)]
E = 2.1e11
block = "    plates:\n" + "".join(
    '      - {name: "%s", role: %s, width_m: %r, thickness_m: %r, z_m: %r, E_Pa: %r}\n' % (n, r, b, h, z, E)
    for n, r, b, h, z in plates)
s = re.sub(r"    plates:.*?\n(    mass_kg_m)", block + r"\1", s, flags=re.S)
s = s.replace("mass_kg_m: 35000", "mass_kg_m: 15000").replace("stiffness_factor: 2.392", "stiffness_factor: 1")
A = sum(b * h for _, _, b, h, _ in plates)
z_na = sum(b * h * z for _, _, b, h, z in plates) / A
open(t + "/z_na", "w").write(repr(z_na))
fatigue = """fatigue:
  curves:
    - {id: steel-one-slope, N_ref: 2.0e6, delta_sigma_ref_MPa: 71, m1: 3}
  details:
    - {name: flange-S16, span: 2, gauge: S16, E_Pa: 2.1e11, curve: "EN1993-1-9:71"}
    - {name: soffit-mid, span: 2, x_m: 15.75, z_m: 0, E_Pa: 2.1e11, curve: steel-one-slope}
    - {name: neutral-axis, span: 2, x_m: 15.75, z_m: %r, E_Pa: 2.1e11, curve: "EN1993-1-9:71"}
  traffic_growth: 0
""" % z_na
s = re.sub(r"^fatigue:\n(?:  .*\n)*", fatigue, s, flags=re.M)
open(t + "/steel.yaml", "w").write(s)
open(t + "/grow.yaml", "w").write(s.replace("  traffic_growth: 0\n", "  traffic_growth: 0.03\n"))
PY
check '"$BIN" config show -c "$T/steel.yaml" > /dev/null 2>&1' "the steel configuration loads"

"$BIN" simulate -c "$T/steel.yaml" -o "$T/nov" --period 2026-11 --passages 6 --seed 5 --drift 0 > /dev/null 2>&1 ||
  bad "simulating November on the steel span"
# December: every November passage twice (its samples as they are, new ids and times);
# January: one passage with gauge S16 dead (flat)
python3 - "$T" << 'PY'
import glob, os, sys
t = sys.argv[1]
for d in ("dec", "jan"):
    os.makedirs(t + "/" + d, exist_ok=True)
src = sorted(glob.glob(t + "/nov/*.csv"))
def copy(path, out, stamp, pid, dead=None):
    with open(path) as f, open(out, "w") as o:
        col = None
        for line in f:
            if line.startswith("# passage:"):
                line = "# passage: %s\n" % pid
            elif line.startswith("# start_utc:"):
                line = "# start_utc: %s\n" % stamp
            elif line.startswith("time_s"):
                col = line.rstrip("\n").split(",").index(dead) if dead else None
            elif not line.startswith("#") and col is not None:
                cells = line.rstrip("\n").split(",")
                cells[col] = "0.000"
                line = ",".join(cells) + "\n"
            o.write(line)
for k, p in enumerate(src):
    for rep in range(2):
        stamp = "2026-12-%02dT%02d:00:00Z" % (k + 1, 6 + 10 * rep)
        copy(p, "%s/dec/r%d-%d.csv" % (t, k, rep), stamp, stamp + "-%d" % rep)
copy(src[0], t + "/jan/dead.csv", "2027-01-05T06:00:00Z", "2027-01-05T06:00:00Z-dead", dead="S16")
PY
"$BIN" ingest -c "$T/steel.yaml" -a "$T/a.db" "$T/nov" "$T/dec" "$T/jan" > "$T/ingest.out" 2>&1 ||
  bad "ingesting the steel span's records: $(tail -3 "$T/ingest.out")"
check 'grep -q "19 passages ingested" "$T/ingest.out"' "6 + 12 + 1 passages ingested: $(tail -1 "$T/ingest.out")"
for p in 2026-11 2026-12 2027-01; do
  "$BIN" assess -c "$T/steel.yaml" -a "$T/a.db" --period $p --baseline 2026-11 -o "$T/$p.json" > /dev/null 2>&1 ||
    bad "assessing $p"
done
"$BIN" assess -c "$T/grow.yaml" -a "$T/a.db" --period 2026-11 --baseline 2026-11 -o "$T/grow.json" > /dev/null 2>&1 ||
  bad "assessing 2026-11 with traffic growth"

python3 - "$T" > "$T/checks.out" 2>&1 << 'PY'
import glob, json, math, sqlite3, sys
t = sys.argv[1]
def det(path, name):
    fat = json.load(open(path))["spans"][0]["fatigue"]
    return {d["name"]: d for d in fat["details"]}[name], fat
fails = []
def want(cond, what):
    if not cond:
        fails.append(what)

# the curves, written out: EN 1993-1-9 category 71 with gamma_Mf 1.35 (knee 5e6, m 5
# to the cut-off at 1e8), and the configuration's single slope
def n_cat71(r):
    rc = 71 / 1.35
    rd = rc * (2e6 / 5e6) ** (1 / 3)
    rl = rd * (5e6 / 1e8) ** (1 / 5)
    if r < rl:
        return math.inf
    return 5e6 * (rd / r) ** 5 if r < rd else 2e6 * (rc / r) ** 3
def n_one(r):
    return 2e6 * (71 / r) ** 3
curves = {"flange-S16": n_cat71, "soffit-mid": n_one, "neutral-axis": n_cat71}

# the archive's histograms, passage by passage
db = sqlite3.connect(t + "/a.db")
rows = db.execute("SELECT p.period, c.detail, b.count, b.range_sum_MPa FROM fatigue_bins b "
                  "JOIN fatigue_counts c ON c.passage_id = b.passage_id AND c.idx = b.idx "
                  "JOIN passages p ON p.id = b.passage_id").fetchall()
# the damage of a bin (40 a decade from 0.01 MPa): a cycle's damage linear in its range
# between the bin's edges, so count and range sum give it
def g(name, r):
    return 1 / curves[name](r)
def bin_damage(name, c, s):
    k = math.floor(40 * math.log10((s / c) / 0.01) + 1e-9)
    lo, hi = 0.01 * 10 ** (k / 40), 0.01 * 10 ** ((k + 1) / 40)
    if not lo <= s / c < hi:  # the mean on an edge: the bin below
        k -= 1
        lo, hi = 0.01 * 10 ** (k / 40), 0.01 * 10 ** ((k + 1) / 40)
    return c * g(name, lo) + (s - c * lo) * (g(name, hi) - g(name, lo)) / (hi - lo)
def damage(period, name):
    return sum(bin_damage(name, c, s) for p, d, c, s in rows if p == period and d == name)
for name in curves:
    nov, _ = det(t + "/2026-11.json", name)
    dec, _ = det(t + "/2026-12.json", name)
    want(nov["passages"] == 6 and nov["passages_counted"] == 6, "%s: 6 passages counted: %r" % (name, nov))
    want(dec["passages_counted"] == 12, "%s: December counts 12" % name)
    d_sum = damage("2026-11", name)
    want(abs(nov["damage_period"] - d_sum) <= 1e-9 * d_sum, "%s: period damage %r, sum over passages %r" % (name, nov["damage_period"], d_sum))
    want(abs(dec["damage_period"] - 2 * nov["damage_period"]) <= 1e-9 * nov["damage_period"], "%s: twice the passages, twice the damage: %r, %r" % (name, dec["damage_period"], nov["damage_period"]))
    want(dec["cycles"] == 2 * nov["cycles"], "%s: twice the cycles" % name)
    want(abs(dec["damage_total"] - (nov["damage_period"] + dec["damage_period"])) <= 1e-9 * dec["damage_total"], "%s: December's total is November's and its own" % name)
flange, fat = det(t + "/2026-11.json", "flange-S16")
soffit, _ = det(t + "/2026-11.json", "soffit-mid")
neutral, _ = det(t + "/2026-11.json", "neutral-axis")
want(flange["damage_period"] > 0 and soffit["damage_period"] > 0, "the steel details take damage: %r %r" % (flange["damage_period"], soffit["damage_period"]))
want(neutral["cycles"] == 0 and neutral["damage_period"] == 0 and neutral["max_range_MPa"] == 0, "the neutral axis counts nothing: %r" % neutral)
want(flange["path"].startswith("gauge S16"), "the gauge's path: %s" % flange["path"])
want(soffit["path"].startswith("plane sections: S16") and "S17" in soffit["path"], "plane sections through S16 and S17: %s" % soffit["path"])
# the largest range at the gauge: E times its largest swing over a passage
swing = 0
for p in glob.glob(t + "/nov/*.csv"):
    v = []
    col = None
    for line in open(p):
        if line.startswith("time_s"):
            col = line.rstrip("\n").split(",").index("S16")
        elif col is not None:
            v.append(float(line.split(",")[col]))
    swing = max(swing, max(v) - min(v))
want(abs(flange["max_range_MPa"] - 2.1e11 * 1e-12 * swing) <= 0.01 * flange["max_range_MPa"], "the largest range %r MPa against E x swing %r MPa" % (flange["max_range_MPa"], 2.1e11 * 1e-12 * swing))
# the equivalent range on the single slope: 2e6 cycles of it do the damage D, so
# 2e6 (71 / r)^3 = 2e6 / D, r = 71 D^(1/3)
eq = 71 * damage("2026-11", "soffit-mid") ** (1 / 3)
want(abs(soffit["equivalent_range_MPa"] - eq) <= 1e-9 * eq, "equivalent range %r against %r" % (soffit["equivalent_range_MPa"], eq))
# the remaining life: November's damage scaled to a year (30 days), then (1 - D) / d;
# with 3 % growth ln(1 + (1 - D) ln 1.03 / d) / ln 1.03
d_year = soffit["damage_period"] * 365.25 / 30
want(abs(soffit["damage_per_year"] - d_year) <= 1e-9 * d_year, "damage a year %r" % soffit["damage_per_year"])
life = (1 - soffit["damage_total"]) / d_year
if life < 1000:
    want(abs(soffit["remaining_life_years"] - life) <= 1e-9 * life and not soffit["remaining_life_capped"], "life %r against %r" % (soffit["remaining_life_years"], life))
else:
    want(soffit["remaining_life_capped"] and soffit["remaining_life_years"] == 1000, "life capped at 1000: %r" % soffit)
grow, _ = det(t + "/grow.json", "soffit-mid")
lg = math.log(1 + (1 - grow["damage_total"]) * math.log(1.03) / d_year) / math.log(1.03)
want(abs(grow["remaining_life_years"] - min(lg, 1000)) <= 1e-9 * lg, "life with growth %r against %r" % (grow["remaining_life_years"], lg))
want(fat["governing"] in ("flange-S16", "soffit-mid"), "the governing detail: %r" % fat["governing"])
# January: S16 dead
jf, _ = det(t + "/2027-01.json", "flange-S16")
js, _ = det(t + "/2027-01.json", "soffit-mid")
want(jf["passages"] == 1 and jf["passages_counted"] == 0 and jf["cycles"] == 0, "a dead gauge counts nothing: %r" % jf)
want(jf["path"].startswith("not counted: gauge S16 flat"), "and says why: %s" % jf["path"])
want(js["passages_counted"] == 1 and "S16" not in js["path"] and js["cycles"] > 0, "the plane sections go on without S16: %s" % js["path"])
print("\n".join(fails) if fails else "ok")
PY
check 'grep -qx ok "$T/checks.out"' "steel span: $(cat "$T/checks.out")"

# ---- the preset: a prestressed concrete girder's tendon ----
"$BIN" simulate -o "$T/pc" --period 2026-11 --passages 4 --seed 2 > /dev/null 2>&1 || bad "simulating the preset"
"$BIN" ingest -a "$T/pc.db" "$T/pc" > /dev/null 2>&1 || bad "ingesting the preset's records"
"$BIN" assess -a "$T/pc.db" --period 2026-11 --baseline 2026-11 -o "$T/pc.json" > /dev/null 2>&1 || bad "assessing the preset"
python3 - "$T" > "$T/pc.out" 2>&1 << 'PY'
import json, sys
fat = json.load(open(sys.argv[1] + "/pc.json"))["spans"][0]["fatigue"]
d = {x["name"]: x for x in fat["details"]}["tendon-mid"]
ok = (d["passages_counted"] == 4 and 0 < d["damage_total"] < 1e-6 and d["remaining_life_capped"]
      and d["remaining_life_years"] == fat["life_cap_years"] == 1000 and 0 < d["equivalent_range_MPa"] < 50
      and d["curve_source"].startswith("EN 1992-1-1:2004, Table 6.4N") and not fat["watch"])
print("ok" if ok else json.dumps(d)[:600])
PY
check 'grep -qx ok "$T/pc.out"' "preset tendon: $(cat "$T/pc.out")"
# the fatigue watch level: a damage limit below what the tendon took raises the
# preset's good condition to watch, with the reason
"$BIN" config show | sed 's/^  damage_watch: 0.5$/  damage_watch: 1e-30/' > "$T/pc-watch.yaml"
"$BIN" assess -c "$T/pc-watch.yaml" -a "$T/pc.db" --period 2026-11 --baseline 2026-11 -o "$T/pcw.json" > /dev/null 2>&1 ||
  bad "assessing the preset with a fatigue watch level"
python3 - "$T" > "$T/pcw.out" 2>&1 << 'PY'
import json, sys
t = sys.argv[1]
good = json.load(open(t + "/pc.json"))["spans"][0]
s = json.load(open(t + "/pcw.json"))["spans"][0]
ok = (good["condition"] == "good" and s["condition"] == "watch" and s["fatigue"]["watch"]
      and "fatigue of tendon-mid: cumulative damage" in s["condition_reasons"]
      and "reaches the watch level 1e-30" in s["fatigue"]["reasons"])
print("ok" if ok else "%s / %s: %s" % (good["condition"], s["condition"], s["condition_reasons"]))
PY
check 'grep -qx ok "$T/pcw.out"' "fatigue watch: $(cat "$T/pcw.out")"
finish
