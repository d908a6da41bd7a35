#!/bin/sh
# A railway line run with an archive per span: one process against shards run one
# after the other (the same bytes), shards from a Slurm array's environment, a
# failed span named with its shard and repaired by rerunning that shard alone,
# records that belong to no span rejected exactly once, bad requests.
BIN=$1
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
. "$(dirname "$0")/lib/harness.sh"
export SOURCE_DATE_EPOCH=1765000000
NB=2
NS=2
P=4
[ "${SW_QUICK:-0}" = 1 ] && P=3
make_line "$T/l" $NB $NS
simulate_line "$T/l" "$T/in" $NB $P
check '[ $? -eq 0 ]' "records simulated"
# a record of no bridge of the line, one of viaduct-1 in viaduct-2's folder (the
# inbox root), an unreadable one: each rejected by exactly one span's archive
sed 's/^# bridge: viaduct-1$/# bridge: nowhere-bridge/; s/^# passage: /# passage: x/' \
  "$(ls "$T"/in/viaduct-1/*.csv | head -1)" > "$T/in/stray.csv"
cp "$(ls "$T"/in/viaduct-1/*span1*.csv | sed -n 2p)" "$T/in/misfiled.csv"
printf 'not a record\n' > "$T/in/viaduct-1/garbage.csv"

# one process, the whole line
"$BIN" --progress=never run --line "$T/l/line.yaml" -a "$T/a1" --inbox "$T/in" -o "$T/o1" > "$T/p1" 2> "$T/e1"
check '[ $? -eq 1 ]' "whole line: exit 1 for the rejected records ($(tail -c 400 "$T/e1"))"
check 'grep -q "8 span period(s) due, 8 reported, 0 waiting for a calibration, 0 failed" "$T/e1"' \
  "whole line: $(grep "span period(s) due" "$T/e1")"
for b in 1 2; do for s in 1 2; do
  check '[ -f "$T/a1/viaduct-$b/span-$s.sqlite" ] && [ -f "$T/o1/viaduct-$b/span-$s/2026-11/report.pdf" ]' \
    "an archive and a report of viaduct-$b span $s"
  n=$(sqlite3 "$T/a1/viaduct-$b/span-$s.sqlite" "select count(*) from passages where bridge = 'viaduct-$b' and span = $s")
  m=$(sqlite3 "$T/a1/viaduct-$b/span-$s.sqlite" "select count(*) from passages")
  check '[ "$n" -eq $((2 * P)) ] && [ "$m" -eq "$n" ]' "viaduct-$b span $s archive holds its $((2 * P)) passages only ($n of $m)"
  c=$(sqlite3 "$T/a1/viaduct-$b/span-$s.sqlite" "select count(*) from calibrations where baseline = '2026-10'")
  check '[ "$c" -eq 1 ]' "viaduct-$b span $s calibrated against the configured baseline"
