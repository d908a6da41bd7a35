# Shared by the shell tests under tests/cli (sourced, not run): a scratch folder $T
# removed on exit, pass/fail counting, and the summary line with the exit status.
# Every test is run as `sh TEST BIN DATADIR` (tests/CMakeLists.txt); a sourced file
# sees the caller's arguments.
if [ -z "${1:-}" ] || [ -z "${2:-}" ]; then
  echo "usage: sh $0 BIN DATADIR" >&2
  exit 2
fi
# the program's messages in English whatever the caller's locale (they follow
# LANGUAGE and LC_MESSAGES, issue 23; LANGUAGE wins over LC_ALL): the tests read them.
# A test of the translated messages sets LANGUAGE itself.
LANGUAGE=en
export LANGUAGE
# the tests' Python finds lib/records.py (the records' and truth files' headers)
PYTHONPATH="$(cd "$(dirname "$0")" && pwd)/lib${PYTHONPATH:+:$PYTHONPATH}"
export PYTHONPATH
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
pass=0
fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*" >&2; }
# check 'SHELL CONDITION' 'what it shows': counts a pass, or names the failure
check() { if eval "$1"; then ok; else bad "$2"; fi; }
finish() {
  echo "$pass passed, $fail failed"
  [ "$fail" -eq 0 ]
}
# flat_record SRC_DIR DEST_DIR: DEST_DIR/flat.csv, a copy of SRC_DIR's first record
# (its header, a passage id of its own) with every channel flat at 0: a record that
# reads but that ingest rejects with its span and period
flat_record() {
  python3 - "$1" "$2" << 'PY'
import glob, os, sys
src = sorted(glob.glob(sys.argv[1] + "/*.csv"))[0]
os.makedirs(sys.argv[2], exist_ok=True)
with open(src) as f, open(sys.argv[2] + "/flat.csv", "w") as o:
    for line in f:
        if line.startswith("# passage:"):
            line = line.rstrip("\n") + "-flat\n"
        elif not line.startswith("#") and not line.startswith("time_s"):
            cells = line.rstrip("\n").split(",")
            line = ",".join([cells[0]] + ["0.0"] * (len(cells) - 1)) + "\n"
        o.write(line)
PY
}
# make_line DIR BRIDGES SPANS: a railway line DIR/line.yaml of BRIDGES bridges
# (viaduct-1 ...) of SPANS 24.6 m spans each, five sensors a span, a four-car EMU,
# baseline period 2026-10 and a small calibration grid; every bridge but the last
# has its own inbox folder (viaduct-K), the last reads the inbox itself
make_line() {
  python3 - "$1" "$2" "$3" << 'PY'
import os, sys
d, nb, ns = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
os.makedirs(d, exist_ok=True)
line = ["line:", "  name: test-line", "  bridges:"]
for b in range(1, nb + 1):
    name = "viaduct-%d" % b
    spans = "".join("    - {length_m: 24.6, span_m: 23.5, bearings: {start: %s, end: %s}}\n"
                    % (("fixed", "sliding") if s % 2 else ("sliding", "fixed")) for s in range(ns))
    sensors = "".join("  - {id: S%d%d, span: %d, x_m: %s}\n" % (s, i + 1, s, x)
                      for s in range(1, ns + 1) for i, x in enumerate([4.0, 8.0, 11.75, 15.5, 19.5]))
    cfg = """bridge:
  name: %s
  section:
    plates:
      - {name: deck, role: top, width_m: 11.0, thickness_m: 0.30, z_m: 2.25, E_Pa: 3.45e10}
      - {name: webs, role: web, width_m: 1.0, thickness_m: 1.85, z_m: 1.175, E_Pa: 3.45e10}
      - {name: bottom slab, role: bottom, width_m: 5.0, thickness_m: 0.25, z_m: 0.125, E_Pa: 3.45e10}
    mass_kg_m: 26000
    damping_ratio: 0.02
  spans:
%ssensors:
%straffic:
  trains: [{name: EMU4, share: 1.0}]
  speed_min_mps: 45
  speed_max_mps: 70
records: {rate_hz: 400, window_s: 30, trigger_distance_m: 300}
assessment:
  baseline: "2026-10"
  calibration: {alpha_min_pct: 10, alpha_max_pct: 40, alpha_step_pct: 15, fit_degree: 1}
trains:
  - name: EMU4
    source: "illustrative four-car regional EMU"
    passenger_kg: 75
    load_factors: {empty: 0, partial: 0.5, normal: 1.0, full: 2.0}
    suspensions:
      - {name: bogie, wheelset_kg: 1600, bogie_kg: 2600, bogie_pitch_kgm2: 1600, body_pitch_radius_m: 6.0,
         k1_N_m: 2.0e6, c1_Ns_m: 3.0e4, k2_N_m: 0.45e6, c2_Ns_m: 6.0e4}
    cars:
      - {length_m: 24.5, axles_m: [3.0, 5.5, 19.0, 21.5], curb_kg: 38000, seats: 60, suspension: bogie}
      - {length_m: 24.0, axles_m: [2.5, 5.0, 19.0, 21.5], curb_kg: 40000, seats: 80, suspension: bogie}
      - {length_m: 24.0, axles_m: [2.5, 5.0, 19.0, 21.5], curb_kg: 40000, seats: 80, suspension: bogie}
      - {length_m: 24.5, axles_m: [3.0, 5.5, 19.0, 21.5], curb_kg: 38000, seats: 60, suspension: bogie}
""" % (name, spans, sensors)
    with open("%s/bridge-%d.yaml" % (d, b), "w") as f:
        f.write(cfg)
    line.append("    - {config: bridge-%d.yaml%s}" % (b, ", inbox: " + name if b < nb else ""))
with open(d + "/line.yaml", "w") as f:
    f.write("\n".join(line) + "\n")
PY
}
# simulate_line DIR INBOX BRIDGES PASSAGES: PASSAGES passages of 2026-10 and of
# 2026-11 on every bridge of make_line's line, into the bridges' inbox folders
simulate_line() {
  for b in $(seq 1 "$3"); do
    dest="$2/viaduct-$b"
    [ "$b" -eq "$3" ] && dest="$2"
    "$BIN" -q simulate -c "$1/bridge-$b.yaml" -o "$dest" --period 2026-10 --passages "$4" --seed "$b" > /dev/null &&
      "$BIN" -q simulate -c "$1/bridge-$b.yaml" -o "$dest" --period 2026-11 --passages "$4" --seed "$((b + 100))" > /dev/null ||
      return 1
  done
}
