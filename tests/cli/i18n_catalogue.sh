#!/bin/sh
# Translations (issue 23), without running a report: every user-facing string literal
# of the report's and the site's sources is marked for translation, and every message
# and --help text of the program (tests/i18n/unmarked.py, --messages), the committed
# po/strainwatch.pot is the build's fresh extraction, po/zh_CN.po translates every
# message of it (msgcmp) with no fuzzy or untranslated one (msgfmt --statistics) and
# its formats match (msgfmt --check), the catalogue compiled into the build tree is
# the one the program finds, and the program's messages on stderr and its --help
# follow LANGUAGE: Chinese with LANGUAGE=zh_CN (on a bare Debian, no locale generated:
# LC_ALL=C.UTF-8), each the catalogue's translation (read here by gettext(1)), with
# the same exit codes as in English.
BIN=$1
. "$(dirname "$0")/lib/harness.sh"
SRC=$(cd "$2/../.." && pwd)
BUILD=$(dirname "$BIN")
# the report's sources: the charts, the figures' data and titles, the 3-D girder's
# words, the condition's reasons, the pages' tables; the site's pages; the overviews
FILES="src/plot/figures.c src/report/figures.c src/render/overlay.c src/render/render.c
  src/assess/condition.c src/assess/fatigue.c src/report/layout.c src/pipeline/pl_report.c
  src/report/site.c src/report/site_pages.c src/report/site_cache.c src/report/index.c"
python3 "$SRC/tests/i18n/unmarked.py" "$SRC" $FILES > "$T/unmarked" 2>&1
check '[ $? -eq 0 ]' "every user-facing string of the report and the site marked ($(head -5 "$T/unmarked"))"
# the program's messages and --help texts, in every source
ALL=$(cd "$SRC" && find src -name '*.c' -o -name '*.h' | sort)
python3 "$SRC/tests/i18n/unmarked.py" --messages "$SRC" $ALL > "$T/unmarked" 2>&1
check '[ $? -eq 0 ]' "every message and --help text marked ($(head -5 "$T/unmarked"))"

# the scan itself finds an unmarked one
mkdir -p "$T/src/tests/i18n" "$T/src/src/report" "$T/src/cmake"
printf 'void f(void) { sw_axes_label_set(ctx, ax, SW_AXIS_X, "Time (s)"); sw_fail(ctx, 1, "no data"); }\n' \
  > "$T/src/x.c"
python3 "$SRC/tests/i18n/unmarked.py" "$T/src" x.c > "$T/out" 2>&1
check '[ $? -eq 1 ] && grep -q "x.c:1: \"Time (s)\"" "$T/out" && ! grep -q "no data" "$T/out"' \
  "an unmarked axis label is found, an error message is not ($(cat "$T/out"))"
# ... an English sentence among the site's HTML and CSS, which the allow-list passes
cp "$SRC/tests/i18n/allow.txt" "$T/src/tests/i18n/"
cat > "$T/src/src/report/site.c" << 'C'
void f(rp_buf_t *b) { rp_puts(b, "<li><a href=\""); rp_puts(b, "td.n{text-align:right}\n");
  rp_puts(b, "Spans on watch"); }
C
python3 "$SRC/tests/i18n/unmarked.py" "$T/src" src/report/site.c > "$T/out" 2>&1
check '[ $? -eq 1 ] && grep -q "site.c:2: \"Spans on watch\"" "$T/out" && [ "$(grep -c "is not marked" "$T/out")" -eq 1 ]' \
  "an unmarked sentence of the site is found, its HTML and CSS are not ($(cat "$T/out"))"
