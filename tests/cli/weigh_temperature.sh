#!/bin/sh
# The weighing at the girder's temperature (issue 21): the modulus of the preset's
# concrete falls 0.2 % a degree (environment.E_per_c -0.002 about reference_c 15 degC),
# so a train over a warm girder strains it more than the same train over a cold one.
# The weighing's lines hold at one temperature — the configured model's at reference_c,
# a calibration's at its baseline's median temperature — and the loads are corrected to
# the passage's girder temperature (its record's temperature_c, or its temperature
# channels) by the modulus's ratio. On the preset with its seasons on, default noise
# and irregularity, the truth files' axle loads:
#   (a) no calibration: 10 passages at a girder pinned at 3 degC and 10 at 30 degC:
#       every train mass within 1.5 % of the truth's and their mean within 0.5 % (not
#       corrected they were about 2.4 % light at 3 degC and 3 % heavy at 30 degC);
#   (b) a calibration on a baseline of 30 passages at 5 degC (its lines' temperature
#       stored: the median of the passages' measured ones, within 0.5 degC), then 10 passages at 28 degC weighed with its lines: their mean
#       within 0.6 % (not corrected: some 4.7 % heavy).
# SW_QUICK=1 (the sanitizer build): 3 passages each, a baseline of 8.
BIN=$1
. "$(dirname "$0")/lib/harness.sh"
NP=10 NB=30
[ "${SW_QUICK:-0}" = 1 ] && NP=3 NB=8

"$BIN" config show > "$T/preset.yaml" 2> "$T/err" || bad "config show: $(cat "$T/err")"
sed -e 's/^  enabled: false$/  enabled: true/' "$T/preset.yaml" > "$T/on.yaml"
check 'grep -q "^  enabled: true$" "$T/on.yaml"' "the preset with its seasons on"

# simulate DIR PERIOD N SEED TEMPERATURE
simulate() {
  "$BIN" -q simulate -c "$T/on.yaml" -o "$1" --period "$2" --passages "$3" --seed "$4" --temperature "$5" \
    --truth > /dev/null 2> "$T/err" || bad "simulate $2 at $5 degC: $(cat "$T/err")"
}
# ingest DB DIR
ingest() {
  "$BIN" ingest -c "$T/on.yaml" -a "$1" "$2" > "$T/ingest.out" 2>&1 || bad "ingest $2: $(tail -3 "$T/ingest.out")"
}
# masses DB DIR LIMIT MEAN_LIMIT LABEL: each train mass against its truth file's
masses() {
  python3 - "$@" << 'PY'
import glob, sqlite3, sys
from records import header
db, rec, lim, mlim, label = sqlite3.connect(sys.argv[1]), sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), sys.argv[5]
errs, fails = [], []
for p in sorted(glob.glob(rec + "/*.truth.csv")):
    h = header(p)
    truth = sum(float(x) for x in h["axle_loads_kN"].split(",")) * 1e3 / 9.80665
    row = db.execute("SELECT train_mass_kg, temperature_c FROM passages WHERE passage = ? AND span = 2",
                     (h["passage"],)).fetchone()
    if not row or row[0] is None:
        fails.append(f"{h['passage']}: not weighed")
        continue
    e = row[0] / truth - 1
    errs.append(e)
    if not abs(e) <= lim:
        fails.append(f"{h['passage']} at {row[1]} degC: train mass error {100 * e:+.2f} %")
mean = sum(errs) / len(errs) if errs else float("nan")
print(f"{label}: {len(errs)} passages, train mass error {100 * min(errs, default=0):+.2f} ... "
      f"{100 * max(errs, default=0):+.2f} %, mean {100 * mean:+.2f} %")
if not abs(mean) <= mlim:
    fails.append(f"mean train mass error {100 * mean:+.2f} %")
for f in fails:
    print("FAIL", label, f)
PY
}

# ---- (a) the configured model's lines, at 3 and 30 degC ----
for c in 3 30; do
  simulate "$T/rec$c" 2026-03 $NP 41 $c
  ingest "$T/a$c.db" "$T/rec$c"
  masses "$T/a$c.db" "$T/rec$c" 0.015 0.005 "(a) $c degC" > "$T/v$c" 2>&1
  cat "$T/v$c"
  check '! grep -q "^FAIL" "$T/v$c"' "(a) weighed at $c degC: $(grep '^FAIL' "$T/v$c" | head -3)"
done

# ---- (b) a calibration's lines at 5 degC, a month at 28 degC ----
simulate "$T/base" 2026-01 $NB 42 5
ingest "$T/b.db" "$T/base"
"$BIN" -q calibrate -c "$T/on.yaml" -a "$T/b.db" --baseline 2026-01 > "$T/cal.out" 2> "$T/err" ||
  bad "calibrate: $(cat "$T/err")"
python3 - "$T/b.db" > "$T/lt" << 'PY'
import json, sqlite3, sys
db = sqlite3.connect(sys.argv[1])
c = json.loads(db.execute("SELECT parameters FROM calibrations WHERE span = 2 ORDER BY id DESC LIMIT 1").fetchone()[0])
t = c["influence_lines"]["lines_temperature_c"]
print("ok" if t is not None and abs(t - 5) <= 0.5 else "FAILED", t)
PY
check 'grep -q "^ok" "$T/lt"' "the calibration's lines held at the baseline's 5 degC (within 0.5): $(cat "$T/lt")"
simulate "$T/warm" 2026-07 $NP 43 28
ingest "$T/b.db" "$T/warm"
check 'grep -q "weighing with the influence lines of the calibration" "$T/ingest.out"' \
  "the warm month weighed with the calibration's lines: $(cat "$T/ingest.out")"
masses "$T/b.db" "$T/warm" 0.02 0.006 "(b) 28 degC, lines of 5 degC" > "$T/vb" 2>&1
cat "$T/vb"
check '! grep -q "^FAIL" "$T/vb"' "(b) weighed at 28 degC with the lines of 5 degC: $(grep '^FAIL' "$T/vb" | head -3)"
finish
