#!/bin/sh
# The bad-input corpus (tests/bad-input/cases.txt): every broken record and
# configuration is refused with its documented exit code and a located message, a
# rejected record leaves the sound one of the same ingest call archived, and nothing
# runs unbounded (every command under `timeout`). Then, in the release build, the
# huge cases and a large sound record under `ulimit -v`: memory stays within the
# bound the README states. Usage: sh bad_input.sh BIN DATADIR
# SW_QUICK=1 (the sanitizer build) makes the largest generated inputs smaller.
BIN=$1
CORPUS=$(cd "$(dirname "$0")/../bad-input" && pwd)
. "$(dirname "$0")/lib/harness.sh"
G=$T/cases # generated inputs
mkdir -p "$G"
QUICK=${SW_QUICK:-0}
# no command of the corpus needs more than a few seconds; a hang fails the case
LIMIT_S=120

# two sound passages of the preset: GOOD goes into every ingest call, OTHER is the
# base of the generated variants
"$BIN" -q simulate -o "$T/sim" --passages 2 --seed 11 > /dev/null 2>&1 || bad "simulate"
GOOD=$(ls "$T"/sim/*.csv | sed -n 1p)
OTHER=$(ls "$T"/sim/*.csv | sed -n 2p)
[ -n "$GOOD" ] && [ -n "$OTHER" ] || { bad "no simulated records"; finish; exit 1; }
HEADER_LINES=$(grep -c '^#' "$OTHER")
COLUMN_LINE=$((HEADER_LINES + 1))

# hdr FILE: the preset's record header (7 lines) into FILE
hdr() {
  printf '# strainwatch-record: 1\n# bridge: yang-zhuang\n# span: 2\n# passage: 2026-11-03T08:15:02Z-big\n'
  printf '# start_utc: 2026-11-03T08:15:02Z\n# sample_rate_hz: 400\n# unit: microstrain\n'
}
# xs N: N bytes of 'x'
xs() { head -c "$1" /dev/zero | tr '\0' x; }

# gen NAME: makes the generated input NAME in $G (once: the path is kept in
# $G/.NAME for the next case that uses it) and prints its path
gen() {
  [ -f "$G/.$1" ] && { cat "$G/.$1"; return 0; }
  f=$G/$1
  case $1 in
  truncated) # the record cut 8 bytes into a data line, no line end
    f=$G/truncated.csv
    awk -v keep=$((COLUMN_LINE + 5000)) 'NR < keep { print } NR == keep { printf "%s", substr($0, 1, 8); exit }' \
      "$OTHER" > "$f" ;;
  time-swapped) f=$G/$1.csv; awk -v a=$((COLUMN_LINE + 100)) 'NR == a { held = $0; next } { print } NR == a + 1 { print held }' "$OTHER" > "$f" ;;
  time-repeated) f=$G/$1.csv; awk -v a=$((COLUMN_LINE + 100)) '{ print } NR == a { print }' "$OTHER" > "$f" ;;
  sample-missing) f=$G/$1.csv; awk -v a=$((COLUMN_LINE + 12)) 'NR != a' "$OTHER" > "$f" ;;
  rate-other) f=$G/$1.csv; sed 's/^# sample_rate_hz: 400$/# sample_rate_hz: 200/' "$OTHER" > "$f" ;;
  span-unknown) f=$G/$1.csv; sed 's/^# span: 2$/# span: 7/' "$OTHER" > "$f" ;;
  bridge-other) f=$G/$1.csv; sed 's/^# bridge: .*/# bridge: other-bridge/' "$OTHER" > "$f" ;;
  sensor-unknown) f=$G/$1.csv; sed "${COLUMN_LINE}s/,S05,/,S99,/" "$OTHER" > "$f" ;;
  fifo) f=$G/fifo.csv; mkfifo "$f" ;;
  unreadable) f=$G/unreadable.csv; cp "$OTHER" "$f" && chmod 000 "$f" ;;
  folder-named-csv) f=$G/folder.csv; mkdir -p "$f" ;;
  bom) f=$G/bom.csv; { printf '\357\273\277'; cat "$OTHER"; } > "$f" ;;
  crlf) f=$G/crlf.csv; sed 's/$/\r/' "$OTHER" > "$f" ;;
  bom-crlf) f=$G/bom-crlf.csv; { printf '\357\273\277'; sed 's/$/\r/' "$OTHER"; } > "$f" ;;
  line-1gb) # a header, then one line of 10^9 bytes with no line end
    f=$G/line-1gb.csv
    if [ "$QUICK" = 1 ]; then # a sparse file: refused from its size all the same
      hdr > "$f" && truncate -s 1000000000 "$f"
    else
      { hdr; xs 1000000000; } > "$f"
    fi ;;
  line-100mb)
    f=$G/line-100mb.csv
    { hdr; printf 'time_s,'; xs $([ "$QUICK" = 1 ] && echo 4000000 || echo 100000000); } > "$f" ;;
  columns-1e6)
    f=$G/columns-1e6.csv
    { hdr; printf 'time_s,'; seq -f 'S%.0f' 1 1000000 | paste -sd, -; printf '0.0000'; seq 1 1000000 | sed 's/.*/,0/' | tr -d '\n'; echo; } > "$f" ;;
  values-too-many) # 4096 strain columns x 16400 lines: 2^26 values and a few more
    f=$G/values-too-many.csv
    { hdr; printf 'time_s'; seq -f ',S%.0f' 1 4096 | tr -d '\n'; echo
      yes "0$(seq 1 4096 | sed 's/.*/,0/' | tr -d '\n')" | head -n 16400; } > "$f" ;;
  samples-too-many) # 600.0025 s at 400 Hz: one sample more than a record may have
    f=$G/samples-too-many.csv
    { hdr; echo 'time_s,S01'; awk 'BEGIN { for (k = 0; k <= 240000; k++) printf "%.4f,0.1\n", k / 400 }'; } > "$f" ;;
  deep-flow.yaml) { printf 'bridge: '; xs 100000 | tr x '['; xs 100000 | tr x ']'; echo; } > "$f" ;;
  sensors-1e6.yaml) # the preset with a million sensors
    "$BIN" config show 2> /dev/null | awk '
      /^sensors:/ { print; for (i = 1; i <= 1000000; i++) printf "  - {id: X%d, span: 2, x_m: 1.5}\n", i; skip = 1; next }
      skip && /^  - / { next }
      { skip = 0; print }' > "$f" ;;
  nodes.yaml) # 1.2 million numbers in lists of 6000
    { echo 'x:'; row="  - [0$(seq 1 5999 | sed 's/.*/,0/' | tr -d '\n')]"; yes "$row" | head -n 200; } > "$f" ;;
  huge.yaml) yes '# a comment line of a configuration that never ends' | head -c 70000000 > "$f" ;;
  long-scalar.yaml) "$BIN" config show 2> /dev/null | sed "s/^  name: .*/  name: \"$(xs 100000)\"/" > "$f" ;;
  bom.yaml) { printf '\357\273\277'; "$BIN" config show 2> /dev/null; } > "$f" ;;
  *) bad "unknown generated input $1"; return 1 ;;
  esac
  echo "$f" > "$G/.$1"
  echo "$f"
}
# ungen NAME: removes a generated input
ungen() {
  [ -f "$G/.$1" ] || return 0
  f=$(cat "$G/.$1")
  chmod 600 "$f" 2> /dev/null
  rm -rf "$f" "$G/.$1"
}

