#!/bin/sh
# simulate --sensor-fault: a gauge's gain, offset (constant and walking), noise and a
# dead channel in the records, the other channels the same bytes as without faults,
# from=PERIOD, the truth files' header lines, ingest's screening of a dead gauge, and
# every bad SPEC's message and exit code. Two passages (SW_QUICK=1 the same: small).
BIN=$1
. "$(dirname "$0")/lib/harness.sh"

# the same two passages (seed 3: on 2026-11-07 and 2026-11-21) without and with faults
sim() { # OUT ARGS...
  out=$1
  shift
  "$BIN" -q simulate -o "$T/$out" --period 2026-11 --passages 2 --seed 3 --truth "$@" > /dev/null 2> "$T/err" ||
    bad "simulate $*: $(cat "$T/err")"
}
sim clean
sim faulty --sensor-fault S16:gain=1.25 --sensor-fault S10:offset=40 --sensor-fault S20:noise=3 \
  --sensor-fault S05:dead --sensor-fault S25:drift=50,from=2026-10
sim plain --offset 0 --drift 0 --sensor-fault S16:gain=1.25
check '[ "$(ls "$T"/faulty/*span2*.csv | wc -l)" -eq 2 ]' "two records written with faults"

# each record against the record without faults and the truth's clean strain, in
# Python: prints "ok" or "bad WHAT" per property
python3 - "$T" > "$T/results" << 'PY'
import glob, math, os, sys, calendar
T = sys.argv[1]
def out(ok, what): print("ok" if ok else "bad " + what)
def table(path):
    head, rows = {}, []
    for line in open(path):
        if line.startswith("#"):
            k, _, v = line[2:].rstrip("\n").partition(": ")
            head.setdefault(k, []).append(v)
        elif line.startswith("time_s"):
            cols = line.rstrip("\n").split(",")
        else:
            rows.append(line.rstrip("\n").split(","))
    return head, cols, rows
def column(cols, rows, name): # as text, and as numbers
    i = cols.index(name)
    return [r[i] for r in rows], [float(r[i]) for r in rows]
def sd(x):
    m = sum(x) / len(x)
    return math.sqrt(sum((v - m) ** 2 for v in x) / (len(x) - 1))
