#!/bin/sh
# strainwatch report: the paged condition report of a simulated, calibrated, degraded
# period — report.pdf has its pages, metadata and embedded fonts and carries the
# assessment's condition and numbers as text; every page has a PNG that is a
# picture; SOURCE_DATE_EPOCH makes a rerun byte-identical; a department's own template
# is used; a broken template stops with 78 naming file:line; the Chinese report
# embeds a CJK font.
BIN=$1
. "$(dirname "$0")/lib/harness.sh"
"$BIN" -q simulate -o "$T/base" --period 2026-09 --passages 12 --seed 1 > /dev/null 2>&1 || bad "simulate baseline"
"$BIN" -q simulate -o "$T/dam" --period 2026-11 --passages 12 --seed 3 \
  --damage span=2,x=4.3,length=1,alpha=0.3 > /dev/null 2>&1 || bad "simulate degraded"
"$BIN" -q ingest -a "$T/a.db" "$T/base" "$T/dam" > /dev/null 2>&1 || bad "ingest"
"$BIN" -q calibrate -a "$T/a.db" --baseline 2026-09 > /dev/null 2>&1 || bad "calibrate"

export SOURCE_DATE_EPOCH=1765000000
"$BIN" -q report -a "$T/a.db" --period 2026-11 -o "$T/out" > "$T/paths" 2> "$T/err"
check '[ $? -eq 0 ]' "report exits 0 ($(head -c 300 "$T/err"))"
D="$T/out/yang-zhuang/span-2/2026-11"
P="$D/report.pdf"
check '[ -s "$P" ] && grep -qx "$P" "$T/paths"' "report.pdf written and printed"
pdfinfo "$P" > "$T/info" 2> /dev/null
pages=$(sed -n 's/^Pages: *//p' "$T/info")
check '[ "${pages:-0}" -ge 3 ]' "at least 3 pages ($pages)"
check 'grep -q "^Title: *Condition report yang-zhuang span 2, period 2026-11" "$T/info"' "Title metadata"
check 'grep -q "^Creator: *strainwatch [0-9]" "$T/info"' "Creator metadata: strainwatch VERSION"
check 'grep -q "^Page size: *595.* x 841.* (A4)" "$T/info"' "A4 portrait"
check 'grep -q "^CreationDate:.*Dec  6 05:46:40 2025" "$T/info"' "creation date from SOURCE_DATE_EPOCH"
check '[ "$(pdffonts "$P" | tail -n +3 | wc -l)" -ge 1 ] && ! pdffonts "$P" | tail -n +3 | grep -qv " yes "' \
  "every font embedded"
# the assessment's words and numbers are text in the PDF
pdftotext "$P" "$T/text.txt"
python3 - "$D/assessment.json" > "$T/want" << 'EOF'
import json, sys
s = json.load(open(sys.argv[1]))
d = s["damage"][0]
print(s["condition"]); print("%.2f Hz" % s["f1_hz"]); print(d["sensor"]); print("%.1f" % d["alpha_pct"])
EOF
while read -r w; do
  check 'grep -qF "$w" "$T/text.txt"' "the PDF text has '$w' from assessment.json"
done < "$T/want"
check 'grep -q "Condition: alert" "$T/text.txt"' "the condition light says alert"
check 'grep -q "page 1 of $pages" "$T/text.txt"' "footer: page 1 of $pages"
check 'grep -q "Strain at S" "$T/text.txt"' "charts are vector text, not pictures"
check 'grep -aq "/Title (Design code checks)" "$P" && grep -aq "/Title (Evidence)" "$P"' "a bookmark per heading"
# the fatigue section (issue 20): every detail in the table, the numbers of the governing
# one in the text, figure 11 placed
python3 - "$D/assessment.json" > "$T/want" << 'EOF'
import json, sys
f = json.load(open(sys.argv[1]))["fatigue"]
for d in f["details"]: print(d["name"])
print(f["governing"])
EOF
check '[ "$(wc -l < "$T/want")" -ge 3 ]' "the preset's span has fatigue details ($(tr '\n' ' ' < "$T/want"))"
while read -r w; do
  check 'grep -qF "$w" "$T/text.txt"' "the PDF text names fatigue detail '$w'"
