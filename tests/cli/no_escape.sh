#!/bin/sh
# No escape: names, ids and periods that come from configurations, records and the
# command line never make strainwatch write outside its output folder and archive.
# Every command runs inside a scratch tree TOP/box (output box/out, archive box/a.db,
# working folder box/work); after each, `find` lists everything created since a stamp
# anywhere in TOP, which must lie in box/out or be the archive, and an absolute target
# outside the tree must not exist. And no user string reaches a shell: the sources
# call no system() or popen(), and exec*() only where the configuration's notify
# command (its own argument list) is started, pl_notify.c. Usage: sh no_escape.sh BIN DATADIR
BIN=$(cd "$(dirname "$1")" && pwd)/$(basename "$1") # the commands run in another folder
SRC=$(cd "$(dirname "$0")/../../src" && pwd)
. "$(dirname "$0")/lib/harness.sh"
TOP=$T/top
BOX=$TOP/box
WORK=$BOX/work
mkdir -p "$WORK"
ABS=/tmp/sw-escape-$$
rm -rf "$ABS" "$ABS-abs"
touch "$T/stamp"

# nothing_outside WHAT: nothing created since the stamp outside box/out and the archive
nothing_outside() {
  extra=$(find "$TOP" -newer "$T/stamp" ! -path "$BOX" ! -path "$BOX/out" ! -path "$BOX/out/*" ! -path "$BOX/a.db*" \
    ! -path "$WORK" -print)
  if [ -z "$extra" ]; then ok; else bad "$1: created outside the output folder: $extra"; fi
  if [ ! -e "$ABS" ] && [ ! -e "$ABS-abs" ] && [ ! -e "$ABS.csv" ]; then ok; else bad "$1: created $ABS*"; fi
}
# run CODE FRAGMENT CMD...: CMD (in box/work) exits CODE with FRAGMENT on stderr
run() {
  code=$1
  frag=$2
  shift 2
  t0=$(date +%s)
  (cd "$WORK" && timeout 120 "$BIN" "$@") > "$T/out" 2> "$T/err" < /dev/null
  rc=$?
  [ $(($(date +%s) - t0)) -gt 2 ] && echo "no_escape: $1 took $(($(date +%s) - t0)) s" >&2
  if [ $rc -eq "$code" ]; then ok; else bad "$*: exit $rc, expected $code: $(head -c 400 "$T/err")"; fi
  if [ -z "$frag" ] || grep -qF -- "$frag" "$T/err"; then ok; else bad "$*: no \"$frag\" in: $(head -c 400 "$T/err")"; fi
  nothing_outside "$*"
}
long=$(printf '%0300d' 0 | tr 0 a) # longer than NAME_MAX (255)
mkdir -p "$T/empty"
"$BIN" -q ingest -a "$BOX/a.db" "$T/empty" > /dev/null 2>&1 || bad "an empty archive" # report opens it first

# ---- names from the configuration: refused (78) before anything is written ----
"$BIN" config show > "$T/base.yaml" 2> /dev/null || bad "config show"
n=0
for name in "../escape" "../../../../../../../../../..$ABS" "$ABS" "a/b" ".." ".hidden" "-rf" "$long" \
  'a\tb' 'a\u001bb' 'a\0b' 'a\nb' ''; do
  n=$((n + 1))
  f=$T/name-$n.yaml
  esc=$(printf '%s' "$name" | sed 's/[\\&|]/\\&/g') # the YAML escapes reach YAML, not sed
  sed "s|^  name: .*|  name: \"$esc\"|" "$T/base.yaml" > "$f"
  run 78 "bridge.name" simulate -c "$f" -o "$BOX/out" --passages 1
  run 78 "bridge.name" report -c "$f" -a "$BOX/a.db" --period 2026-11 -o "$BOX/out"
  run 78 "bridge.name" ingest -c "$f" -a "$BOX/a.db" "$WORK"
done
# a sensor id names a figure file (fig-7-calibration-ID)
for id in "../S05" "/tmp/S05" "S0/5" ".S05" "$long"; do
  n=$((n + 1))
  f=$T/sensor-$n.yaml
  sed "s|id: \"S05\"|id: \"$id\"|" "$T/base.yaml" > "$f"
  run 78 "sensors[5].id" simulate -c "$f" -o "$BOX/out" --passages 1
done

# ---- periods, trains and output folders from the command line ----
for p in "../../x" "$ABS" "2026-11/../.." "2026-W 5" "+202-W01" "2026-1" "2026-11 " ".." ""; do
  run 64 "period '$p'" simulate -o "$BOX/out" --passages 1 --period "$p"
  run 64 "period '$p'" report -a "$BOX/a.db" --period "$p" -o "$BOX/out"
  run 64 "period '$p'" assess -a "$BOX/a.db" --period "$p" -o "$BOX/out/x.json"
