# Shared by the shell tests under tests/cli (sourced, not run): a scratch folder $T
# removed on exit, pass/fail counting, and the summary line with the exit status.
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
