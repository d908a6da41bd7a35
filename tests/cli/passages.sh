#!/bin/sh
# strainwatch passages: the archived passages of a period as a table and as JSON. A
# few passages of the preset simulated with their truth files and ingested; the list
# names every passage with the train and axle count of its record's header and truth
# file, its weighed train mass within 2 % of the truth's axle loads (their sum / g),
# the vehicles' masses adding up to the train's; --period and --span filter; a period
# without passages is an empty list with a note (exit 0); the errors exit with the
# documented codes.
BIN=$1
. "$(dirname "$0")/lib/harness.sh"

"$BIN" -q simulate -o "$T/rec" --period 2026-11 --passages 4 --seed 5 --truth > /dev/null 2>&1 || bad "simulate"
"$BIN" -q simulate -o "$T/rec2" --period 2026-12 --passages 1 --seed 6 > /dev/null 2>&1 || bad "simulate 2026-12"
"$BIN" -q ingest -a "$T/a.db" "$T/rec" "$T/rec2" > /dev/null 2>&1 || bad "ingest"

"$BIN" passages -a "$T/a.db" --period 2026-11 > "$T/table" 2> "$T/err"
check '[ $? -eq 0 ] && [ ! -s "$T/err" ]' "text: exit 0, nothing on stderr ($(cat "$T/err"))"
"$BIN" passages -a "$T/a.db" --period 2026-11 --json > "$T/list.json" 2> "$T/err"
check '[ $? -eq 0 ]' "--json: exit 0 ($(cat "$T/err"))"
"$BIN" passages -a "$T/a.db" > "$T/all" 2> /dev/null
check '[ $? -eq 0 ]' "every period: exit 0"
"$BIN" passages -a "$T/a.db" --json --span 2 > "$T/all.json" 2> /dev/null
check '[ $? -eq 0 ]' "every period, --span 2, --json: exit 0"

# the table and the JSON against the records and the truth files; one line a check
python3 - "$T" > "$T/results" << 'PY'
import glob, json, math, os, re, sys
from records import header
T = sys.argv[1]
G = 9.80665
def out(ok, what): print("ok" if ok else "bad " + what)
records = {}
for p in sorted(glob.glob(T + "/rec/*_span*.csv")):
    h = header(p)
    records[h["passage"]] = h
truths = {}
for p in sorted(glob.glob(T + "/rec/*.truth.csv")):
    h = header(p)
    truths[h["passage"]] = h
out(len(records) == 4 and set(truths) == set(records), "4 records with truth files: %d, %d" % (len(records), len(truths)))

try:
    lst = json.load(open(T + "/list.json"))
    out(isinstance(lst, list), "--json is an array")
except ValueError as e:
    lst = []
    out(False, "--json is not valid JSON: %s" % e)
# numbers with a decimal point, no NaN
raw = open(T + "/list.json").read()
out("NaN" not in raw and "Infinity" not in raw, "--json: NaN and infinities are null")
out(re.search(r'"(speed_mps|train_mass_kg|position_m|load_kN|mass_t)": -?\d+[,\n]', raw) is None,
    "--json: the real numbers have a decimal point")