done; done
rej=$(for f in "$T"/a1/*/*.sqlite; do sqlite3 "$f" "select path from rejections"; done | sort)
check '[ "$(echo "$rej" | grep -c stray.csv)" -eq 1 ] && [ "$(echo "$rej" | grep -c misfiled.csv)" -eq 1 ] &&
       [ "$(echo "$rej" | grep -c garbage.csv)" -eq 1 ] && [ "$(echo "$rej" | wc -l)" -eq 3 ]' \
  "each stray record rejected once over the line: $(echo $rej)"
check 'grep -q "misfiled.csv: a record of bridge viaduct-1, span 1 outside that bridge.s inbox folder" "$T/e1"' \
  "a misfiled record: named with its bridge's folder"
check 'grep -q "stray.csv: bridge .nowhere-bridge., span 1 is not a span with sensors of line test-line" "$T/e1"' \
  "a record of no bridge of the line: named"
check '[ -f "$T/o1/index.pdf" ] && [ -f "$T/o1/viaduct-1/index.json" ] &&
       [ "$(python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(d[\"line\"], len(d[\"spans\"]), *sorted(set(s[\"condition\"] for s in d[\"spans\"])))" "$T/o1/index.json")" = "test-line 4 good" ]' \
  "the line overview lists 4 good spans: $(head -c 300 "$T/o1/index.json")"
check 'pdftotext "$T/o1/index.pdf" - | grep -q "Line overview: test-line"' "the line overview PDF"
# the static site of the line (issue 22): every page valid, its links inside the
# folder, every span-period within three clicks of index.html
SITE_CHECK="$ROOT/tests/cli/lib/site_check.py"
site_files() { find "$1" \( -name '*.html' -o -name '*.svg' -o -name site.css \) -exec stat -c '%n %y' {} + | sort; }
python3 "$SITE_CHECK" "$T/o1" en > "$T/site1" 2>&1
check '[ $? -eq 0 ] && grep -q "^site_check: 8 span-period(s), 0 problem" "$T/site1"' "the line's site: $(tail -4 "$T/site1")"
check '[ "$(grep -c "^<tr><td><a href=\"viaduct-" "$T/o1/index.html")" -eq 4 ] && grep -q "<title>test-line</title>" "$T/o1/index.html"' \
  "the line's index.html: a row for each of the 4 spans"
site_files "$T/o1" > "$T/m1"
# a second run: nothing new, nothing written
"$BIN" --progress=never run --line "$T/l/line.yaml" -a "$T/a1" --inbox "$T/in" -o "$T/o1" > "$T/p1b" 2> "$T/e1b"
check 'grep -q "0 span period(s) due" "$T/e1b" && ! grep -q span- "$T/p1b"' "a second run reports nothing again"
site_files "$T/o1" > "$T/m1b"
check 'diff "$T/m1" "$T/m1b" > /dev/null && ! grep -q "\.html$" "$T/p1b"' "and leaves every page of the site as it was (mtimes kept)"
# the spans' caches: one a span; a page deleted or a cache damaged makes the span be
# read again, the page back as it was, nothing else written
check '[ "$(find "$T/o1" -name .site-cache | wc -l)" -eq 4 ]' "a cache in each of the 4 span folders"
cp "$T/o1/viaduct-1/span-2/2026-11/index.html" "$T/page-before"
rm "$T/o1/viaduct-1/span-2/2026-11/index.html"
printf 'strainwatch-site-cache 1 0000\ngarbage\n' > "$T/o1/viaduct-2/span-1/.site-cache"
"$BIN" index --line "$T/l/line.yaml" -a "$T/a1" -o "$T/o1" > "$T/p1c" 2> "$T/e1c"
check '[ $? -eq 0 ] && cmp -s "$T/page-before" "$T/o1/viaduct-1/span-2/2026-11/index.html" &&
       [ "$(grep -c "\.html$" "$T/p1c")" -eq 1 ]' "a deleted page is written again, alone ($(cat "$T/p1c" "$T/e1c" | head -5))"
check 'head -1 "$T/o1/viaduct-2/span-1/.site-cache" | grep -q "^strainwatch-site-cache 3 [0-9a-f]\{16\}$"' \
  "a damaged cache is replaced"
# one span-period's reasons changed (markup in them): only its page, its span's and the
# line's are rewritten, the text escaped; then a bridge folder named with <&" and '
cp -a "$T/o1" "$T/o6"
python3 - "$T/o6/viaduct-1/span-1/2026-11/assessment.json" << 'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d["condition_reasons"] = "a <b>&\"c' d"
json.dump(d, open(sys.argv[1], "w"))
PY
site_files "$T/o6" > "$T/m6"
"$BIN" index --line "$T/l/line.yaml" -a "$T/a1" -o "$T/o6" > "$T/p6" 2> "$T/e6"
site_files "$T/o6" > "$T/m6b"
changed=$(diff "$T/m6" "$T/m6b" | grep '^>' | sed "s|^> $T/o6/||; s| .*||" | sort | tr '\n' ' ')
check '[ "$changed" = "index.html viaduct-1/span-1/2026-11/index.html viaduct-1/span-1/index.html " ]' \
  "one span-period changed: its page, its span's and the line's rewritten, no other ($changed)"
check 'grep -q "a &lt;b&gt;&amp;&quot;c&#39; d" "$T/o6/index.html" && ! grep -q "<b>&" "$T/o6/index.html" &&
       grep -q "a &lt;b&gt;&amp;&quot;c&#39; d" "$T/o6/viaduct-1/span-1/2026-11/index.html"' "the reasons escaped"
mv "$T/o6/viaduct-2" "$T/o6/via<&\"'duct"
"$BIN" index --line "$T/l/line.yaml" -a "$T/a1" -o "$T/o6" > /dev/null 2> "$T/e6"
python3 "$SITE_CHECK" "$T/o6" en > "$T/site6" 2>&1
check '[ $? -eq 0 ] && grep -q "^site_check: 8 span-period(s), 0 problem" "$T/site6"' \
  "a bridge folder named with <&\"': its pages valid and reached ($(tail -4 "$T/site6"))"
check 'grep -q "href=\"via%3C%26%22%27duct/index.html\">via&lt;&amp;&quot;&#39;duct</a>" "$T/o6/index.html"' \
  "its name escaped in the text, percent-encoded in the links"
# the line's site in Chinese (issue 23: index --lang, the site's words and the
# template's labels in the report's language)
"$BIN" -q index --line "$T/l/line.yaml" -a "$T/a1" -o "$T/o6" --lang zh-CN > /dev/null 2> "$T/e6"
check '[ $? -eq 0 ] && grep -q "lang=\"zh-CN\"" "$T/o6/index.html"' "index --lang zh-CN: the site in Chinese ($(head -c 200 "$T/e6"))"
"$BIN" -q index --line "$T/l/line.yaml" -a "$T/a1" -o "$T/o6" --lang tlh > /dev/null 2> "$T/e6"
check '[ $? -eq 64 ] && grep -q -- "--lang tlh" "$T/e6"' "index --lang with no catalogue: 64"
rm -rf "$T/o6"

# the same line in three shards, one after the other, then the overview (the
# release build; the sanitizer build runs two shards from the environment below)
if [ "${SW_QUICK:-0}" != 1 ]; then
for i in 1 2 3; do
  "$BIN" --progress=never run --line "$T/l/line.yaml" -a "$T/a2" --inbox "$T/in" -o "$T/o2" --shard $i/3 > "$T/p2" 2> "$T/e2-$i"
  echo $? > "$T/rc2-$i"
done
check '[ ! -e "$T/o2/index.json" ]' "shards leave the overviews to 'index'"
"$BIN" index --line "$T/l/line.yaml" -a "$T/a2" -o "$T/o2" > "$T/pi" 2> "$T/ei"
check '[ $? -eq 0 ] && grep -q "/index.pdf$" "$T/pi"' "index: exit 0 ($(cat "$T/ei"))"
# (the night's summaries say what each process did: not compared)
check 'diff -r -x .site-cache -x "run-summary*.json" "$T/o1" "$T/o2" > "$T/d12"' "three shards give the same bytes as one process: $(head -5 "$T/d12" 2> /dev/null)"
check 'grep -q "shard 2/3: 1 of 4 span(s)" "$T/e2-2" && grep -q "shard 1/3: 2 of 4 span(s)" "$T/e2-1"' \
  "round robin: shard 1 gets two spans, shard 2 one"
fi
# a Slurm array task's environment picks the same share
SLURM_ARRAY_TASK_ID=11 SLURM_ARRAY_TASK_MIN=10 SLURM_ARRAY_TASK_COUNT=3 SLURM_CPUS_PER_TASK=2 \
  "$BIN" --progress=never run --line "$T/l/line.yaml" -a "$T/a2" --inbox "$T/in" -o "$T/o2" > /dev/null 2> "$T/e3"
check 'grep -q "shard 2/3: 1 of 4 span(s), 2 thread(s)" "$T/e3"' "SLURM_ARRAY_TASK_ID 11 of 10..12: shard 2/3, SLURM_CPUS_PER_TASK threads"
SLURM_ARRAY_TASK_ID=12 SLURM_ARRAY_TASK_MIN=10 SLURM_ARRAY_TASK_MAX=12 \
  "$BIN" --progress=never run --line "$T/l/line.yaml" -a "$T/a2" --inbox "$T/in" -o "$T/o2" > /dev/null 2> "$T/e3"
check 'grep -q "shard 3/3: 1 of 4 span(s), 1 thread(s)" "$T/e3"' "MIN/MAX without COUNT: shard 3/3, one thread"
SLURM_ARRAY_TASK_ID=7 "$BIN" run --line "$T/l/line.yaml" -a "$T/a2" --inbox "$T/in" -o "$T/o2" > /dev/null 2> "$T/e3"
check '[ $? -eq 64 ] && grep -q "SLURM_ARRAY_TASK_ID=7 without SLURM_ARRAY_TASK_COUNT" "$T/e3"' "an array id alone: 64, explained"

# a span that fails: named with its shard, the others done; rerunning that shard
# repairs it (the release build; the sanitizer build has seen these paths above)
if [ "${SW_QUICK:-0}" != 1 ]; then
mkdir -p "$T/o3/viaduct-2"
: > "$T/o3/viaduct-2/span-1" # a file where the span's report folder goes
for i in 1 2 3; do
  "$BIN" --progress=never run --line "$T/l/line.yaml" -a "$T/a3" --inbox "$T/in" -o "$T/o3" --shard $i/3 > /dev/null 2> "$T/e4-$i"
  echo $? > "$T/rc4-$i"
done
# units in line order: viaduct-1 span 1, 2, viaduct-2 span 1, 2: viaduct-2 span 1 is in shard 3
check '[ "$(cat "$T/rc4-3")" -eq 73 ] && grep -q "FAILED bridge viaduct-2 span 1 (exit 73): rerun with --shard 3/3" "$T/e4-3"' \
  "the failed span's shard exits 73 naming the span and the shard: $(grep FAILED "$T/e4-3")"
check '[ "$(cat "$T/rc4-2")" -le 1 ] && [ -f "$T/o3/viaduct-1/span-2/2026-11/report.pdf" ]' "the other shards are done"
rm "$T/o3/viaduct-2/span-1"
"$BIN" --progress=never run --line "$T/l/line.yaml" -a "$T/a3" --inbox "$T/in" -o "$T/o3" --shard 3/3 > /dev/null 2> "$T/e5"
check '[ $? -le 1 ] && grep -q "2 span period(s) due, 2 reported" "$T/e5"' "rerunning shard 3 alone: $(grep "span period(s) due" "$T/e5")"
"$BIN" index --line "$T/l/line.yaml" -a "$T/a3" -o "$T/o3" > /dev/null 2>&1
check 'diff -r -x .site-cache -x "run-summary*.json" "$T/o1" "$T/o3" > "$T/d13"' "after the repair the line's reports equal the one-process run: $(head -5 "$T/d13" 2> /dev/null)"

fi

# an overview before any span is assessed lists every span as not assessed
mkdir -p "$T/empty"
"$BIN" index --line "$ROOT/examples/slurm/line.yaml" -a "$T/empty" -o "$T/o4" > /dev/null 2> "$T/e6"
check '[ $? -eq 0 ] && [ "$(python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(len(d[\"spans\"]), set(s[\"condition\"] for s in d[\"spans\"]))" "$T/o4/index.json")" = "8 {None}" ]' \
  "examples/slurm/line.yaml: 8 spans, none assessed yet ($(cat "$T/e6"))"
check '[ "$(grep -c "^<tr><td>.*not assessed yet" "$T/o4/index.html")" -eq 8 ] && python3 "$SITE_CHECK" "$T/o4" en > /dev/null' \
  "and its site's index.html lists the 8 as not assessed yet"

# bad requests
"$BIN" run --line "$T/l/line.yaml" -a "$T/a2" --inbox "$T/in" -o "$T/o2" --shard 4/3 2> "$T/e"
check '[ $? -eq 64 ] && grep -q "expected I/N with 1 <= I <= N" "$T/e"' "--shard 4/3: 64"
"$BIN" run --line "$T/l/line.yaml" -a "$T/a2" --inbox "$T/in" -o "$T/o2" --shard x 2> "$T/e"
check '[ $? -eq 64 ]' "--shard x: 64"
"$BIN" run -a "$T/a.db" --inbox "$T/in" -o "$T/o2" --shard 1/2 2> "$T/e"
check '[ $? -eq 64 ] && grep -q "needs --line" "$T/e"' "--shard without --line: 64"
printf 'line:\n  name: two\n  bridges:\n    - {config: bridge-1.yaml}\n    - {config: bridge-1.yaml}\n' > "$T/l/dup.yaml"
"$BIN" index --line "$T/l/dup.yaml" -a "$T/a2" -o "$T/o5" 2> "$T/e"
check '[ $? -eq 78 ] && grep -q "dup.yaml:5:.*viaduct-1. is in the line twice" "$T/e"' "a bridge twice: 78, located ($(cat "$T/e"))"
printf 'line:\n  name: l\n  bridges:\n    - {config: nothere.yaml}\n' > "$T/l/missing.yaml"
"$BIN" index --line "$T/l/missing.yaml" -a "$T/a2" -o "$T/o5" 2> "$T/e"
check '[ $? -eq 66 ] && grep -q "missing.yaml:4:.*nothere.yaml" "$T/e"' "a missing bridge configuration: 66, located"
printf 'line:\n  name: l\n  bridges:\n    - {config: bridge-1.yaml, inbox: ../elsewhere}\n' > "$T/l/escape.yaml"
"$BIN" index --line "$T/l/escape.yaml" -a "$T/a2" -o "$T/o5" 2> "$T/e"
check '[ $? -eq 78 ] && grep -q "inbox" "$T/e"' "an inbox folder outside the inbox: 78"
"$BIN" index --line "$T/l/line.yaml" -a "$T/nowhere" -o "$T/o5" 2> "$T/e"
check '[ $? -eq 66 ]' "index on a missing archive folder: 66"
finish