done < "$T/want"
check 'grep -q "^Fatigue$" "$T/text.txt" && grep -aq "/Title (Fatigue)" "$P"' "a Fatigue section with its bookmark"
check 'grep -q "damage is negligible" "$T/text.txt" && grep -q "× 10⁻" "$T/text.txt" && grep -q "life of > 1000 years" "$T/text.txt"' \
  "the fatigue text: negligible, with the damage and the capped life"
check 'grep -q "^Figure 11. Top: the S-N diagram" "$T/text.txt" && ! grep -q "not available for this period: fatigue" "$T/text.txt"' \
  "figure 11 placed"
check 'grep -q "Cycles N" "$T/text.txt" && grep -q "S-N curve EN1992" "$T/text.txt"' "figure 11 is vector text with its curve in the legend"
# the loads section (issue 21): the weighed passages' numbers from assessment.json in the
# text and the table, figure 12 placed, the imbalance said to be not observable
python3 - "$D/assessment.json" > "$T/want" << 'EOF'
import json, sys
lo = json.load(open(sys.argv[1]))["loads"]
v = lo["heaviest_vehicles"][0]
a = lo["heaviest_axles"][0]
print("Of the period's %d passages %d were weighed" % (lo["passages"], lo["weighed"]))
print("%.2f ± %.2f" % (v["mass_t"], v["mass_u_t"]))
print("%.1f ± %.1f" % (a["load_kN"], a["load_u_kN"]))
for t in lo["types"]:
    if t["weighed"] > 1: print("%.1f ± %.1f" % (t["mean_mass_t"], t["sd_mass_t"]))
EOF
check '[ "$(wc -l < "$T/want")" -ge 4 ]' "the loads block has the weighed passages ($(tr '\n' ' ' < "$T/want"))"
while read -r w; do
  check 'grep -qF "$w" "$T/text.txt"' "the PDF text has '$w' from the loads block"
done < "$T/want"
check 'grep -q "^Loads$" "$T/text.txt" && grep -aq "/Title (Loads)" "$P"' "a Loads section with its bookmark"
check 'grep -q "^Figure 12. The period" "$T/text.txt" && ! grep -q "not available for this period: loads" "$T/text.txt"' \
  "figure 12 placed"
check 'grep -q "Train mass (t)" "$T/text.txt" && grep -q "The heaviest vehicles" "$T/text.txt"' \
  "figure 12 is vector text; the table lists the heaviest vehicles"
check 'grep -q "not observable: the data separated no bogie" "$T/text.txt"' \
  "the imbalance within a bogie is said to be not observable (every bogie joined on the preset)"
# a PNG of every page, a picture each
n=0
for i in $(seq 1 "${pages:-0}"); do
  f="$D/page-$i.png"
  if [ -s "$f" ] && [ "$(identify -format %k "$f")" -gt 20 ] && grep -qx "$f" "$T/paths"; then n=$((n + 1)); fi