by_id = {o["passage"]: o for o in lst}
out(sorted(by_id) == sorted(records), "--json: the passages of the records: %s" % sorted(by_id))
out([o["passage"] for o in lst] == sorted(records), "--json: ordered by start time")
worst = 0.0
for pid, o in by_id.items():
    r, t = records.get(pid, {}), truths.get(pid, {})
    axles_truth = t.get("axles_behind_first_m", "").split(",")
    loads = [float(x) for x in t.get("axle_loads_kN", "").split(",") if x]
    out(o["train"] == r.get("train") == t.get("train"), "%s: train %s, record %s, truth %s" % (pid, o["train"], r.get("train"), t.get("train")))
    out(o["declared_train"] == r.get("train"), "%s: declared train %s" % (pid, o["declared_train"]))
    out(o["n_axles"] == len(axles_truth) == len(o["axles"]) == len(loads), "%s: %d axles, truth %d" % (pid, o["n_axles"], len(axles_truth)))
    out(o["direction"] == t.get("direction"), "%s: direction %s, truth %s" % (pid, o["direction"], t.get("direction")))
    out(o["span"] == int(r.get("span", 0)) and o["period"] == "2026-11", "%s: span and period" % pid)
    m_truth = sum(loads) * 1000.0 / G
    m = o["train_mass_kg"]
    if m is None:
        out(False, "%s: not weighed" % pid)
        continue
    rel = abs(m - m_truth) / m_truth
    worst = max(worst, rel)
    out(rel < 0.02, "%s: train mass %.1f t, truth %.1f t (%.2f %%)" % (pid, m / 1000, m_truth / 1000, 100 * rel))
    out(o["train_mass_u_kg"] is not None and o["train_mass_u_kg"] > 0, "%s: the mass's uncertainty" % pid)
    vm = [v["mass_t"] for v in o["vehicles"]]
    out(len(vm) == o["n_vehicles"] > 0 and None not in vm and abs(sum(vm) - m / 1000) < 1e-6 * m,
        "%s: the vehicles' masses add up to the train's" % pid)
    out(all(set(v) == {"index", "axles", "mass_t", "mass_u_t"} and v["mass_u_t"] > 0 for v in o["vehicles"]),
        "%s: vehicle keys, a positive mass uncertainty" % pid)
    out(all(set(a) == {"position_m", "spacing_u_m", "bogie", "vehicle", "load_kN", "load_u_kN"} for a in o["axles"]), "%s: axle keys" % pid)
    # a library train's spacings are its own: no uncertainty
    out(o["train"] == "unknown" or all(a["spacing_u_m"] is None for a in o["axles"]), "%s: spacing_u_m null" % pid)
    pos = [float(x) for x in axles_truth]
    out(all(abs(a["position_m"] - p) < 0.5 for a, p in zip(o["axles"], pos)), "%s: axle positions" % pid)
print("worst %.3f" % (100 * worst))

# the table: header, one line a passage with its id, train and axles, the summary
lines = open(T + "/table").read().splitlines()
out(len(lines) == 6, "table: header, 4 passages, summary: %d lines" % len(lines))
if len(lines) == 6:
    out(lines[0].startswith("start (UTC)") and "passage" in lines[0] and "flags" in lines[0], "table header: " + lines[0])
    col = lines[0].index("passage")
    for line, pid in zip(lines[1:5], sorted(records)):
        out(line[col:].startswith(pid), "table: passage %s in its column: %s" % (pid, line))
        o = by_id.get(pid, {})
        out((" %s " % o.get("train")) in line and (" %d " % o.get("n_axles", -1)) in line, "table: %s train and axles" % pid)
        out(("%.1f ±" % (o.get("train_mass_kg", 0) / 1000)) in line, "table: %s mass in t" % pid)
    trains = {}
    for o in lst: trains[o["train"]] = trains.get(o["train"], 0) + 1
    want = "4 passages; trains: " + ", ".join("%s %d" % (k, trains[k]) for k in sorted(trains))
    out(lines[5].startswith(want + "; mean train mass: "), "summary: %s, want %s" % (lines[5], want))
# every period: the December passage too
alll = open(T + "/all").read().splitlines()
out(len(alll) == 7 and alll[-1].startswith("5 passages"), "every period: 5 passages: %s" % alll[-1:])
try:
    a2 = json.load(open(T + "/all.json"))
    out(len(a2) == 5 and a2[-1]["period"] == "2026-12", "every period, --json: 5 passages, the last of 2026-12")
except ValueError as e:
    out(False, "every period --json: %s" % e)
PY
check '[ -s "$T/results" ]' "the comparison printed nothing"
while IFS= read -r r; do
  case $r in
    ok) ok ;;
    worst*) echo "weighed train mass: worst deviation from the truth ${r#worst } %" ;;
    *) bad "${r#bad }" ;;
  esac
done < "$T/results"

# filters: another span, a period without passages: an empty list with a note, exit 0
"$BIN" passages -a "$T/a.db" --span 1 > "$T/s1" 2> "$T/err"
check '[ $? -eq 0 ] && [ "$(tail -n 1 "$T/s1")" = "0 passages" ] && grep -q "no passages of span 1" "$T/err"' \
  "--span 1: none, a note ($(cat "$T/err"))"
