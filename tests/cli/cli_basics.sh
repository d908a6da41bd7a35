#!/bin/sh
# The command line as the README and the man page describe it: help, version, usage errors (64),
# commands not built yet (69), `modes` as JSON and text, `config show` loading back to
# the same model, -q / -v. Usage: sh cli_basics.sh BIN DATADIR
BIN=$1
DATA=$2
. "$(dirname "$0")/lib/harness.sh"
tmp=$T
no() { bad "$@"; }

# run CODE ARGS...: runs BIN ARGS with stdout/stderr in $tmp/out, $tmp/err; checks the exit code
run() {
  code=$1
  shift
  "$BIN" "$@" >"$tmp/out" 2>"$tmp/err"
  rc=$?
  if [ "$rc" -eq "$code" ]; then ok; else no "strainwatch $*: exit $rc, expected $code; stderr: $(head -c 400 "$tmp/err")"; fi
}
has() { # has FILE FRAGMENT [what]
  if grep -qF -- "$2" "$1"; then ok; else no "${3:-$1}: no \"$2\" in: $(head -c 400 "$1")"; fi
}
empty() { # empty FILE what
  if [ ! -s "$1" ]; then ok; else no "$2: expected nothing, got: $(head -c 200 "$1")"; fi
}

# ---- help: every subcommand and config ----
for h in --help -h; do
  run 0 $h
  for c in demo modes simulate ingest calibrate assess report run config; do
    if grep -qE "^  $c( |$)" "$tmp/out"; then ok; else no "$h does not list '$c'"; fi
  done
  has "$tmp/out" "usage: strainwatch [-q|-v] [--progress=auto|always|never] COMMAND" "$h"
  has "$tmp/out" "78 bad configuration" "$h"
  empty "$tmp/err" "$h stderr"
done
cp "$tmp/out" "$tmp/help"

# ---- version: the project version of CMakeLists.txt ----
ver=$(sed -n 's/^project(strainwatch VERSION \([0-9][0-9.]*\).*/\1/p' "$DATA/../../CMakeLists.txt")
run 0 --version
if [ -n "$ver" ] && [ "$(cat "$tmp/out")" = "strainwatch $ver" ]; then ok; else no "--version printed '$(cat "$tmp/out")', expected 'strainwatch $ver'"; fi

# ---- usage errors: 64, a message on stderr, nothing on stdout ----
run 64
empty "$tmp/out" "no command: stdout"
has "$tmp/err" "usage: strainwatch" "no command"
run 64 frobnicate
has "$tmp/err" "unknown command 'frobnicate'"
empty "$tmp/out" "unknown command: stdout"
run 64 --frobnicate modes
has "$tmp/err" "unknown option '--frobnicate'"
run 64 --progress=sometimes modes
has "$tmp/err" "--progress=sometimes"
run 64 modes --frobnicate
has "$tmp/err" "unknown option '--frobnicate'"
empty "$tmp/out" "modes --frobnicate: stdout"
run 64 modes -x
run 64 modes -c
has "$tmp/err" "needs a value"
run 64 modes surplus
has "$tmp/err" "unexpected argument 'surplus'"
run 64 config
has "$tmp/err" "expected 'show'"
run 64 config shwo
run 64 config show surplus
run 64 config show --frobnicate

# ---- commands not in this version yet: 69 and a message, whichever they are ----
# the help prints "  NAME ARGS" then "    SUMMARY (not in this version yet)": take the names
notyet=$(awk '/^  [a-z]+( |$)/ {name=$1} /\(not in this version yet\)/ {print name}' "$tmp/help")
for c in $notyet; do
  run 69 "$c"
  has "$tmp/err" "'$c' is not in this version yet" "$c"
  empty "$tmp/out" "$c: stdout"
done
# every command of the help is either built or says it is not
for c in demo modes simulate ingest calibrate assess report run config; do
  "$BIN" "$c" --help >"$tmp/out" 2>"$tmp/err"
  rc=$?
  if [ "$rc" -eq 0 ] || [ "$rc" -eq 69 ]; then ok; else no "$c --help: exit $rc"; fi
done
run 0 modes --help
has "$tmp/out" "usage: strainwatch modes"
run 0 config --help
has "$tmp/out" "usage: strainwatch config show"