done
check '[ "$n" = "$pages" ] && [ ! -e "$D/page-$((pages + 1)).png" ]' "a PNG of every page with more than 20 colours ($n of $pages)"
check '[ "$(identify -format %w "$D/page-1.png")" = 827 ]' "pages at 100 dpi by default (827 px wide)"
# the same bytes again
cp "$P" "$T/first.pdf"
"$BIN" -q report -a "$T/a.db" --period 2026-11 -o "$T/out" > /dev/null 2>&1
check 'cmp -s "$T/first.pdf" "$P"' "a rerun gives a byte-identical report.pdf"
# a department's own template, pages at another resolution
convert -size 240x60 gradient:navy-orange "$T/logo.png" 2> /dev/null || bad "make a logo"
cat > "$T/own.tmpl" << 'EOF'
# our layout
header Bridge department | {period}
logo logo.png height=12
heading 1 Span {span} of {bridge}
condition
text Frequency {f1_hz:3} Hz against {f1_baseline_hz:3} Hz.
table findings
figure girder height=0.5
EOF
"$BIN" -q report -a "$T/a.db" --period 2026-11 -o "$T/own" --template "$T/own.tmpl" --page-dpi 50 > /dev/null 2> "$T/err"
check '[ $? -eq 0 ]' "own template: exit 0 ($(head -c 200 "$T/err"))"
O="$T/own/yang-zhuang/span-2/2026-11"
f1=$(python3 -c 'import json,sys; print("%.3f" % json.load(open(sys.argv[1]))["f1_hz"])' "$O/assessment.json")
check 'pdftotext "$O/report.pdf" - | grep -q "Frequency $f1 Hz"' "own template's text with {f1_hz:3} = $f1"
check 'pdftotext "$O/report.pdf" - | grep -q "Bridge department"' "own template's header"
check '[ "$(pdfimages -list "$O/report.pdf" 2> /dev/null | tail -n +3 | wc -l)" -ge 2 ]' "the logo and the girder are images in it"
check '[ "$(pdfinfo "$O/report.pdf" | sed -n "s/^Pages: *//p")" = 1 ] && [ "$(identify -format %w "$O/page-1.png")" = 413 ]' \
  "one page, its PNG at 50 dpi"
# a broken template stops before anything is written, naming file and line
printf 'heading 1 Span {span}\n\ntext f1 = {f1_hzz}\n' > "$T/broken.tmpl"
"$BIN" -q report -a "$T/a.db" --period 2026-11 -o "$T/o2" --template "$T/broken.tmpl" > /dev/null 2> "$T/err"
check '[ $? -eq 78 ] && grep -q "broken.tmpl:3: unknown placeholder {f1_hzz}" "$T/err" && [ ! -e "$T/o2" ]' \
  "unknown placeholder: 78, file:line named, nothing written ($(cat "$T/err"))"
printf 'text ok\nfigure fig-9\n' > "$T/broken.tmpl"
"$BIN" -q report -a "$T/a.db" --period 2026-11 -o "$T/o2" --template "$T/broken.tmpl" > /dev/null 2> "$T/err"
check '[ $? -eq 78 ] && grep -q "broken.tmpl:2: unknown figure .fig-9." "$T/err"' "unknown figure: 78, named"
"$BIN" -q report -a "$T/a.db" --period 2026-11 -o "$T/o2" --template "$T/none.tmpl" > /dev/null 2> "$T/err"
check '[ $? -eq 66 ] && grep -q "none.tmpl" "$T/err"' "missing template: 66"
printf 'text ok\nlogo nologo.png\n' > "$T/broken.tmpl"
"$BIN" -q report -a "$T/a.db" --period 2026-11 -o "$T/o2" --template "$T/broken.tmpl" > /dev/null 2> "$T/err"
check '[ $? -eq 78 ] && grep -q "broken.tmpl:2: logo .*nologo.png" "$T/err" && [ ! -e "$T/o2/yang-zhuang/span-2/2026-11" ]' \
  "unreadable logo: 78, file:line named, no report folder"