"$BIN" passages -a "$T/a.db" --period 2026-10 > "$T/empty" 2> "$T/err"
check '[ $? -eq 0 ] && [ "$(wc -l < "$T/empty")" -eq 2 ] && [ "$(tail -n 1 "$T/empty")" = "0 passages" ]' \
  "an unknown period: the header and '0 passages' ($(cat "$T/empty"))"
check 'grep -q "no passages in period 2026-10 (archived: 2026-11 (span 2, 4), 2026-12 (span 2, 1))" "$T/err"' \
  "an unknown period: the note names the archive's periods ($(cat "$T/err"))"
"$BIN" -q passages -a "$T/a.db" --period 2026-10 --json > "$T/empty.json" 2> "$T/err"
check '[ $? -eq 0 ] && [ "$(tr -d " \n" < "$T/empty.json")" = "[]" ] && [ ! -s "$T/err" ]' \
  "an unknown period, --json, -q: [] and no note"

# the flags and the brackets: the December passage's row set as the extraction stores
# a passage whose declared train is another, a gauge left out, not weighed
sqlite3 "$T/a.db" "update passages set declared_train = 'HSLM-A1', train_disagrees = 1, free_weak = 0,
  weigh_bogies_joined = 0, train_mass_kg = NULL, train_mass_u_kg = NULL where period = '2026-12';
  update sensor_features set faulty = 1, fault = 'clipped at 1999.9 ue' where sensor = 'S16'
  and passage_id = (select id from passages where period = '2026-12');" || bad "sqlite3 update"
TRAIN3=$(sqlite3 "$T/a.db" "select train from passages where period = '2026-12'")
"$BIN" passages -a "$T/a.db" --period 2026-12 > "$T/flags" 2> "$T/err"
check '[ $? -eq 0 ] && sed -n 2p "$T/flags" | grep -q " $TRAIN3 \[HSLM-A1\] .* — *train-disagrees,faulty:S16$"' \
  "the declared train in brackets, no mass, the flags ($(sed -n 2p "$T/flags"))"
check 'tail -n 1 "$T/flags" | grep -q "^1 passage; trains: $TRAIN3 1; mean train mass: $TRAIN3 —$"' \
  "the summary of a passage not weighed ($(tail -n 1 "$T/flags"))"
"$BIN" passages -a "$T/a.db" --period 2026-12 --json > "$T/flags.json" 2> "$T/err"
check 'python3 -c "
import json, sys
o = json.load(open(sys.argv[1]))[0]
assert o[\"train_mass_kg\"] is None and o[\"train_mass_u_kg\"] is None and o[\"train_disagrees\"] is True
assert o[\"declared_train\"] == \"HSLM-A1\" and o[\"flags\"] == [\"train-disagrees\", \"faulty:S16\"]
assert o[\"faulty_sensors\"] == [{\"id\": \"S16\", \"fault\": \"clipped at 1999.9 ue\"}]
" "$T/flags.json"' "--json: the flags, the faulty sensor, the mass null"

# errors
"$BIN" passages -a "$T/none.db" > /dev/null 2> "$T/err"
check '[ $? -eq 66 ] && grep -q "no such archive" "$T/err" && [ ! -e "$T/none.db" ]' "no archive: 66, none created ($(cat "$T/err"))"
"$BIN" passages -a "$T/a.db" --period 2026-13 > /dev/null 2> "$T/err"
check '[ $? -eq 64 ] && grep -q "2026-13" "$T/err"' "a malformed period: 64 ($(cat "$T/err"))"
"$BIN" passages --period 2026-11 > /dev/null 2> "$T/err"
check '[ $? -eq 64 ] && grep -q -- "-a ARCHIVE is required" "$T/err"' "-a required: 64"
"$BIN" passages -a "$T/a.db" --span 0 > /dev/null 2> "$T/err"
check '[ $? -eq 64 ]' "--span 0: 64"
"$BIN" passages -a "$T/a.db" extra > /dev/null 2> "$T/err"
check '[ $? -eq 64 ] && grep -q "unexpected argument" "$T/err"' "an extra argument: 64"
"$BIN" passages --help > "$T/help" 2>&1
check '[ $? -eq 0 ] && grep -q "^usage: strainwatch passages" "$T/help"' "--help: 0"
finish
