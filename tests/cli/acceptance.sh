#!/bin/sh
# Acceptance of the assessment on simulated periods (default noise and irregularity,
# speeds 72-83 m/s, mixed load classes, 30 passages a period), against one healthy
# baseline that 'calibrate' marks:
# - the working conditions of the paper's Tables 4 and 7 located within one sensor
#   spacing (1 m) of every true zone, nothing else reported;
# - alpha within +-5 points of the truth (alpha >= 10 %, zones centred on a sensor)
#   and the 95 % interval holding the truth in at least 9 of 10 cases;
# - healthy against healthy over many seeds, and conditions III/IV (one speed, one
#   load class), report nothing;
# - Table 6: f1 falls and d_max rises with alpha at mid-span.
# SW_QUICK=1 (the sanitizer build, some five times slower) runs a subset with 16
# passages a period: conditions V and XI, III healthy, one healthy seed, one
# repetition, two degrees of the trend.
BIN=$1
. "$(dirname "$0")/lib/harness.sh"
QUICK=${SW_QUICK:-0}
NP=30
[ "$QUICK" = 1 ] && NP=16
M="$T/manifest"
: > "$M"
# sim PERIOD SEED TRUTH [simulate options]: TRUTH is "x:alpha,x:alpha" or "-" (healthy)
sim() {
  p=$1 s=$2 truth=$3
  shift 3
  "$BIN" -q simulate -o "$T/rec/$p" --period "$p" --passages "$NP" --seed "$s" "$@" > /dev/null 2> "$T/sim.err" ||
    bad "simulate $p: $(cat "$T/sim.err")"
  echo "$p $truth" >> "$M"
}
dmg() { echo "--damage span=2,x=$1,length=1,alpha=$2"; }

# full QUICK PERIOD ...: simulate only in the full run unless QUICK says "q"
full() { if [ "$QUICK" != 1 ] || [ "$1" = q ]; then shift; sim "$@"; fi; }
sim 2026-01 1 base
# Table 7, single and multiple zones at sensors (alpha chosen across the range)
full q 2027-01 11 4.3:30 $(dmg 4.3 0.30)
full - 2027-02 12 12.3:20 $(dmg 12.3 0.20)
full - 2027-03 13 16.3:40 $(dmg 16.3 0.40)
full - 2027-04 14 22.3:15 $(dmg 22.3 0.15)
full - 2027-05 15 4.3:25,22.3:35 $(dmg 4.3 0.25) $(dmg 22.3 0.35)
full - 2027-06 16 12.3:30,26.3:20 $(dmg 12.3 0.30) $(dmg 26.3 0.20)
full q 2027-07 17 4.3:15,12.3:30,26.3:45 $(dmg 4.3 0.15) $(dmg 12.3 0.30) $(dmg 26.3 0.45)
full - 2027-08 18 8.3:20,12.3:35,23.3:10 $(dmg 8.3 0.20) $(dmg 12.3 0.35) $(dmg 23.3 0.10)
# Table 4: I at mid-span (section a, 15.75 m: between sensors, so only the location is
# judged), II at sections b and c (4.3 m, 9.7 m from the sliding bearing = 21.8 m),
# III at one speed, IV all full load
full - 2027-09 19 15.75:30~ $(dmg 15.75 0.30)
full - 2027-10 20 4.3:30,21.8:30~ $(dmg 4.3 0.30) $(dmg 21.8 0.30)
full - 2027-11 21 16.3:30 --speed 74 $(dmg 16.3 0.30)
full - 2027-12 22 16.3:30 --load full $(dmg 16.3 0.30)
# III and IV healthy: one speed, one load class
full q 2028-01 31 - --speed 73
full - 2028-02 32 - --speed 82
full - 2028-03 33 - --load full
full - 2028-04 34 - --load partial
# healthy against healthy, other seeds (20 of them)
n_healthy=20
n_rep=10
[ "$QUICK" = 1 ] && n_healthy=1 && n_rep=1
# month I (1-based) counted from January of year Y: month Y I
month() { echo "$(($1 + ($2 - 1) / 12))-$(printf %02d $((($2 - 1) % 12 + 1)))"; }
i=1
while [ $i -le $n_healthy ]; do
  sim "$(month 2029 $i)" $((100 + i)) -
  i=$((i + 1))
done
# seeded repetitions for the interval's coverage: two zones each
i=1
while [ $i -le $n_rep ]; do
  sim "$(month 2032 $i)" $((200 + i)) 4.3:30,16.3:15 $(dmg 4.3 0.30) $(dmg 16.3 0.15)
  i=$((i + 1))