# ... and of the messages: an English word filled into a message, an untranslated
# help text, a format xgettext cannot see, a printf-like function that is no keyword
# of the build (the marked ones beside them are not found)
cp "$SRC/cmake/SwI18n.cmake" "$T/src/cmake/"
cat > "$T/src/y.c" << 'C'
static sw_status_t whine(sw_ctx_t *ctx, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
int g(sw_ctx_t *ctx, const char *m) {
  printf(sw_msg("usage: strainwatch y\n"));
  printf("usage: strainwatch z\n");
  sw_fail(ctx, SW_EDATA, "record shorter than a passage at its %s", "start");
  sw_fail(ctx, SW_EDATA, "record shorter than a passage at its %s", sw_msg("end"));
  sw_fail(ctx, SW_EDATA, m);
  return cli_usage_error(g, "report", "--dpi %s: expected 50 to 600", "x");
}
C
python3 "$SRC/tests/i18n/unmarked.py" --messages "$T/src" y.c > "$T/out" 2>&1
check '[ $? -eq 1 ] && grep -q "^y.c:1: whine: a printf format at argument 2" "$T/out" &&
       grep -q "^y.c:4: \"usage: strainwatch z" "$T/out" && grep -q "^y.c:5: \"start\" is a piece" "$T/out" &&
       grep -q "^y.c:7: sw_fail: the format .m. is not a literal" "$T/out" && [ "$(grep -c "^y.c" "$T/out")" -eq 4 ]' \
  "an unmarked piece, help text, format and format function are found, the marked ones not ($(cat "$T/out"))"

# the committed .pot is the build's extraction: the same messages
msgcat --use-first "$BUILD/po/code.pot" "$BUILD/po/assets.pot" -o "$T/fresh.pot" 2> "$T/err"
check '[ $? -eq 0 ]' "the fresh extraction reads ($(head -3 "$T/err"))"
ids() { msgcat --no-wrap --no-location --sort-output "$1" | grep '^msgid\|^msgctxt\|^msgid_plural'; }
ids "$T/fresh.pot" > "$T/fresh.ids"
ids "$SRC/po/strainwatch.pot" > "$T/committed.ids"
check 'cmp -s "$T/fresh.ids" "$T/committed.ids"' \
  "po/strainwatch.pot is up to date (cmake --build build --target pot; $(diff "$T/committed.ids" "$T/fresh.ids" | head -4 | tr '\n' ' '))"
check '[ "$(grep -c "^msgid " "$T/committed.ids")" -ge 1300 ]' \
  "the catalogue has the report's words, the messages and the help ($(grep -c "^msgid " "$T/committed.ids") messages)"
# the default template's headings among them (a language without a template of its
# own translates them from its catalogue)
grep '^heading [123] ' "$SRC/templates/default-en.tmpl" | sed 's/^heading [123] //' > "$T/headings"
while IFS= read -r h; do
  grep -qxF "msgid \"$h\"" "$T/committed.ids" || echo "$h"
done < "$T/headings" > "$T/missing"
check '[ -s "$T/headings" ] && [ ! -s "$T/missing" ]' \
  "every heading of default-en.tmpl is in the catalogue ($(head -3 "$T/missing" | tr '\n' ' '))"
# every message translated in zh_CN.po, none fuzzy, formats checked
msgcmp "$SRC/po/zh_CN.po" "$T/fresh.pot" > "$T/cmp" 2>&1
check '[ $? -eq 0 ]' "zh_CN.po has every message of the extraction ($(head -3 "$T/cmp"))"
msgfmt --check --statistics -o "$T/zh.mo" "$SRC/po/zh_CN.po" > "$T/stat" 2>&1
check '[ $? -eq 0 ] && grep -q "^[0-9]* translated messages\.$" "$T/stat"' \
  "zh_CN.po: all translated, no fuzzy, formats checked ($(cat "$T/stat"))"
check 'cmp -s "$T/zh.mo" "$BUILD/locale/zh_CN/LC_MESSAGES/strainwatch.mo"' "the build tree has the compiled catalogue"

# the messages on stderr and --help in the user's language (LANGUAGE), each the
# catalogue's translation as gettext(1) reads it from the build tree, the exit codes
# the same; English first (the harness's LANGUAGE=en: no catalogue, the msgids)
zh() { LANGUAGE=zh_CN LC_ALL=C.UTF-8 "$@"; }
tr_of() { TEXTDOMAINDIR="$BUILD/locale" LANGUAGE=zh_CN LC_ALL=C.UTF-8 gettext -d strainwatch -- "$1"; }
"$BIN" report --bogus > /dev/null 2> "$T/en.err"
en_rc=$?
zh "$BIN" report --bogus > /dev/null 2> "$T/zh.err"
zh_rc=$?
printf "strainwatch report: $(tr_of "unknown option '%s'")\n" --bogus > "$T/zh.want"
check '[ $en_rc -eq 64 ] && [ $zh_rc -eq 64 ] && head -1 "$T/zh.err" | cmp -s - "$T/zh.want" &&
       grep -q "^strainwatch report: unknown option .--bogus.$" "$T/en.err" && ! grep -q "unknown option" "$T/zh.err"' \
  "an unknown option: the Chinese message, exit 64 ($en_rc, $zh_rc: $(cat "$T/zh.err"))"
# a configuration error: the English message's parts filled into the Chinese one
printf 'bridge:\n  name: x\n  spanz: 3\n' > "$T/bad.yaml"
"$BIN" modes -c "$T/bad.yaml" > /dev/null 2> "$T/en.err"
en_rc=$?
zh "$BIN" modes -c "$T/bad.yaml" > /dev/null 2> "$T/zh.err"
zh_rc=$?
where=$(sed -n "s/^strainwatch: error: \(.*\): unknown key 'spanz', expected one of: .*/\1/p" "$T/en.err")
keys=$(sed -n "s/^strainwatch: error: .*: unknown key 'spanz', expected one of: \(.*\)/\1/p" "$T/en.err")
msg=$(printf "$(tr_of "%s: unknown key '%s', expected one of: %s")" "$where" spanz "$keys")
nl='
'
printf "$(tr_of "strainwatch: error: %s$nl")\n" "$msg" > "$T/zh.want"
check '[ $en_rc -eq 78 ] && [ $zh_rc -eq 78 ] && [ -n "$keys" ] && cmp -s "$T/zh.err" "$T/zh.want" &&
       ! grep -q "unknown key" "$T/zh.err"' \
  "a configuration error: the Chinese message, exit 78 ($en_rc, $zh_rc: $(diff "$T/zh.want" "$T/zh.err"))"
# every command's --help: the English text is the msgid, the Chinese the catalogue's
for c in modes simulate ingest report run index trains config; do
  { "$BIN" $c --help; echo x; } > "$T/en.help"
  { zh "$BIN" $c --help; echo x; } > "$T/zh.help"
  en=$(cat "$T/en.help")
  { tr_of "${en%x}"; echo x; } > "$T/zh.want"
  check 'cmp -s "$T/zh.help" "$T/zh.want" && ! cmp -s "$T/zh.help" "$T/en.help" && grep -q "^usage: strainwatch $c" "$T/zh.help"' \
    "$c --help in Chinese, the catalogue's ($(diff "$T/zh.want" "$T/zh.help" | head -3 | tr '\n' ' '))"
done
# the help texts with a % or a value in them (printf fills them): Chinese, none of the
# English description's lines left
for c in demo assess calibrate passages; do
  "$BIN" $c --help | sed -n '3,$p' > "$T/en.help"
  zh "$BIN" $c --help > "$T/zh.help"
  check '[ $? -eq 0 ] && grep -q "^usage: strainwatch $c" "$T/zh.help" && [ -s "$T/en.help" ] &&
         ! grep -qxFf "$T/en.help" "$T/zh.help" && [ "$(grep -c "的" "$T/zh.help")" -ge 3 ]' \
    "$c --help in Chinese ($(head -4 "$T/zh.help" | tr '\n' ' '))"
done
zh "$BIN" --help > "$T/zh.help"
check '[ $? -eq 0 ] && grep -q "命令：" "$T/zh.help" && grep -q "退出码" "$T/zh.help" && ! grep -q "exit codes" "$T/zh.help"' \
  "strainwatch --help in Chinese"

# a translation whose format does not match its msgid is refused
printf 'msgid ""\nmsgstr "Content-Type: text/plain; charset=UTF-8\\n"\n\n#, c-format\nmsgid "span %%u"\nmsgstr "%%s"\n' \
  > "$T/badfmt.po"
msgfmt --check -o /dev/null "$T/badfmt.po" > /dev/null 2>&1
check '[ $? -ne 0 ]' "msgfmt --check refuses a translation with another format"
finish
