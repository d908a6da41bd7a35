#!/bin/sh
# Acceptance of "gauge fault or degradation?" (issue 24; README, Gauge fault or
# degradation), default noise, irregularity and traffic, 30 passages a period, ten
# seeds, each seed with its own healthy baseline (calibrated once) shared by its cases:
# - a gain of +30 % at S16, the gauge nearest mid-span, from the period's start:
#   classed "possible gauge fault", the span not alert, in at least 9 of 10 seeds;
# - a real zone of 30 %, 1 m long, under S16: "degradation" and alert in 9 of 10;
# - a gain of +20 % at S07 (6.3 m), where the degree it mimics (about 26 %) lowers f1
#   by about 0.15 %, below what a period resolves: "undecided" with the smallest
#   resolvable α stated (9 of 10);
# - with a second gauge S33 at that section (6.35 m, counted as the same section by
#   assessment.redundant_within_m 0.1): the gain fault at S07 classed "possible gauge
#   fault", a real 30 % zone there "degradation" (9 of 10 each).
# The layout with S33 serves every case; "without a redundant gauge" is the same
# archive assessed with assessment.redundant_within_m 0.01 (S33 then counts as another
# section). Ctest gives the test two processors (tests/CMakeLists.txt), so it runs
# alone and runs two seeds at a time. SW_QUICK=1 (the sanitizer build): one seed, 16
# passages a period, the path only (every finding classed, its evidence in the JSON).
BIN=$1
. "$(dirname "$0")/lib/harness.sh"
QUICK=${SW_QUICK:-0}
NP=30
SEEDS="1 2 3 4 5 6 7 8 9 10"
[ "$QUICK" = 1 ] && NP=16 && SEEDS=1

"$BIN" config show > "$T/preset.yaml" 2> "$T/err" || bad "config show: $(cat "$T/err")"
# a second gauge S33 beside S07; the calibration's degrees every 10 % (10 ... 50: half the
# default grid's zone models, the test's largest cost)
sed -e 's/^sensors:.*$/&\n  - {id: S33, span: 2, x_m: 6.35, fibre: bottom, gauge_m: 0.1}/' \
  -e 's/^    alpha_min_pct: 5$/    alpha_min_pct: 10/' -e 's/^    alpha_step_pct: 5$/    alpha_step_pct: 10/' \
  "$T/preset.yaml" > "$T/red.yaml"
sed -e 's/^  redundant_within_m: .*$/  redundant_within_m: 0.01/' "$T/red.yaml" > "$T/nored.yaml"
check 'grep -q "id: S33" "$T/red.yaml" && grep -q "alpha_step_pct: 10" "$T/red.yaml" &&
       grep -q "redundant_within_m: 0.01" "$T/nored.yaml"' \
  "the test's configurations"