MONTH_S = 365.2425 / 12 * 86400
OCT1 = calendar.timegm((2026, 10, 1, 0, 0, 0))
FAULTY = {"S16", "S10", "S20", "S05", "S25"}
for path in sorted(glob.glob(T + "/clean/*span2*.csv")):
    name = os.path.basename(path)
    pid = name.split("_span2_")[1][:-4]
    _, ca, ra = table(path)
    hb, cb, rb = table(T + "/faulty/" + name)
    ht, ct, rt = table(glob.glob(T + "/faulty/*_" + pid + ".truth.csv")[0])
    out(ca == cb and len(ra) == len(rb), name + ": the same columns and samples")
    # every healthy channel: the same text, sample for sample
    same = all(column(ca, ra, c)[0] == column(cb, rb, c)[0] for c in ca[1:] if c not in FAULTY)
    out(same, name + ": the gauges without faults are the same bytes as without --sensor-fault")
    clean = {c: column(ct, rt, c)[1] for c in ("S16", "S10", "S20", "S25")}
    a = {c: column(ca, ra, c)[1] for c in ca[1:]}
    b = {c: column(cb, rb, c)[1] for c in cb[1:]}
    n = len(ra)
    # gain 1.25: the record with the fault less the record without is 0.25 x the clean
    # strain exactly, to the written digits (records 0.001 ue, truth 0.0001 ue)
    err = max(abs((b["S16"][k] - a["S16"][k]) - 0.25 * clean["S16"][k]) for k in range(n))
    out(err < 0.0012, "%s: S16 faulty - healthy = 0.25 x clean strain (worst %.4f ue)" % (name, err))
    # and, without the zero offset and the drift, the recorded strain over the clean
    # strain (the least-squares slope through 0, where the train loads the gauge) is
    # 1.25 within the noise: its standard error 0.5 ue / sqrt(sum clean^2), 5 of them
    _, cp, rp = table(T + "/plain/" + name)
    y = column(cp, rp, "S16")[1]
    ks = [k for k in range(n) if abs(clean["S16"][k]) > 1]
    sxx = sum(clean["S16"][k] ** 2 for k in ks)
    g = sum(clean["S16"][k] * y[k] for k in ks) / sxx
    se = 0.5 / math.sqrt(sxx)
    out(len(ks) > 400 and abs(g - 1.25) < 5 * se,
        "%s: S16 recorded over clean strain %.4f, expected 1.25 +- %.4f (5 s.e.)" % (name, g, 5 * se))
    # offset 40 ue: added to every sample
    err = max(abs(b["S10"][k] - a["S10"][k] - 40) for k in range(n))
    out(err < 0.0011, "%s: S10 offset=40: every sample 40 ue higher (worst %.4f)" % (name, err))
    # drift 50 ue a month from 2026-10's start: the offset of the passage's start
    start = calendar.timegm(tuple(int(x) for x in
                                  (ht["start_utc"][0][0:4], ht["start_utc"][0][5:7], ht["start_utc"][0][8:10],
                                   ht["start_utc"][0][11:13], ht["start_utc"][0][14:16], ht["start_utc"][0][17:19])))
    walk = 50 * (start - OCT1) / MONTH_S
    err = max(abs(b["S25"][k] - a["S25"][k] - walk) for k in range(n))
    out(55 < walk < 85 and err < 0.0011,
        "%s: S25 drift=50 from 2026-10: %.3f ue after %.2f months (worst %.4f)" % (name, walk, walk / 50, err))
    # noise x3: the sd of the sample-to-sample differences in the quiet part before the
    # train is on the bridge (the strain there is the drift's, far slower) scales by 3
    quiet = int((float(ht["t_enter_s"][0]) - 1.0) * float(ht["sample_rate_hz"][0]))
    da = [a["S20"][k + 1] - a["S20"][k] for k in range(quiet)]
    db = [b["S20"][k + 1] - b["S20"][k] for k in range(quiet)]
    r = sd(db) / sd(da)
    # the ratio of two sds of ~quiet samples: relative error about 1/sqrt(quiet); 5 sigma
    out(quiet > 1000 and abs(r - 3) < 3 * 5 / math.sqrt(quiet),
        "%s: S20 noise=3: the quiet part's sd x%.3f over %d samples" % (name, r, quiet))
    # dead: one value throughout
    out(len(set(column(cb, rb, "S05")[0])) == 1, name + ": S05 dead reads one value")
    # the truth: a line per fault, what it does at this passage
    lines = sorted(ht.get("sensor_fault", []))
    want = sorted(["S16 gain=1.25 offset_ue=0.0000 noise_factor=1 dead=no spec=S16:gain=1.25",
                   "S10 gain=1 offset_ue=40.0000 noise_factor=1 dead=no spec=S10:offset=40",
                   "S20 gain=1 offset_ue=0.0000 noise_factor=3 dead=no spec=S20:noise=3",
                   "S05 gain=1 offset_ue=0.0000 noise_factor=1 dead=yes spec=S05:dead",
                   "S25 gain=1 offset_ue=%.4f noise_factor=1 dead=no spec=S25:drift=50,from=2026-10" % walk])
    out(lines == want, "%s: the truth's sensor_fault lines: %s" % (name, lines))
    # the truth's clean strain is the true strain: the same as without faults
    _, ct0, rt0 = table(glob.glob(T + "/clean/*_" + pid + ".truth.csv")[0])
    out(rt0 == rt, name + ": the truth's clean strain does not change with the faults")
PY
check '[ -s "$T/results" ]' "the comparison ran"
while read -r line; do
  case $line in
  ok) ok ;;
  *) bad "$line" ;;
  esac
done < "$T/results"