"$BIN" -q report -a "$T/a.db" --period 2026-11 -o "$T/o2" --lang fr > /dev/null 2> "$T/err"
check '[ $? -eq 64 ] && grep -q -- "--lang fr" "$T/err"' "unknown language: 64"
"$BIN" -q report -a "$T/a.db" --period 2026-11 -o "$T/o2" --lang en --template "$T/own.tmpl" > /dev/null 2>&1
check '[ $? -eq 64 ]' "--lang with --template: 64"
"$BIN" -q report -a "$T/a.db" --period 2026-11 -o "$T/o2" --page-dpi 5 > /dev/null 2>&1
check '[ $? -eq 64 ]' "--page-dpi 5: 64"
# the Chinese report
# (cairo 1.16 loses 768 bytes a CJK font subset when it finishes the PDF — a few lines
# of pango_cairo show it too; under the sanitizers, SW_QUICK, this run is not leak-checked)
zh_env=
[ -n "${SW_QUICK:-}" ] && zh_env="ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
env $zh_env "$BIN" -q report -a "$T/a.db" --period 2026-11 -o "$T/zh" --lang zh-CN > /dev/null 2> "$T/err"
check '[ $? -eq 0 ]' "zh-CN report: exit 0 ($(head -c 200 "$T/err"))"
Z="$T/zh/yang-zhuang/span-2/2026-11/report.pdf"
check 'pdffonts "$Z" | grep -q "NotoSansCJK"' "zh-CN: a Noto Sans CJK font ($(pdffonts "$Z" | grep -o "NotoSansCJK[^ ]*" | head -1))"
check '! pdffonts "$Z" | tail -n +3 | grep -qv " yes "' "zh-CN: every font embedded"
check 'pdftotext "$Z" - | grep -q "状态: 警报"' "zh-CN: the condition in Chinese"
check 'pdfinfo "$Z" | grep -q "^Title:.*状态评估报告"' "zh-CN: the Chinese title"
check 'pdftotext "$Z" - | grep -q "^疲劳$" && pdftotext "$Z" - | grep -q "剩余寿命"' "zh-CN: the fatigue section and table in Chinese"
check 'pdftotext "$Z" - | grep -q "^荷载$" && pdftotext "$Z" - | grep -q "最重的车辆" && pdftotext "$Z" - | grep -q "无法识别"' \
  "zh-CN: the loads section, its table and the imbalance statement in Chinese"
# every word of the Chinese report Chinese (issue 23): its pages' text, the charts'
# words with it (vector text), has no English word outside names, identifiers and
# units (tests/i18n/english_words.py)
SRC=$(cd "$2/../.." && pwd)
pdftotext "$Z" - | python3 "$SRC/tests/i18n/english_words.py" > "$T/english" 2>&1
check '[ $? -eq 0 ]' "zh-CN: no English word in the report ($(head -5 "$T/english" | tr '\n' ' '))"
check 'pdftotext "$Z" - | grep -q "沿跨位置" && pdftotext "$Z" - | grep -q "损伤程度 [0-9.]* % 达到警报值 25 %"' \
  "zh-CN: the figures' axes and the condition's reasons in Chinese"
check 'grep -q "degradation degree [0-9.]* % reaches the alert level 25 %" "$T/zh/yang-zhuang/span-2/2026-11/assessment.json"' \
  "zh-CN: the stored assessment keeps the English reasons"
# the bridge's overview in the report's language too; its JSON keeps the English
# enumerations, each finding with its class (issue 24)
ZI="$T/zh/yang-zhuang/index.pdf"
pdftotext "$ZI" - | python3 "$SRC/tests/i18n/english_words.py" > "$T/english-index" 2>&1
check '[ $? -eq 0 ] && pdftotext "$ZI" - | grep -q "线路总览：yang-zhuang" && pdftotext "$ZI" - | grep -q "警报"' \
  "zh-CN: the overview index.pdf in Chinese, no English word ($(head -5 "$T/english-index" | tr '\n' ' '))"