# seed S: its archive, baseline and four periods, assessed into $T/S/PERIOD[-nored].json;
# a failing step leaves its message in $T/S/fail
seed() {
  s=$1 d="$T/$1"
  mkdir -p "$d"
  sim() { # PERIOD SEED ARGS...
    p=$1 k=$2
    shift 2
    "$BIN" -q simulate -c "$T/red.yaml" -o "$d/rec/$p" --period "$p" --passages "$NP" --seed "$k" "$@" \
      > /dev/null 2> "$d/err" || echo "simulate $p: $(cat "$d/err")" >> "$d/fail"
  }
  sim 2026-01 $((100 * s + 1))
  sim 2026-02 $((100 * s + 2)) --sensor-fault S16:gain=1.3,from=2026-02
  sim 2026-03 $((100 * s + 3)) --damage span=2,x=15.3,length=1,alpha=0.3
  sim 2026-04 $((100 * s + 4)) --sensor-fault S07:gain=1.2,from=2026-04
  sim 2026-05 $((100 * s + 5)) --damage span=2,x=6.3,length=1,alpha=0.3
  "$BIN" -q ingest -c "$T/red.yaml" -a "$d/a.db" "$d/rec" > /dev/null 2> "$d/err" ||
    echo "ingest: $(cat "$d/err")" >> "$d/fail"
  "$BIN" -q calibrate -c "$T/red.yaml" -a "$d/a.db" --baseline 2026-01 --jobs 1 > /dev/null 2> "$d/err" ||
    echo "calibrate: $(cat "$d/err")" >> "$d/fail"
  for p in 2026-02 2026-03 2026-04 2026-05; do
    "$BIN" -q assess -c "$T/red.yaml" -a "$d/a.db" --period $p -o "$d/$p.json" 2> "$d/err" ||
      echo "assess $p: $(cat "$d/err")" >> "$d/fail"
  done
  for p in 2026-04 2026-05; do
    "$BIN" -q assess -c "$T/nored.yaml" -a "$d/a.db" --period $p -o "$d/$p-nored.json" 2> "$d/err" ||
      echo "assess $p (no redundant gauge): $(cat "$d/err")" >> "$d/fail"
  done
  rm -rf "$d/rec"
}
# two seeds at a time
set -- $SEEDS
while [ $# -gt 0 ]; do
  seed "$1" &
  [ $# -gt 1 ] && seed "$2"
  wait
  shift
  [ $# -gt 0 ] && shift
done
for s in $SEEDS; do
  [ -f "$T/$s/fail" ] && bad "seed $s: $(cat "$T/$s/fail")"
done

python3 - "$T" "$QUICK" $SEEDS > "$T/verdict" << 'PY'
import json, sys
T, quick, seeds = sys.argv[1], sys.argv[2] == "1", sys.argv[3:]
# case: (period, file suffix, gauge, expected class, condition test, its words)
cases = [
    ("S16 gain 1.3", "2026-02", "", "S16", "possible gauge fault", lambda c: c != "alert", "not alert"),
    ("S16 zone 30 %", "2026-03", "", "S16", "degradation", lambda c: c == "alert", "alert"),
    ("S07 gain 1.2, no redundant gauge", "2026-04", "-nored", "S07", "undecided", lambda c: True, ""),
    ("S07 gain 1.2, redundant S33", "2026-04", "", "S07", "possible gauge fault", lambda c: c != "alert",
     "not alert"),
    ("S07 zone 30 %, redundant S33", "2026-05", "", "S07", "degradation", lambda c: c == "alert", "alert"),
]
def z(line, key, digits=1):
    return "-" if not line or line.get(key) is None else "%.*f" % (digits, line[key])
fails = []
for name, period, suffix, gauge, want, cond, cond_words in cases:
    good = 0
    print(name + ":")
    for s in seeds:
        sp = json.load(open(f"{T}/{s}/{period}{suffix}.json"))["spans"][0]
        f = [d for d in sp["damage"] if d["sensor"] == gauge]
        others = [d["sensor"] for d in sp["damage"] if d["sensor"] != gauge]
        if not f:
            print(f"  seed {s}: {gauge} not located ({sp['condition']}; found {others})")
            continue
        d = f[0]
        e = d["evidence"]
        fq, rd, sm = e["frequency"], e["redundant"], e["strain_mode"]
        ok = d["class"] == want and cond(sp["condition"])
        if want == "undecided":
            ok = ok and e["alpha_resolvable_pct"] is not None
        if quick:
            ok = d["class"] in ("degradation", "possible gauge fault", "undecided") and "frequency" in e
        good += ok
        ares = e["alpha_resolvable_pct"]
        print(f"  seed {s}: {d['class']}, {sp['condition']}; alpha {d['alpha_pct']:.1f} %"
              f"; f1 predicted {z(fq, 'predicted_pct', 2)} observed {z(fq, 'observed_pct', 2)}"
              f" +- {z(fq, 'sigma_pct', 2)} %"
              f" (z as predicted {z(fq, 'z_as_predicted')}, no change {z(fq, 'z_alternative')})"
              f"; strain mode z {z(sm, 'z_as_predicted')} / {z(sm, 'z_alternative')}"
              + (f"; {e['redundant_gauge']} predicted {z(rd, 'predicted_pct')} observed"
                 f" {z(rd, 'observed_pct')} +- {z(rd, 'sigma_pct')} %,"
                 f" z {z(rd, 'z_as_predicted')} / {z(rd, 'z_alternative')}"
                 if rd else "")
              + (f"; smallest resolvable alpha {ares:.0f} %" if ares is not None else "; no alpha resolvable")
              + (f"; also {others}" if others else ""))
    need = len(seeds) if quick else 9
    print(f"  {good} of {len(seeds)} {want}{', ' + cond_words if cond_words else ''}")
    if good < need:
        fails.append(f"{name}: {good} of {len(seeds)} classed {want}{', ' + cond_words if cond_words else ''}")
for f in fails:
    print("FAIL", f)
PY
cat "$T/verdict" >&2
check '[ -s "$T/verdict" ] && ! grep -q "^FAIL" "$T/verdict"' \
  "every acceptance point holds ($(grep -c '^FAIL' "$T/verdict") failures)"
finish
