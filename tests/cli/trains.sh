#!/bin/sh
# strainwatch trains learn: a custom train from a passage of a train in no library
# (its layout and loads measured: the archive's rows set so here, as the extraction of
# an unknown train stores them), written to stdout and atomically to a file, and
# loaded back by a configuration that the program accepts; every error exits with
# the documented code, naming the passage, and writes no file.
BIN=$1
. "$(dirname "$0")/lib/harness.sh"

"$BIN" -q simulate -o "$T/rec" --period 2026-11 --passages 2 --seed 4 > /dev/null 2>&1 || bad "simulate"
"$BIN" -q ingest -a "$T/a.db" "$T/rec" > /dev/null 2>&1 || bad "ingest"
P1=$(sqlite3 "$T/a.db" "select passage from passages order by start_s limit 1")
P2=$(sqlite3 "$T/a.db" "select passage from passages order by start_s limit 1 offset 1")
check '[ -n "$P1" ] && [ -n "$P2" ]' "two passages ingested"
# P1 becomes a measured train: one vehicle per four axles, loads 150 kN + 100 N an axle
sqlite3 "$T/a.db" "update passages set train = 'unknown', n_vehicles = n_axles / 4, method = 'measured: axle kinks'
  where passage = '$P1';
  update axles set vehicle = idx / 4, bogie = idx / 2, load_N = 150000.0 + 100.0 * idx
  where passage_id = (select id from passages where passage = '$P1');" || bad "sqlite3 update"
TRAIN2=$(sqlite3 "$T/a.db" "select train from passages where passage = '$P2'")

# to stdout
"$BIN" trains learn -a "$T/a.db" --passage "$P1" --name measured-1 > "$T/out.yaml" 2> "$T/err"
check '[ $? -eq 0 ]' "learn exits 0 ($(cat "$T/err"))"
check 'grep -q "^trains:$" "$T/out.yaml" && grep -q "^  - name: measured-1$" "$T/out.yaml"' "a trains: list with the train"
check 'grep -q "from passage $P1 of bridge yang-zhuang, span 2" "$T/out.yaml"' "the source names the passage"
check '[ "$(grep -c "^      - {name: V" "$T/out.yaml")" = "$(sqlite3 "$T/a.db" "select n_vehicles from passages where passage = '"'$P1'"'")" ]' \
  "one car per measured vehicle"
# atomically to a file, its path on stdout
"$BIN" -q trains learn -a "$T/a.db" --passage "$P1" --name measured-1 -o "$T/t.yaml" > "$T/path" 2> "$T/err"
check '[ $? -eq 0 ] && [ "$(cat "$T/path")" = "$T/t.yaml" ]' "-o FILE: the path printed ($(cat "$T/err"))"
check 'cmp -s "$T/t.yaml" "$T/out.yaml"' "the file holds what stdout showed"
check '[ -z "$(ls -A "$T" | grep "^\.t\.yaml")" ]' "no temporary file left"
# the train loads: the preset's configuration with it appended, simulated with it
"$BIN" config show > "$T/cfg.yaml" && cat "$T/t.yaml" >> "$T/cfg.yaml"
"$BIN" -q modes -c "$T/cfg.yaml" > /dev/null 2> "$T/err"
check '[ $? -eq 0 ]' "the configuration with the learned train loads ($(head -c 300 "$T/err"))"
"$BIN" -q simulate -c "$T/cfg.yaml" -o "$T/sim" --passages 1 --train measured-1 --speed 25 > /dev/null 2> "$T/err"
check '[ $? -eq 0 ]' "a passage of the learned train simulates ($(head -c 300 "$T/err"))"

# errors: exit code, message, no file
"$BIN" trains learn -a "$T/a.db" --passage no-such --name x -o "$T/e1.yaml" > /dev/null 2> "$T/err"
check '[ $? -eq 65 ] && grep -q "no passage '"'no-such'"' in the archive" "$T/err" && [ ! -e "$T/e1.yaml" ]' \
  "no such passage: 65 ($(cat "$T/err"))"
"$BIN" trains learn -a "$T/a.db" --passage "$P2" --name x -o "$T/e2.yaml" > /dev/null 2> "$T/err"
check '[ $? -eq 65 ] && grep -q "known train $TRAIN2" "$T/err" && [ ! -e "$T/e2.yaml" ]' \
  "a known train: 65, naming it ($(cat "$T/err"))"
sqlite3 "$T/a.db" "update axles set load_N = NULL where idx = 2 and passage_id = (select id from passages where passage = '$P1')"
"$BIN" trains learn -a "$T/a.db" --passage "$P1" --name x -o "$T/e3.yaml" > /dev/null 2> "$T/err"
check '[ $? -eq 65 ] && grep -q "axle loads were not measured (the first: axle 3)" "$T/err" && [ ! -e "$T/e3.yaml" ]' \
  "loads not measured: 65 ($(cat "$T/err"))"
"$BIN" trains learn -a "$T/a.db" --passage "$P1" --name "bad name" > /dev/null 2> "$T/err"
check '[ $? -eq 64 ] && grep -q "the character" "$T/err"' "a bad name: 64 ($(cat "$T/err"))"
"$BIN" trains learn -a "$T/none.db" --passage "$P1" --name x > /dev/null 2> "$T/err"
check '[ $? -eq 66 ] && [ ! -e "$T/none.db" ]' "no archive: 66, none created ($(cat "$T/err"))"
"$BIN" trains learn -a "$T/a.db" --name x > /dev/null 2> "$T/err"
check '[ $? -eq 64 ] && grep -q -- "--passage ID is required" "$T/err"' "--passage required: 64"
"$BIN" trains -a "$T/a.db" --passage "$P1" --name x > /dev/null 2> "$T/err"
check '[ $? -eq 64 ] && grep -q "expected '"'learn'"'" "$T/err"' "the subcommand required: 64"
"$BIN" trains learn -a "$T/a.db" --passage "$P1" --name x --span 0 > /dev/null 2> "$T/err"
check '[ $? -eq 64 ]' "--span 0: 64"
"$BIN" trains learn -a "$T/a.db" --passage "$P1" --name x --span 3 > /dev/null 2> "$T/err"
check '[ $? -eq 65 ] && grep -q "not archived for span 3" "$T/err"' "another span: 65 ($(cat "$T/err"))"
finish
