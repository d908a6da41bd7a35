#!/bin/sh
# Acceptance on simulated years with seasons (issue 17): the preset with its default
# climate (freezing winters) switched on, default noise and irregularity, 30 passages
# a month. A whole healthy year (2026) is the baseline, then a second year:
# - healthy for its first six months: no month graded watch or alert and nothing
#   located, in each of 10 seeds (the false alarms are counted per span-year);
# - seed 1 from month seven: a degradation at S13 (12.3 m) of alpha 20 %, then 35 %:
#   located in its first month, alpha within 5 points;
# - seed 1, month nine: a distributed stiffness loss (EI 1 % lower, f1 0.5 %) with
#   no local change: the drop of f1 at the reference temperature is significant;
# - seed 1 with one summer month (2026-07) as the only baseline, the healthy January
#   2027: not alert, temperature_extrapolated, nothing located.
# The healthy seeds calibrate on a small grid of degrees (10, 20, 30 %: nothing is to
# be quantified there); seed 1 on the default one. SW_QUICK=1 (the sanitizer build,
# some five times slower) runs seed 1 alone on the small grid, a January and a July
# as the baseline and the January after: the path, not the statistics.
BIN=$1
. "$(dirname "$0")/lib/harness.sh"
QUICK=${SW_QUICK:-0}
NP=30
SEEDS="1 2 3 4 5 6 7 8 9 10"
BASE_MONTHS="01 02 03 04 05 06 07 08 09 10 11 12"
HEALTHY="01 02 03 04 05 06"
if [ "$QUICK" = 1 ]; then
  SEEDS=1
  BASE_MONTHS="01 07"
  HEALTHY="01"
fi
BASE="2026-01..2026-12"
[ "$QUICK" = 1 ] && BASE="2026-01,2026-07"

# the preset with its seasons on; a copy with the small calibration grid; a copy of
# span 2 with EI 1 % lower (the distributed loss)
"$BIN" config show > "$T/preset.yaml" 2> "$T/err" || bad "config show: $(cat "$T/err")"
python3 - "$T" << 'PY'
import re, sys
T = sys.argv[1]
y = open(f"{T}/preset.yaml").read()
env = re.search(r"^environment:\n((?:  .*\n)+)", y, re.M)
assert env, "no environment section in config show"
on = y[:env.start()] + env.group(0).replace("  enabled: false", "  enabled: true") + y[env.end():]
assert "  enabled: true" in on
open(f"{T}/seasons.yaml", "w").write(on)
small = re.sub(r"(\n    alpha_min_pct:) [^\n]*", r"\1 10", on)
small = re.sub(r"(\n    alpha_max_pct:) [^\n]*", r"\1 30", small)
small = re.sub(r"(\n    alpha_step_pct:) [^\n]*", r"\1 10", small)
small = re.sub(r"(\n    fit_degree:) [^\n]*", r"\1 1", small)
open(f"{T}/small.yaml", "w").write(small)
# span 2's own stiffness factor, 1 % below the section's: its block in bridge.spans
k = float(re.search(r"^    stiffness_factor: ([0-9.eE+-]+)", on, re.M).group(1))
blocks = [m.start() for m in re.finditer(r"^    - length_m:", on, re.M)]
assert len(blocks) >= 2, "bridge.spans not as expected"
at = on.index("\n", on.index("span_m:", blocks[1])) + 1
soft = on[:at] + "      stiffness_factor: %.6g\n" % (0.99 * k) + on[at:]
open(f"{T}/soft.yaml", "w").write(soft)
PY
[ -s "$T/seasons.yaml" ] && [ -s "$T/soft.yaml" ] || bad "the test's configurations"

M="$T/manifest"
: > "$M"
# sim SEED PERIOD TRUTH CONFIG [simulate options]: TRUTH is "x:alpha", "soft" or "-"
sim() {
  s=$1 p=$2 truth=$3 cfg=$4
  shift 4
  "$BIN" -q simulate -c "$cfg" -o "$T/rec$s/$p" --period "$p" --passages "$NP" --seed "$s" "$@" > /dev/null \
    2> "$T/sim.err" || bad "simulate seed $s $p: $(cat "$T/sim.err")"
  echo "$s $p $truth" >> "$M"
}
dmg() { echo "--damage span=2,x=$1,length=1,alpha=$2"; }

for s in $SEEDS; do
  for m in $BASE_MONTHS; do sim "$s" "2026-$m" base "$T/seasons.yaml"; done
  for m in $HEALTHY; do sim "$s" "2027-$m" - "$T/seasons.yaml"; done
done
if [ "$QUICK" != 1 ]; then
  sim 1 2027-07 12.3:20 "$T/seasons.yaml" $(dmg 12.3 0.20)
  sim 1 2027-08 12.3:35 "$T/seasons.yaml" $(dmg 12.3 0.35)
  sim 1 2027-09 soft "$T/soft.yaml"
fi