done
run 64 "unknown train" simulate -o "$BOX/out" --passages 1 --train "../../x"
run 73 "$long" simulate -o "$BOX/out/$long" --passages 1
deep=$BOX/out
while [ ${#deep} -lt 4200 ]; do deep=$deep/dddddddddddddddddddddddddddddddddddddddddddddddddddddddddddddddddddddddddddddd; done
run 73 "" simulate -o "$deep" --passages 1
rm -rf "$BOX/out"

# ---- ids from records: passage ids and trains never name a file ----
# a small calibration (four degrees) keeps the report affordable
sed 's/^\(    alpha_min_pct:\).*/\1 10/; s/^\(    alpha_max_pct:\).*/\1 40/; s/^\(    alpha_step_pct:\).*/\1 10/' \
  "$T/base.yaml" > "$T/small.yaml"
"$BIN" -q simulate -c "$T/small.yaml" -o "$T/base" --period 2026-09 --passages 4 --seed 1 > /dev/null 2>&1 || bad "simulate base"
"$BIN" -q simulate -c "$T/small.yaml" -o "$T/per" --period 2026-11 --passages 3 --seed 2 > /dev/null 2>&1 || bad "simulate period"
mkdir -p "$T/inbox"
i=0
for pid in "../../../../../../../../../..$ABS" "$ABS-abs" "../.."; do
  i=$((i + 1))
  src=$(ls "$T"/per/*.csv | sed -n ${i}p)
  sed "s|^# passage: .*|# passage: $pid|; s|^# train: .*|# train: ../../$i|" "$src" > "$T/inbox/r$i.csv"
done
run 0 "" ingest -c "$T/small.yaml" -a "$BOX/a.db" "$T/base" "$T/inbox"
check '[ "$(sqlite3 "$BOX/a.db" "select count(*) from passages where passage like '"'"'%..%'"'"' or passage like '"'"'/%'"'"'")" -eq 3 ]' \
  "the three passages with path-like ids are archived as they are"
run 0 "" calibrate -c "$T/small.yaml" -a "$BOX/a.db" --baseline 2026-09
run 0 "" report -c "$T/small.yaml" -a "$BOX/a.db" --period 2026-11 -o "$BOX/out"
check '[ -s "$BOX/out/yang-zhuang/span-2/2026-11/report.pdf" ]' "the report is written where it belongs"
# (the static site's line index and stylesheet beside the bridge's folder)
check '[ -z "$(find "$BOX/out" -mindepth 1 ! -path "$BOX/out/yang-zhuang" ! -path "$BOX/out/yang-zhuang/*" ! -path "$BOX/out/index.html" ! -path "$BOX/out/site.css" ! -path "$BOX/out/run-summary.json")" ]' \
  "nothing else in the output folder: $(find "$BOX/out" -maxdepth 2)"
check '[ -z "$(find "$BOX/out/yang-zhuang" -mindepth 1 -maxdepth 1 ! -name span-2 ! -name "index.*")" ]' \
  "under the bridge: span-2 and the index only: $(ls "$BOX/out/yang-zhuang")"
check '[ "$(ls "$BOX/out/yang-zhuang/span-2" | grep -v -e "^index.html$" -e "^trends.svg$")" = 2026-11 ]' \
  "one period folder (and the span's page of the site): $(ls "$BOX/out/yang-zhuang/span-2")"
rm -rf "$BOX/out"
# the nightly job takes the periods from the archive (the sanitizer build leaves it to
# tests/cli/run.sh: it reports both periods again)
[ "${SW_QUICK:-0}" = 1 ] || run 0 "" run -c "$T/small.yaml" -a "$BOX/a.db" --inbox "$T/inbox" -o "$BOX/out"
[ "${SW_QUICK:-0}" = 1 ] || check '[ -z "$(find "$BOX/out" -mindepth 1 ! -path "$BOX/out/yang-zhuang" ! -path "$BOX/out/yang-zhuang/*" ! -path "$BOX/out/index.html" ! -path "$BOX/out/site.css" ! -path "$BOX/out/run-summary.json")" ]' \
  "run: nothing else in the output folder"

# ---- no shell: no user string can reach one ----
calls=$(grep -rnE '\b(system|popen|execl|execlp|execle|execv|execvp|execvpe|posix_spawnp?)[[:space:]]*\(' "$SRC" --include='*.c' --include='*.h' |
  grep -v '^[^:]*/pipeline/pl_notify\.c:[0-9]*: *execvpe(argv\[0\], argv, envp);$')
if [ -z "$calls" ]; then ok; else bad "the sources start programs: $calls"; fi
# the one that does: the notify command's argv, exactly once
n=$(grep -cE '\b(system|popen|exec[lv]p?e?|posix_spawnp?)[[:space:]]*\(' "$SRC/pipeline/pl_notify.c")
if [ "$n" = 1 ]; then ok; else bad "pl_notify.c starts programs $n times, expected the notify command's execvpe once"; fi
finish