# ---- modes --json ----
run 0 modes --json
cp "$tmp/out" "$tmp/preset.json"
if python3 -m json.tool "$tmp/preset.json" >/dev/null 2>&1; then ok; else no "modes --json is not valid JSON"; fi
if python3 - "$tmp/preset.json" <<'EOF'; then ok; else no "modes --json: content (see above)"; fi
import json, sys
d = json.load(open(sys.argv[1]))
bad = []
keys = ("span", "span_m", "frequencies_hz", "EI_Nm2", "mass_kg_m", "bottom_fibre_m")
if d.get("bridge") != "yang-zhuang": bad.append("bridge %r" % d.get("bridge"))
spans = d.get("spans", [])
if len(spans) != 3: bad.append("%d spans, expected 3" % len(spans))
for i, s in enumerate(spans):
    for k in keys:
        if k not in s: bad.append("span %d lacks %s" % (i + 1, k))
    if s.get("span") != i + 1: bad.append("span %d numbered %r" % (i + 1, s.get("span")))
    f = s.get("frequencies_hz", [])
    if len(f) != 10 or any(b <= a for a, b in zip(f, f[1:])): bad.append("span %d frequencies %r" % (i + 1, f))
    if s.get("span_m") != 31.5 or s.get("mass_kg_m") != 35000: bad.append("span %d geometry/mass" % (i + 1))
    if not (0 < s.get("bottom_fibre_m", 0) < 3.05): bad.append("span %d bottom fibre" % (i + 1))
# the paper's healthy f1 (§4.1), to which the preset is calibrated
f1 = spans[1]["frequencies_hz"][0] if len(spans) > 1 else 0
if abs(f1 - 8.158) > 0.005: bad.append("span 2 f1 %r" % f1)
# EI and f1 agree with the closed form f1 = pi/(2 L^2) sqrt(EI/mu) to the effect of the overhangs
import math
s = spans[1]
fc = math.pi / (2 * s["span_m"] ** 2) * math.sqrt(s["EI_Nm2"] / s["mass_kg_m"])
if abs(f1 / fc - 1) > 1e-3: bad.append("span 2 f1 %r vs closed form %r" % (f1, fc))
for b in bad: print("  " + b, file=sys.stderr)
sys.exit(1 if bad else 0)
EOF

# ---- config show loads back to the same model ----
run 0 config show
cp "$tmp/out" "$tmp/shown.yaml"
has "$tmp/shown.yaml" "# from: preset yang-zhuang"
run 0 modes
cp "$tmp/out" "$tmp/modes-preset.txt"
run 0 modes -c "$tmp/shown.yaml"
cp "$tmp/out" "$tmp/modes-file.txt"
# the first line names the source; the rest must be the same
head -n 1 "$tmp/modes-file.txt" | grep -qF "shown.yaml" && ok || no "modes -c: first line does not name the file"
tail -n +2 "$tmp/modes-preset.txt" >"$tmp/a"
tail -n +2 "$tmp/modes-file.txt" >"$tmp/b"
if [ -s "$tmp/a" ] && cmp -s "$tmp/a" "$tmp/b"; then ok; else no "modes on the preset and on its config show differ: $(diff "$tmp/a" "$tmp/b" | head -5)"; fi
run 0 modes --json -c "$tmp/shown.yaml"
if python3 - "$tmp/preset.json" "$tmp/out" <<'EOF'; then ok; else no "modes --json on the preset and on its config show differ"; fi
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
a.pop("source"); b.pop("source")
sys.exit(0 if a == b else 1)
EOF
# and config show of the shown file is the same text but for its "# from:" line
run 0 config show -c "$tmp/shown.yaml"
grep -v '^# from: ' "$tmp/shown.yaml" >"$tmp/a"
grep -v '^# from: ' "$tmp/out" >"$tmp/b"
if cmp -s "$tmp/a" "$tmp/b"; then ok; else no "config show is not a fixed point: $(diff "$tmp/a" "$tmp/b" | head -5)"; fi
# the example data file loads too
run 0 modes -c "$DATA/config/good-minimal.yaml"
has "$tmp/out" "test-bridge: 2 spans"

# ---- -q / -v ----
for o in -q -v --quiet --verbose --progress=never; do
  run 0 $o modes
  if cmp -s "$tmp/out" "$tmp/modes-preset.txt"; then ok; else no "$o modes: different output"; fi
done
# quiet still reports errors
run 66 -q modes -c "$tmp/does-not-exist.yaml"
has "$tmp/err" "does-not-exist.yaml"

finish
