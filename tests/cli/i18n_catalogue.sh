#!/bin/sh
# Translations (issue 23), without running a report: every user-facing string literal
# of the report's sources is marked for translation (tests/i18n/unmarked.py), the
# committed po/strainwatch.pot is the build's fresh extraction, po/zh_CN.po translates
# every message of it (msgcmp) with no fuzzy or untranslated one (msgfmt --statistics)
# and its formats match (msgfmt --check), and the catalogue compiled into the build
# tree is the one the program finds.
BIN=$1
. "$(dirname "$0")/lib/harness.sh"
SRC=$(cd "$2/../.." && pwd)
BUILD=$(dirname "$BIN")
# the report's sources: the charts, the figures' data and titles, the 3-D girder's
# words, the condition's reasons, the pages' tables
FILES="src/plot/figures.c src/report/figures.c src/render/overlay.c src/render/render.c
  src/assess/condition.c src/assess/fatigue.c src/report/layout.c src/pipeline/pl_report.c"
python3 "$SRC/tests/i18n/unmarked.py" "$SRC" $FILES > "$T/unmarked" 2>&1
check '[ $? -eq 0 ]' "every user-facing string of the report marked ($(head -5 "$T/unmarked"))"
# the scan itself finds an unmarked one
mkdir -p "$T/src/tests/i18n"
printf 'void f(void) { sw_axes_label_set(ctx, ax, SW_AXIS_X, "Time (s)"); sw_fail(ctx, 1, "no data"); }\n' \
  > "$T/src/x.c"
python3 "$SRC/tests/i18n/unmarked.py" "$T/src" x.c > "$T/out" 2>&1
check '[ $? -eq 1 ] && grep -q "x.c:1: \"Time (s)\"" "$T/out" && ! grep -q "no data" "$T/out"' \
  "an unmarked axis label is found, an error message is not ($(cat "$T/out"))"

# the committed .pot is the build's extraction: the same messages
msgcat --use-first "$BUILD/po/code.pot" "$BUILD/po/assets.pot" -o "$T/fresh.pot" 2> "$T/err"
check '[ $? -eq 0 ]' "the fresh extraction reads ($(head -3 "$T/err"))"
ids() { msgcat --no-wrap --no-location --sort-output "$1" | grep '^msgid\|^msgctxt\|^msgid_plural'; }
ids "$T/fresh.pot" > "$T/fresh.ids"
ids "$SRC/po/strainwatch.pot" > "$T/committed.ids"
check 'cmp -s "$T/fresh.ids" "$T/committed.ids"' \
  "po/strainwatch.pot is up to date (cmake --build build --target pot; $(diff "$T/committed.ids" "$T/fresh.ids" | head -4 | tr '\n' ' '))"
check '[ "$(grep -c "^msgid " "$T/committed.ids")" -ge 200 ]' "the catalogue has the report's words ($(grep -c "^msgid " "$T/committed.ids") messages)"
# every message translated in zh_CN.po, none fuzzy, formats checked
msgcmp "$SRC/po/zh_CN.po" "$T/fresh.pot" > "$T/cmp" 2>&1
check '[ $? -eq 0 ]' "zh_CN.po has every message of the extraction ($(head -3 "$T/cmp"))"
msgfmt --check --statistics -o "$T/zh.mo" "$SRC/po/zh_CN.po" > "$T/stat" 2>&1
check '[ $? -eq 0 ] && grep -q "^[0-9]* translated messages\.$" "$T/stat"' \
  "zh_CN.po: all translated, no fuzzy, formats checked ($(cat "$T/stat"))"
check 'cmp -s "$T/zh.mo" "$BUILD/locale/zh_CN/LC_MESSAGES/strainwatch.mo"' "the build tree has the compiled catalogue"
# a translation whose format does not match its msgid is refused
printf 'msgid ""\nmsgstr "Content-Type: text/plain; charset=UTF-8\\n"\n\n#, c-format\nmsgid "span %%u"\nmsgstr "%%s"\n' \
  > "$T/badfmt.po"
msgfmt --check -o /dev/null "$T/badfmt.po" > /dev/null 2>&1
check '[ $? -ne 0 ]' "msgfmt --check refuses a translation with another format"
finish
