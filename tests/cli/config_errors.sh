#!/bin/sh
# Bad configurations are refused with a located message. Usage: sh config_errors.sh BIN DATADIR
#
# Every DATADIR/config/bad-*.yaml is a small configuration that differs from
# good-minimal.yaml in one thing. Each must make `modes -c FILE` and `config show -c
# FILE` exit 78 (or the code of an "# expect-exit: N" header line), print nothing on
# stdout and one line on stderr:
#   strainwatch: error: FILE:LINE:COLUMN: FIELD: what is wrong, what was expected
# where LINE is the line of the file that ends in "# <-- error" and every "# expect: FRAGMENT"
# header line occurs in the message (grep -F). The empty file, a missing file, a
# directory and a file with a NUL byte are checked here explicitly.
BIN=$1
DATA=$2
DIR=$DATA/config
. "$(dirname "$0")/lib/harness.sh"
tmp=$T
no() { bad "$@"; }

# run_cfg FILE CODE [FRAGMENT...]: both commands refuse FILE with CODE, say why on
# one stderr line holding every FRAGMENT, print nothing on stdout.
run_cfg() {
  f=$1
  code=$2
  shift 2
  for cmd in "modes" "config show"; do
    # shellcheck disable=SC2086 # "config show" is two words on purpose
    "$BIN" $cmd -c "$f" >"$tmp/out" 2>"$tmp/err"
    rc=$?
    if [ "$rc" -eq "$code" ]; then ok; else no "$cmd -c $f: exit $rc, expected $code: $(cat "$tmp/err")"; fi
    if [ ! -s "$tmp/out" ]; then ok; else no "$cmd -c $f: wrote to stdout"; fi
    n=$(wc -l <"$tmp/err")
    if [ "$n" -eq 1 ]; then ok; else no "$cmd -c $f: $n lines on stderr, expected 1"; fi
    if grep -qF "strainwatch: error: $f" "$tmp/err"; then ok; else no "$cmd -c $f: message does not start with the file: $(cat "$tmp/err")"; fi
    for frag in "$@"; do
      if grep -qF -- "$frag" "$tmp/err"; then ok; else no "$cmd -c $f: no \"$frag\" in: $(cat "$tmp/err")"; fi
    done
  done
}

# at_line FILE LINE: the message (of the last run) points at FILE:LINE:COLUMN.
at_line() {
  got=$(sed -n "s|^strainwatch: error: $1:\([0-9][0-9]*\):\([0-9][0-9]*\): .*|\1 \2|p" "$tmp/err")
  line=${got% *}
  col=${got#* }
  if [ -n "$got" ] && [ "$line" = "$2" ] && [ "$col" -ge 1 ]; then
    ok
  else
    no "$1: message names line:column '${got:-none}', expected line $2: $(cat "$tmp/err")"
  fi
}

# The base configuration is valid, so each bad file fails for its one change.
if "$BIN" modes -c "$DIR/good-minimal.yaml" >/dev/null 2>"$tmp/err"; then ok; else no "good-minimal.yaml refused: $(cat "$tmp/err")"; fi

count=0
for f in "$DIR"/bad-*.yaml; do
  [ -s "$f" ] || continue # the empty file: below
  count=$((count + 1))
  code=$(sed -n 's/^# expect-exit: *\([0-9][0-9]*\).*/\1/p' "$f")
  # fragments, one per line, passed as arguments without word splitting
  frags=$(sed -n 's/^# expect: //p' "$f")
  if [ -n "$frags" ]; then ok; else no "$f: no '# expect:' lines"; fi
  marked=$(grep -n -- '# <-- error$' "$f" | cut -d: -f1)
  if [ "$(printf '%s\n' "$marked" | grep -c .)" -eq 1 ]; then ok; else no "$f: expected one line ending in '# <-- error'"; fi
  old_ifs=$IFS
  IFS='
'
  # shellcheck disable=SC2086 # split on newlines only
  set -- $frags
  IFS=$old_ifs
  run_cfg "$f" "${code:-78}" "$@"
  at_line "$f" "$marked"
done
# guard against a glob that silently matches nothing
if [ "$count" -ge 30 ]; then ok; else no "only $count bad-*.yaml files in $DIR"; fi

# empty file: nothing to mark, position 1:1
run_cfg "$DIR/bad-empty.yaml" 78 "empty file" "expected a configuration with a 'bridge' section"
at_line "$DIR/bad-empty.yaml" 1

# a file that does not exist: 66 (missing input), naming the path and the reason
run_cfg "$DIR/does-not-exist.yaml" 66 "cannot open configuration" "No such file or directory"

# a directory: readable as a file on no system: 66 as well
run_cfg "$DIR" 66 "$DIR"

# a NUL byte: not a text file
printf 'bridge:\n  name: x\000\n' >"$tmp/nul.yaml"
run_cfg "$tmp/nul.yaml" 78 "NUL byte"

finish
