#!/bin/sh
# strainwatch simulate with seasons (issue 17): the preset's climate switched on, a
# January and a July month: the records' girder temperatures plausible and apart,
# the truth's temperatures and modulus, a temperature sensor's channel, --temperature
# pinning the girder (also with the environment off), --environment none giving the
# records of a world without seasons byte for byte, and bad arguments.
BIN=$1
. "$(dirname "$0")/lib/harness.sh"

# the preset with its environment on and a temperature sensor at mid-span of span 2
"$BIN" config show > "$T/preset.yaml" 2> "$T/err" || bad "config show: $(cat "$T/err")"
sed -e 's/^  enabled: false$/  enabled: true/' \
  -e 's/^sensors:.*$/&\n  - {id: T01, span: 2, x_m: 15.75, kind: temperature}/' "$T/preset.yaml" > "$T/on.yaml"
check 'grep -q "^  enabled: true$" "$T/on.yaml" && grep -q "id: T01" "$T/on.yaml"' "the test's configuration"

sim() { # OUT ARGS...: simulate 6 passages of the seasons' configuration into $T/OUT
  out=$1
  shift
  "$BIN" -q simulate -o "$T/$out" --passages 6 --seed 5 --truth "$@" > /dev/null 2> "$T/err" ||
    bad "simulate $out $*: $(cat "$T/err")"
}
sim jan -c "$T/on.yaml" --period 2026-01 --jobs 2
sim jul -c "$T/on.yaml" --period 2026-07