for s in $SEEDS; do
  cfg="$T/small.yaml"
  [ "$s" = 1 ] && [ "$QUICK" != 1 ] && cfg="$T/seasons.yaml"
  "$BIN" -q ingest -c "$cfg" -a "$T/a$s.db" "$T/rec$s" > /dev/null 2> "$T/err" || bad "ingest seed $s: $(cat "$T/err")"
  "$BIN" -q calibrate -c "$cfg" -a "$T/a$s.db" --baseline "$BASE" > "$T/cal$s.out" 2> "$T/err"
  check '[ $? -eq 0 ]' "calibrate seed $s exits 0 ($(cat "$T/err"))"
done
cat "$T/cal1.out" >&2
while read -r s p truth; do
  [ "$truth" = base ] && continue
  cfg="$T/small.yaml"
  [ "$s" = 1 ] && [ "$QUICK" != 1 ] && cfg="$T/seasons.yaml"
  "$BIN" -q assess -c "$cfg" -a "$T/a$s.db" --period "$p" --baseline "$BASE" -o "$T/$s-$p.json" 2> "$T/err" ||
    bad "assess seed $s $p: $(cat "$T/err")"
done < "$M"
# one summer month as the only baseline, a winter month assessed against it
"$BIN" -q calibrate -c "$T/small.yaml" -a "$T/a1.db" --baseline 2026-07 > "$T/cal-summer.out" 2> "$T/err"
check '[ $? -eq 0 ]' "calibrate on the summer month exits 0 ($(cat "$T/err"))"
"$BIN" -q assess -c "$T/small.yaml" -a "$T/a1.db" --period 2027-01 --baseline 2026-07 -o "$T/summer-2027-01.json" \
  2> "$T/err" || bad "assess 2027-01 against 2026-07: $(cat "$T/err")"

python3 - "$T" "$M" > "$T/verdict" << 'PY'
import json, sys
T, M = sys.argv[1], sys.argv[2]
fails, lines = [], []
alarms, months = 0, 0
def span(path):
    return json.load(open(path))["spans"][0]
for line in open(M):
    s, p, truth = line.split()
    if truth == "base":
        continue
    a = span(f"{T}/{s}-{p}.json")
    t = a["temperature"]
    found = [(d["sensor"], d["x_m"], d["alpha_pct"]) for d in a["damage"]]
    lines.append(f"seed {s} {p}: {a['condition']:5} f1 {a['f1_hz']:.4f} Hz at {t['period_c']['median']:+.1f} degC, "
                 f"at {t['reference_c']:.0f} degC {a['f1_normalised_hz']:.4f} Hz ({a['f1_change_pct']:+.2f} %, "
                 f"z {a['f1_z']:+.1f}; measured {a['f1_change_measured_pct']:+.2f} %, z {a['f1_z_measured']:+.1f})"
                 f"{' extrapolated' if a['temperature_extrapolated'] else ''}; found {found}")
    if not t["normalised"]:
        fails.append(f"seed {s} {p}: not normalised for temperature")
    if truth == "-":
        months += 1
        if a["condition"] != "good" or found:
            alarms += 1
            fails.append(f"seed {s} {p}: healthy month graded {a['condition']}: {a['condition_reasons']}")
    elif truth == "soft":
        if not (a["f1_significant"] and a["f1_z"] <= -3):
            fails.append(f"seed {s} {p}: the distributed loss not significant (z {a['f1_z']:+.1f})")
    else:
        x, alpha = map(float, truth.split(":"))
        near = [f for f in found if abs(f[1] - x) <= 1.0]
        if not near:
            fails.append(f"seed {s} {p}: the zone at {x} m not located (found {found})")
        elif near[0][2] is None or abs(near[0][2] - alpha) > 5:
            fails.append(f"seed {s} {p}: alpha {near[0][2]} at {x} m, truth {alpha}")
        for f in found:
            if abs(f[1] - x) > 1.0:
                fails.append(f"seed {s} {p}: false location {f[0]} at {f[1]} m")
w = span(f"{T}/summer-2027-01.json")
lines.append(f"summer baseline, January: {w['condition']} at {w['temperature']['period_c']['median']:+.1f} degC, "
             f"f1 at the reference {w['f1_change_pct']:+.2f} % (z {w['f1_z']:+.1f}), extrapolated "
             f"{w['temperature_extrapolated']}, found {[d['sensor'] for d in w['damage']]}")
if w["condition"] == "alert":
    fails.append(f"summer baseline: the winter month graded alert: {w['condition_reasons']}")
if not w["temperature_extrapolated"]:
    fails.append("summer baseline: the winter month not marked temperature_extrapolated")
if w["damage"]:
    fails.append(f"summer baseline: the winter month located {[d['sensor'] for d in w['damage']]}")
years = months / 12  # span-years of healthy months
print(f"false alarms: {alarms} in {months} healthy span-months ({alarms / years if years else 0:.2f} per span-year)")
for l in lines:
    print("  ", l)
for f in fails:
    print("FAIL", f)
PY
cat "$T/verdict" >&2
check '! grep -q "^FAIL" "$T/verdict"' "every seasons acceptance point holds ($(grep -c '^FAIL' "$T/verdict") failures)"
check 'grep -q "temperature: " "$T/cal1.out"' "calibrate prints the temperature model"
finish
