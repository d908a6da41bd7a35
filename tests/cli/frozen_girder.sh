#!/bin/sh
# Known trains over a frozen girder (issue 17's freezing, found in issue 16's work):
# below freezing the bearings and track restrain the girder's ends (the preset's
# full-freeze restraint 0.31: less sagging strain at mid-span, hogging near the
# bearings), and the trains' signatures of the free girder no longer fit. Such a
# passage was taken for a train in no library (up to 9 of 30 passages of a January of
# the seasons acceptance), its axles measured (16 or 33 of 32) and weighed through the
# free girder's lines. Here, on the preset with its seasons on, default noise and
# irregularity:
#   - passages at a girder pinned at -6 degC (fully frozen: the truth's end_restraint
#     0.31) and at 15 degC (free): each recognised as its declared train by its
#     signature, its speed within 0.5 % of the truth's;
#   - the frozen passages weighed through the frozen girder's lines and corrected to
#     the girder's temperature (the modulus at -6 degC is 4.2 % up: README, "Weighing"):
#     their train masses within +-4 % of the truth's, and within 1.5 % on average
#     (without the temperature's correction some 4 % light more; the free girder's
#     lines weighed them 11 % light: the restraint 0.31 takes a uniform load's
#     mid-span moment down by 8 kappa / (12 (2 + kappa)) = 9 %, a central point
#     load's by 13 %);
#   - the frozen passages' influence-line sums kept out of the calibration (the free
#     girder's lines are calibrated), the free passages' stored.
# SW_QUICK=1 (the sanitizer build): 3 passages of each.
BIN=$1
. "$(dirname "$0")/lib/harness.sh"
NP=10
[ "${SW_QUICK:-0}" = 1 ] && NP=3

"$BIN" config show > "$T/preset.yaml" 2> "$T/err" || bad "config show: $(cat "$T/err")"
sed -e 's/^  enabled: false$/  enabled: true/' "$T/preset.yaml" > "$T/on.yaml"
check 'grep -q "^  enabled: true$" "$T/on.yaml"' "the preset with its seasons on"
for c in -6 15; do
  "$BIN" -q simulate -c "$T/on.yaml" -o "$T/rec$c" --period 2026-01 --passages $NP --seed 31 --temperature $c \
    --truth > /dev/null 2> "$T/err" || bad "simulate at $c degC: $(cat "$T/err")"
  "$BIN" -q ingest -c "$T/on.yaml" -a "$T/a$c.db" "$T/rec$c" > /dev/null 2> "$T/err" ||
    bad "ingest at $c degC: $(cat "$T/err")"
done

python3 - "$T" "$NP" > "$T/verdict" << 'PY'
import glob, sqlite3, sys
from records import header
T, NP = sys.argv[1], int(sys.argv[2])
fails = []
for c, frozen in (("-6", True), ("15", False)):
    db = sqlite3.connect(f"{T}/a{c}.db")
    errs = []
    for p in sorted(glob.glob(f"{T}/rec{c}/*.truth.csv")):
        h = header(p)
        restraint = float(h["end_restraint"])
        if frozen != (restraint > 0.3):
            fails.append(f"{c} degC {h['passage']}: the truth's end restraint {restraint}")
        row = db.execute("SELECT id, train, declared_train, method, speed_mps, train_mass_kg FROM passages "
                         "WHERE passage = ? AND span = 2", (h["passage"],)).fetchone()
        if row is None:
            fails.append(f"{c} degC {h['passage']}: not in the archive")
            continue
        pid, train, declared, method, v, mass = row
        truth_v = float(h["speed_mps"])
        truth_m = sum(float(x) for x in h["axle_loads_kN"].split(",")) * 1e3 / 9.80665
        e = (mass / truth_m - 1) if mass else float("nan")
        errs.append(e)
        sums = db.execute("SELECT count(*) FROM influence_sums WHERE passage_id = ?", (pid,)).fetchone()[0]
        print(f"{c:>3} degC {h['passage']}: {train} ({declared}) by {method}, v {v:.2f} (truth {truth_v:.2f}), "
              f"mass error {100 * e:+.2f} %, influence sums {sums}")
        if train != declared or method != "signature":
            fails.append(f"{c} degC {h['passage']}: {train} by {method}, declared {declared}")
        if abs(v / truth_v - 1) > 0.005:
            fails.append(f"{c} degC {h['passage']}: speed {v:.2f}, truth {truth_v:.2f}")
        if frozen and not abs(e) <= 0.04:
            fails.append(f"{c} degC {h['passage']}: train mass error {100 * e:+.2f} %")
        if sums != (0 if frozen else 1):
            fails.append(f"{c} degC {h['passage']}: {sums} influence-line sums stored")
    if len(errs) != NP:
        fails.append(f"{c} degC: {len(errs)} passages of {NP}")
    elif frozen and not abs(sum(errs) / len(errs)) <= 0.015:
        fails.append(f"{c} degC: mean train mass error {100 * sum(errs) / len(errs):+.2f} %")
for f in fails:
    print("FAIL", f)
PY
cat "$T/verdict" >&2
check '[ -s "$T/verdict" ] && ! grep -q "^FAIL" "$T/verdict"' \
  "known trains recognised, timed and weighed on a frozen girder ($(grep -c '^FAIL' "$T/verdict") failures)"
finish