trim() { printf '%s' "$1" | sed 's/^[[:space:]]*//; s/[[:space:]]*$//'; }
root=0
[ "$(id -u)" -eq 0 ] && root=1
cases=0
start=$(date +%s)
exec 3< "$CORPUS/cases.txt"
line_no=0
while IFS='|' read -r name cmd input code passages frag <&3; do
  line_no=$((line_no + 1))
  case $name in '#'* | '') continue ;; esac
  # the cases still to come, to know when a generated input is used for the last time
  sed "1,${line_no}d" "$CORPUS/cases.txt" > "$T/rest"
  name=$(trim "$name"); cmd=$(trim "$cmd"); input=$(trim "$input"); code=$(trim "$code")
  passages=$(trim "$passages"); frag=$(trim "$frag")
  if [ "$name" = unreadable ] && [ $root -eq 1 ]; then
    echo "bad_input: case unreadable skipped: running as root, which reads a file of mode 000" >&2
    continue
  fi
  cases=$((cases + 1))
  case $input in
  files/*) path=$CORPUS/$input ;;
  gen:*) path=$(gen "${input#gen:}") || continue ;;
  *) bad "$name: input '$input' is neither files/... nor gen:..."; continue ;;
  esac
  if [ "$QUICK" = 1 ] && [ "$cmd" = ingest ] && [ "$code" = 1 ]; then
    # the sanitizer build ingests the rejected records in one call (checked below)
    echo "$path" >> "$T/batch.paths"
    printf '%s|%s\n' "$name" "$frag" >> "$T/batch.frags"
    continue
  fi
  db=$T/$name.db
  t0=$(date +%s)
  case $cmd in
  ingest) timeout $LIMIT_S "$BIN" ingest --jobs 1 -a "$db" "$GOOD" "$path" > "$T/out" 2> "$T/err" < /dev/null ;;
  config) timeout $LIMIT_S "$BIN" config show -c "$path" > "$T/out" 2> "$T/err" < /dev/null ;;
  modes) timeout $LIMIT_S "$BIN" modes -c "$path" > "$T/out" 2> "$T/err" < /dev/null ;;
  *) bad "$name: unknown command '$cmd'"; continue ;;
  esac
  rc=$?
  t1=$(date +%s)
  [ $rc -eq 124 ] && { bad "$name: still running after $LIMIT_S s"; continue; }
  if [ "$rc" = "$code" ]; then ok; else bad "$name: $cmd exit $rc, expected $code: $(head -c 600 "$T/err")"; fi
  if [ "$frag" = - ] || grep -qF -- "$frag" "$T/err" "$T/out"; then ok; else bad "$name: no \"$frag\" in: $(head -c 600 "$T/err")"; fi
  if [ "$cmd" = ingest ]; then
    got=$(sqlite3 "$db" "select count(*) from passages" 2>&1)
    if [ "$got" = "$passages" ]; then ok; else bad "$name: $got passages archived, expected $passages (the sound record must go in)"; fi
    want_rej=0
    [ "$code" -eq 1 ] && want_rej=1
    got=$(sqlite3 "$db" "select count(*) from rejections" 2>&1)
    if [ "$got" = "$want_rej" ]; then ok; else bad "$name: $got rejections archived, expected $want_rej"; fi
    if [ $want_rej -eq 1 ]; then
      if sqlite3 "$db" "select reason from rejections" | grep -qF -- "$frag"; then ok; else bad "$name: archived reason lacks \"$frag\""; fi
    fi
  elif [ "$code" -ne 0 ]; then
    if [ ! -s "$T/out" ]; then ok; else bad "$name: $cmd wrote to stdout"; fi
    if [ "$(wc -l < "$T/err")" -eq 1 ]; then ok; else bad "$name: expected one line on stderr: $(head -c 600 "$T/err")"; fi
  fi
  [ $((t1 - t0)) -gt ${SW_SLOW_CASE_S:-10} ] && echo "bad_input: case $name took $((t1 - t0)) s" >&2
  # a generated input is removed after its last case, unless the memory checks below
  # use it again
  case $input in
  gen:line-1gb | gen:values-too-many | gen:columns-1e6 | gen:line-100mb) ;;
  gen:*) grep -q "| *$input *|" "$T/rest" 2> /dev/null || ungen "${input#gen:}" ;;
  esac
  rm -f "$db" "$db-wal" "$db-shm"
done
exec 3<&-
if [ -s "$T/batch.paths" ]; then
  # one ingest call, the sound record first: every case rejected with its reason
  # (each fragment names its file), the sound record in
  nb=$(wc -l < "$T/batch.paths")
  # shellcheck disable=SC2046 # the generated paths hold no spaces
  timeout $((LIMIT_S * 4)) "$BIN" ingest --jobs 1 -a "$T/batch.db" "$GOOD" $(cat "$T/batch.paths") \
    > "$T/out" 2> "$T/err" < /dev/null
  rc=$?
  if [ $rc -eq 1 ]; then ok; else bad "batch of $nb rejected records: exit $rc, expected 1: $(head -c 600 "$T/err")"; fi
  got=$(sqlite3 "$T/batch.db" "select count(*) from passages" 2>&1)
  if [ "$got" = 1 ]; then ok; else bad "batch: $got passages archived, expected the sound record's"; fi
  got=$(sqlite3 "$T/batch.db" "select count(*) from rejections" 2>&1)
  if [ "$got" = "$nb" ]; then ok; else bad "batch: $got rejections archived, expected $nb"; fi
  sqlite3 "$T/batch.db" "select reason from rejections" > "$T/reasons"
  while IFS='|' read -r name frag; do
    if grep -qF -- "$frag" "$T/reasons" && grep -qF -- "$frag" "$T/err"; then ok; else bad "$name: no \"$frag\" among the rejections"; fi
  done < "$T/batch.frags"
fi
if [ "$cases" -ge 50 ]; then ok; else bad "only $cases cases run from $CORPUS/cases.txt"; fi
echo "bad_input: $cases cases in $(($(date +%s) - start)) s" >&2

# ---- bounded memory: the huge cases and a large sound record under ulimit -v ----
# The program with its libraries and one ingest worker's workspace (sized for ten
# minutes at records.rate_hz on a span's sensors) needs about 480 MiB of address space;
# reading a record adds its file's size and 8 bytes a value. 800 MiB leaves room for a
# sound ten-minute record of 32 channels (50 MB, 7.7 million values) but not for
# reading a 1 GB file nor for allocating the 512 MiB of values of an oversized one.
VLIMIT_KB=819200
if ldd "$BIN" 2> /dev/null | grep -q 'libasan\|libtsan\|libmsan'; then
  echo "bad_input: ulimit -v checks skipped: a sanitizer build reserves terabytes of address space" >&2
else
  "$BIN" config show 2> /dev/null | sed 's/^\(  window_s:\).*/\1 590/' > "$T/long.yaml"
  "$BIN" -q simulate -c "$T/long.yaml" -o "$T/long" --passages 1 --seed 5 > /dev/null 2>&1 || bad "simulate of a 590 s record"
  long=$(ls "$T"/long/*.csv)
  huge="line-1gb values-too-many columns-1e6 line-100mb"
  set --
  for c in $huge; do set -- "$@" "$(gen $c)"; done
  # one call: each huge record is refused with its own reason (not "out of memory"),
  # the sound one goes in
  (ulimit -v $VLIMIT_KB && exec timeout $LIMIT_S "$BIN" ingest --jobs 1 -a "$T/v.db" "$long" "$@") \
    > "$T/out" 2> "$T/err" < /dev/null
  rc=$?
  if [ $rc -eq 1 ]; then ok; else bad "ulimit -v $VLIMIT_KB: exit $rc, expected 1 (rejections, the rest in): $(head -c 600 "$T/err")"; fi
  got=$(sqlite3 "$T/v.db" "select count(*) from passages" 2>&1)
  if [ "$got" = 1 ]; then ok; else bad "ulimit -v $VLIMIT_KB: $got passages, expected the 590 s record in: $(head -c 600 "$T/err")"; fi
  for c in $huge; do
    frag=$(sed -n "s/^$c *|[^|]*|[^|]*|[^|]*|[^|]*| *//p" "$CORPUS/cases.txt")
    if sqlite3 "$T/v.db" "select reason from rejections" | grep -qF -- "$frag"; then ok; else bad "ulimit -v $VLIMIT_KB: $c not refused with \"$frag\": $(head -c 600 "$T/err")"; fi
  done
fi
for c in line-1gb values-too-many columns-1e6 line-100mb; do ungen $c; done
finish