check 'python3 -c "
import json, sys
s = json.load(open(sys.argv[1]))[\"spans\"]
f = [d for r in s for d in r.get(\"findings\", [])]
assert f and all(d[\"class\"] in (\"degradation\", \"possible gauge fault\", \"undecided\") for d in f), f
assert all(r[\"condition\"] in (\"good\", \"watch\", \"alert\", None) for r in s)
" "$T/zh/yang-zhuang/index.json"' "zh-CN: index.json's conditions in English, every finding with its class"
# a third language with no change of code (issue 23): a catalogue made here from the
# .pot, the English with a marker, compiled and found through STRAINWATCH_LOCALEDIR
mkdir -p "$T/locale/xx/LC_MESSAGES"
sed 's/nplurals=INTEGER; plural=EXPRESSION;/nplurals=2; plural=(n != 1);/' "$SRC/po/strainwatch.pot" |
  msgen - 2> /dev/null | msgfilter --keep-header -o "$T/xx.po" sed -e '1s/^\(.\)/‹xx›\1/' 2> "$T/err" &&
  msgfmt --check-format -o "$T/locale/xx/LC_MESSAGES/strainwatch.mo" "$T/xx.po" 2>> "$T/err"
check '[ $? -eq 0 ]' "the pseudo-language compiles ($(head -3 "$T/err"))"
STRAINWATCH_LOCALEDIR="$T/locale" env $zh_env "$BIN" -q report -a "$T/a.db" --period 2026-11 --span 2 -o "$T/xx" \
  --lang xx > /dev/null 2> "$T/err"
check '[ $? -eq 0 ]' "--lang xx: exit 0 ($(head -c 200 "$T/err"))"
X="$T/xx/yang-zhuang/span-2/2026-11/report.pdf"
check 'pdftotext "$X" - | grep -q "‹xx›Condition: ‹xx›alert" && pdftotext "$X" - | grep -q "‹xx›Time"' \
  "--lang xx: the labels and the figures' words from its catalogue"
check 'pdftotext "$X" - | grep -q "‹xx›degradation degree [0-9.]* % reaches the alert level 25 %"' \
  "--lang xx: the condition's reasons from its catalogue"
# ... and the default template's text (xx has no template of its own): every heading
# of default-en.tmpl, a paragraph, a caption, the header, the footer and the PDF's
# title, each with the marker (its placeholders filled: any text there)
pdftotext "$X" "$T/xx.txt"
grep '^heading [123] ' "$SRC/templates/default-en.tmpl" | sed 's/^heading [123] //' > "$T/xx.headings"
while IFS= read -r h; do
  pat=$(printf '%s\n' "$h" | sed 's/[].[*^$?+()|\\]/\\&/g; s/{[^}]*}/.*/g')
  grep -qE "‹xx›$pat" "$T/xx.txt" || echo "$h"
done < "$T/xx.headings" > "$T/xx.untranslated"
check '[ "$(wc -l < "$T/xx.headings")" -ge 10 ] && [ ! -s "$T/xx.untranslated" ]' \
  "--lang xx: every heading of the default template from its catalogue (untranslated: $(head -3 "$T/xx.untranslated" | tr '\n' ' '))"
check 'grep -q "‹xx›Assessed against the healthy baseline period" "$T/xx.txt" &&
       grep -q "‹xx›Figure 1. Degradation map" "$T/xx.txt" &&
       grep -q "‹xx›Condition report · yang-zhuang · span 2" "$T/xx.txt" && grep -q "‹xx›strainwatch .* · generated" "$T/xx.txt" &&
       pdfinfo "$X" | grep -q "^Title: *‹xx›Condition report yang-zhuang span 2, period 2026-11"' \
  "--lang xx: the template's paragraphs, captions, header, footer and title from its catalogue"
# the static site beside it in Chinese (issue 22)
python3 "$(dirname "$0")/lib/site_check.py" "$T/zh" zh-CN > "$T/site" 2>&1
check '[ $? -eq 0 ]' "zh-CN: the site's pages valid, lang zh-CN, links inside ($(tail -3 "$T/site"))"
check 'grep -q "警报" "$T/zh/index.html" && grep -q "规范检查" "$T/zh/yang-zhuang/span-2/2026-11/index.html"' \
  "zh-CN: the site's words in Chinese"
check 'grep -q "‹xx›Code checks" "$T/xx/yang-zhuang/span-2/2026-11/index.html" &&
       grep -q "lang=\"xx\"" "$T/xx/index.html"' "--lang xx: the site's own words from its catalogue too"
finish
