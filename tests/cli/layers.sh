#!/bin/sh
# The layering the build holds (docs/architecture.md, "The modules"): with each
# module's own compile command, a file including the public header of a module it
# may use compiles, one including a module above it or beside it fails ("No such
# file or directory"), and so does one including another module's private header.
# The allowed pairs are written out here, independently of CMakeLists.txt.
BIN=$1
. "$(dirname "$0")/lib/harness.sh"
B=$(cd "$(dirname "$BIN")" && pwd)
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
command -v ninja > /dev/null && [ -f "$B/build.ninja" ] ||
  { echo "skipped: the layering test reads the compile commands of a Ninja build"; exit 0; }

# module: the modules it may include (directly or through those), by hand
allowed() {
  case $1 in
  core) echo "" ;;
  config) echo "core" ;;
  model) echo "config core" ;;
  sim) echo "model config core" ;;
  io) echo "core" ;;
  signal) echo "core" ;;
  assess) echo "model config core io signal" ;;
  plot) echo "core" ;;
  render) echo "model config core io plot" ;;
  report) echo "assess model config core io signal render plot" ;;
  pipeline) echo "report assess model config core io signal render plot sim" ;;
  esac
}
MODULES="core config model sim io signal assess plot render report pipeline"
PRIVATE="config/config-private.h plot/plot-private.h render/render-private.h core/core-private.h pipeline/pipeline-private.h"

# try MODULE HEADER: compiles a file including HEADER with MODULE's flags
try() {
  printf '#include "%s"\nint layers_probe(void);\nint layers_probe(void) { return 0; }\n' "$2" > "$T/probe-$1.c"
  cmd=$(ninja -C "$B" -t commands "sw_$1" 2> /dev/null | grep -m1 -- "-c $ROOT/src/$1/")
  [ -n "$cmd" ] || { echo "no compile command for module $1" >&2; return 2; }
  cmd=$(printf '%s' "$cmd" | sed "s# -MD -MT [^ ]* -MF [^ ]*##; s# -o [^ ]* -c [^ ]*# -fsyntax-only $T/probe-$1.c#")
  (cd "$B" && eval "$cmd") > "$T/probe-$1.log" 2>&1
}

for m in $MODULES; do
  ok_list=$(allowed "$m")
  for n in $MODULES; do
    [ "$n" = "$m" ] && continue
    case " $ok_list " in
    *" $n "*)
      try "$m" "sw_$n.h"
      check '[ $? -eq 0 ]' "$m may include sw_$n.h: $(head -n 3 "$T/probe-$m.log")"
      ;;
    *)
      try "$m" "sw_$n.h"
      rc=$?
      check '[ $rc -eq 1 ] && grep -q "sw_$n.h: No such file or directory" "$T/probe-$m.log"' \
        "$m must not include sw_$n.h, and the build must say so (exit $rc: $(head -n 2 "$T/probe-$m.log"))"
      ;;
    esac
  done
  for p in $PRIVATE; do
    case $p in "$m"/*) continue ;; esac
    try "$m" "$(basename "$p")"
    rc=$?
    check '[ $rc -eq 1 ]' "$m must not reach $p (exit $rc)"
  done
done
finish