# ingest: the dead gauge screened out as flat, the passages still ingested
"$BIN" -q ingest -a "$T/a.db" "$T/faulty" > "$T/ingest.out" 2> "$T/err" || bad "ingest: $(cat "$T/err")"
check 'grep -q "ingested=2 .*rejected=0" "$T/ingest.out"' "both passages ingested ($(cat "$T/ingest.out"))"
"$BIN" passages -a "$T/a.db" --json > "$T/p.json" 2> "$T/err" || bad "passages: $(cat "$T/err")"
check 'python3 -c "
import json, sys
d = json.load(open(sys.argv[1]))
sys.exit(not (len(d) == 2 and all([s[\"id\"] for s in p[\"faulty_sensors\"]] == [\"S05\"] and
                                  p[\"faulty_sensors\"][0][\"fault\"].startswith(\"flat\") for p in d)))
" "$T/p.json"' "ingest marks S05 (dead) faulty as flat in both passages, no other gauge"

# from=PERIOD: a fault from a later period leaves this one as it was; one from the
# day of the second passage applies to it alone
sim later --sensor-fault S16:gain=1.25,from=2026-12
for f in "$T"/clean/*.csv; do
  check 'cmp -s "$f" "$T/later/$(basename "$f")"' "from=2026-12: $(basename "$f") as without the fault"
done
sim day --sensor-fault S16:gain=1.25,from=2026-11-21
first=$(ls "$T"/clean/*span2*.csv | head -1)
second=$(ls "$T"/clean/*span2*.csv | tail -1)
check 'grep -q "^# start_utc: 2026-11-07T" "$first" && grep -q "^# start_utc: 2026-11-21T" "$second"' \
  "seed 3's passages on 2026-11-07 and 2026-11-21 (the test's premise)"
check 'cmp -s "$first" "$T/day/$(basename "$first")"' "from=2026-11-21: the passage of 2026-11-07 without the fault"
check '! cmp -s "$second" "$T/day/$(basename "$second")"' "from=2026-11-21: the passage of 2026-11-21 with it"
check '[ "$(cat "$T"/day/*20261107T*.truth.csv | grep -c "^# sensor_fault: ")" -eq 0 ]' \
  "from=2026-11-21: the truth of 2026-11-07 names no fault"
check '[ "$(cat "$T"/day/*20261121T*.truth.csv | grep -c "^# sensor_fault: S16 gain=1.25 ")" -eq 1 ]' \
  "from=2026-11-21: the truth of 2026-11-21 names it"

# a temperature sensor has no strain to scale
"$BIN" config show > "$T/preset.yaml" 2> "$T/err" || bad "config show: $(cat "$T/err")"
sed -e 's/^sensors:.*$/&\n  - {id: T01, span: 2, x_m: 15.75, kind: temperature}/' "$T/preset.yaml" > "$T/t.yaml"

# bad SPECs: exit code 64, the message naming what is wrong, nothing written
expect() { # MESSAGE SPEC [ARGS...]
  msg=$1
  spec=$2
  shift 2
  rm -rf "$T/bad"
  "$BIN" simulate -o "$T/bad" --passages 1 --sensor-fault "$spec" "$@" > /dev/null 2> "$T/stderr"
  rc=$?
  [ "$rc" -eq 64 ] && ok || bad "--sensor-fault $spec: exit $rc, expected 64 ($(cat "$T/stderr"))"
  grep -qF -- "--sensor-fault $spec: $msg" "$T/stderr" && ok || bad "--sensor-fault $spec: message '$(cat "$T/stderr")', expected '$msg'"
  [ ! -e "$T/bad" ] || [ -z "$(ls -A "$T/bad")" ] && ok || bad "--sensor-fault $spec: left files behind"
}
expect "unknown sensor 'S99', expected a strain gauge of yang-zhuang (S01 ... S32)" S99:gain=2
expect "T01 is not a strain gauge" T01:gain=2 -c "$T/t.yaml"
expect "unknown key 'gian', expected gain, offset, drift, noise, dead or from" S16:gian=2
expect "gain=abc: expected a number" S16:gain=abc
expect "offset=1e9: expected a number" S16:offset=1e9
expect "drift=nan: expected a number" S16:drift=nan
expect "gain=0: expected a factor above 0" S16:gain=0
expect "gain=-1.25: expected a factor above 0" S16:gain=-1.25
expect "noise=-1: expected a factor >= 0" S16:noise=-1
expect "expected SENSOR:KEY=VALUE[,KEY=VALUE...] or SENSOR:dead" S16
expect "expected SENSOR:KEY=VALUE[,KEY=VALUE...] or SENSOR:dead" :gain=2
expect "gain given twice" S16:gain=1.2,gain=1.3
expect "a dead gauge reads a constant: dead takes only from=" S16:dead,noise=2
expect "dead takes no value" S16:dead=1
expect "gain needs a value" S16:gain=
expect "an empty item between commas" S16:gain=2,,noise=1
expect "no fault given" S16:from=2026-11
expect "period '2026-13'" S16:gain=2,from=2026-13
finish