# summary of a folder's span-2 records and truth files, by python: one line a record
# "header_c mean_T01 girder_c air_c E_factor end_restraint"
summary() {
  python3 - "$T/$1" << 'PY'
import glob, sys
d = sys.argv[1]
for rec in sorted(glob.glob(d + "/*_span2_*.csv")):
    head, cols, vals = {}, None, []
    for line in open(rec):
        if line.startswith("# "):
            k, _, v = line[2:].partition(": ")
            head[k] = v.strip()
        elif cols is None:
            cols = line.strip().split(",")
        else:
            vals.append(line.split(","))
    t = "nan"
    if "T01" in cols:
        i = cols.index("T01")
        t = "%.4f" % (sum(float(v[i]) for v in vals) / len(vals))
    pid = rec.rsplit("_span2_", 1)[1][:-4]
    truth = {}
    for line in open(glob.glob(d + "/*_" + pid + ".truth.csv")[0]):
        if not line.startswith("# "):
            break
        k, _, v = line[2:].partition(": ")
        truth[k] = v.strip()
    print(head.get("temperature_c", "nan"), t, *(truth.get(k, "nan") for k in ("girder_c", "air_c", "E_factor", "end_restraint")))
PY
}
# the same bytes on one thread as on two: a worker's simulator moved from model to
# model gives what a new one would
sim jan1 -c "$T/on.yaml" --period 2026-01 --jobs 1
same=1
for f in "$T"/jan/*.csv; do cmp -s "$f" "$T/jan1/$(basename "$f")" || same=0; done
check '[ "$same" -eq 1 ] && [ "$(ls "$T"/jan1 | wc -l)" -eq 12 ]' "seasons: the same records on 1 thread as on 2"

summary jan > "$T/jan.txt"
summary jul > "$T/jul.txt"
check '[ "$(wc -l < "$T/jan.txt")" -eq 6 ] && [ "$(wc -l < "$T/jul.txt")" -eq 6 ]' "6 records a month"
# the preset's climate (README): January girder about -7 to +8 degC, July about 20 to
# 36 degC; the header within 5 sd (0.3 degC) of the true girder, the channel's mean over
# 16000 samples (sd 0.1) within 0.01 of it; E_factor = 1 - 0.002 (girder - 15); the
# restraint 0.31 clamp(-girder / 3, 0, 1)
check_month() { # FILE LO HI
  awk -v lo="$2" -v hi="$3" '
    { h = $1; t = $2; g = $3; a = $4; E = $5; k = $6
      if (h == "nan" || t == "nan" || g == "nan" || a == "nan") { print "missing value: " $0; bad = 1 }
      if (g < lo || g > hi) { print "girder " g " outside " lo " to " hi; bad = 1 }
      if (h - g > 1.5 || g - h > 1.5) { print "header " h " far from the girder " g; bad = 1 }
      if (t - g > 0.01 || g - t > 0.01) { print "channel mean " t " far from the girder " g; bad = 1 }
      e = 1 - 0.002 * (g - 15); if (E - e > 1e-5 || e - E > 1e-5) { print "E_factor " E ", expected " e; bad = 1 }
      r = -g / 3; if (r < 0) r = 0; if (r > 1) r = 1; r *= 0.31
      if (k - r > 1e-5 || r - k > 1e-5) { print "end_restraint " k ", expected " r; bad = 1 }
      s += g; n++ }
    END { if (n) printf "%.2f\n", s / n; exit bad }' "$1"
}
jan_mean=$(check_month "$T/jan.txt" -7 8) && ok || bad "January: $jan_mean"
jul_mean=$(check_month "$T/jul.txt" 20 36) && ok || bad "July: $jul_mean"
check 'awk -v a="$jan_mean" -v b="$jul_mean" "BEGIN { exit !(b - a > 15) }"' \
  "July warmer than January by more than 15 degC (January $jan_mean, July $jul_mean)"

# --temperature pins the girder: -5 degC is full freeze (0.31) and E 1.04; also with
# the environment off (the preset as it is); the clean mid-span strain under the same
# trains larger at 35 degC (E 0.96, no restraint) than frozen
sim cold --temperature -5
sim warm --temperature 35
summary cold > "$T/cold.txt"
check 'awk "{ if (\$3 != \"-5.0000\" || \$5 != \"1.040000\" || \$6 != \"0.310000\" || \$1 < -6.5 || \$1 > -3.5) exit 1 }" "$T/cold.txt"' \
  "--temperature -5 with the environment off: the girder, E_factor and restraint of -5 degC ($(head -1 "$T/cold.txt"))"
peak() { # the largest clean strain at S16 over a folder's truth files
  python3 - "$T/$1" << 'PY'
import glob, sys
best = 0.0
for f in glob.glob(sys.argv[1] + "/*.truth.csv"):
    cols = None
    for line in open(f):
        if line.startswith("#"):
            continue
        if cols is None:
            cols = line.strip().split(","); i = cols.index("S16"); continue
        best = max(best, float(line.split(",")[i]))
print(best)
PY
}
check 'awk -v w="$(peak warm)" -v c="$(peak cold)" "BEGIN { exit !(w > 1.05 * c) }"' \
  "the girder's strain moves with its temperature ($(peak warm) at 35 degC, $(peak cold) ue frozen)"

# --environment none: the records of the preset without seasons, byte for byte (the
# temperature sensor is no strain gauge: the model is the same)
sim none -c "$T/on.yaml" --period 2026-01 --environment none
sim plain --period 2026-01
check '! grep -q "temperature_c\|T01" "$T"/none/*.csv' "--environment none: no temperatures in the records"
check '! grep -q "^# girder_c" "$T"/none/*.truth.csv' "--environment none: no temperatures in the truth"
same=1
for f in "$T"/plain/*.csv; do cmp -s "$f" "$T/none/$(basename "$f")" || same=0; done
check '[ "$same" -eq 1 ]' "--environment none: byte for byte the records of the preset"
# --temperature also applies with --environment none
sim pinned -c "$T/on.yaml" --period 2026-01 --environment none --temperature 20
check 'grep -q "^# temperature_c: " "$(ls "$T"/pinned/*_span2_*.csv | head -1)"' "--temperature with --environment none"

# bad arguments: usage errors, nothing written
for args in "--temperature abc" "--temperature 150" "--temperature -90" "--environment summer"; do
  rm -rf "$T/bad"
  # shellcheck disable=SC2086
  "$BIN" simulate -o "$T/bad" --passages 1 $args > /dev/null 2> "$T/stderr"
  rc=$?
  check '[ "$rc" -eq 64 ] && [ -s "$T/stderr" ] && [ ! -e "$T/bad" ]' "simulate $args: exit $rc, expected 64 with a reason"
done
finish