done
# Table 6: alpha 0, 10 ... 50 % at mid-span (sensor S17), the same passages (seed)
# each time, as the paper keeps speed and load
sim 2034-12 300 -
degrees="10 20 30 40 50"
[ "$QUICK" = 1 ] && degrees="40"
for a in $degrees; do
  sim "2034-$(printf %02d $((a / 10)))" 300 16.3:$a $(dmg 16.3 "0.$a")
done

"$BIN" -q ingest -a "$T/a.db" "$T/rec" > /dev/null 2> "$T/err" || bad "ingest: $(cat "$T/err")"
"$BIN" -q calibrate -a "$T/a.db" --baseline 2026-01 > "$T/cal.out" 2> "$T/err"
check '[ $? -eq 0 ]' "calibrate exits 0 ($(cat "$T/err"))"
while read -r p truth; do
  [ "$p" = 2026-01 ] && continue
  "$BIN" -q assess -a "$T/a.db" --period "$p" -o "$T/$p.json" 2> "$T/err" || bad "assess $p: $(cat "$T/err")"
done < "$M"

python3 - "$T" "$M" > "$T/verdict" << 'PY'
import json, sys
T, M = sys.argv[1], sys.argv[2]
fails, notes = [], []
cover = [0, 0]
alpha_err = []
trend = []
for line in open(M):
    p, truth = line.split()
    if truth == "base":
        continue
    s = json.load(open(f"{T}/{p}.json"))["spans"][0]
    found = [(d["x_m"], d["alpha_pct"], d["alpha_ci_pct"], d["sensor"]) for d in s["damage"]]
    zones = []
    if truth != "-":
        for z in truth.split(","):
            x, a = z.split(":")
            exact = not a.endswith("~")
            zones.append((float(x), float(a.rstrip("~")), exact))
    # every zone located within one spacing, every finding near a zone
    for x, a, exact in zones:
        near = [f for f in found if abs(f[0] - x) <= 1.0]
        if not near:
            fails.append(f"{p}: zone at {x} m not located (found {[(f[3], f[0]) for f in found]})")
        elif exact and a >= 10:
            f = min(near, key=lambda f: abs(f[0] - x))
            if f[1] is None:
                fails.append(f"{p}: no alpha at {x} m")
                continue
            alpha_err.append(f[1] - a)
            if abs(f[1] - a) > 5:
                fails.append(f"{p}: alpha {f[1]:.1f} % at {x} m, truth {a} %")
            if f[2]:
                cover[1] += 1
                cover[0] += f[2][0] <= a <= f[2][1]
                notes.append(f"{p} {x} truth {a} est {f[1]:.2f} [{f[2][0]:.2f}, {f[2][1]:.2f}]")
    for f in found:
        if not any(abs(f[0] - x) <= 1.0 for x, _, _ in zones):
            fails.append(f"{p}: false location {f[3]} at {f[0]} m (z {s['damage'][found.index(f)]['z_score']:.1f})")
    if p.startswith("2034-"):
        trend.append((0 if truth == "-" else float(truth.split(":")[1]), s["f1_hz"], s["d_max_mm"]))
trend.sort()
f1s = [t[1] for t in trend]
dms = [t[2] for t in trend]
if any(b >= a for a, b in zip(f1s, f1s[1:])):
    fails.append(f"Table 6: f1 does not fall monotonically: {trend}")
if any(b <= a for a, b in zip(dms, dms[1:])):
    fails.append(f"Table 6: d_max does not rise monotonically: {trend}")
if cover[1] == 0 or cover[0] < (0.9 if cover[1] >= 10 else 1.0) * cover[1]:
    fails.append(f"interval coverage {cover[0]}/{cover[1]} below 9 in 10")
print(f"alpha error: max {max(abs(e) for e in alpha_err):.2f} points, mean {sum(alpha_err)/len(alpha_err):+.2f}, "
      f"{len(alpha_err)} estimates; interval coverage {cover[0]}/{cover[1]}")
print("Table 6:", " ".join(f"{a:.0f}%: f1 {f:.4f} Hz d_max {d:.4f} mm" for a, f, d in trend))
for n in notes:
    print("  ", n)
for f in fails:
    print("FAIL", f)
PY
cat "$T/verdict" >&2
check '! grep -q "^FAIL" "$T/verdict"' "every acceptance point holds ($(grep -c '^FAIL' "$T/verdict") failures)"
check 'grep -q "r 0.99" "$T/cal.out"' "calibration: beta(alpha) correlation at least 0.99 ($(grep -o 'beta = [^)]*)' "$T/cal.out"))"
finish
