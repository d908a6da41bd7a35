#!/usr/bin/env python3
"""The user-facing string literals that are not marked for translation (issue 23).

usage: unmarked.py SOURCE_DIR FILE...             the report's words
       unmarked.py --messages SOURCE_DIR FILE...  the program's messages and --help

A literal is user-facing when, with its Pango markup, printf conversions, units and
symbols taken out, a word of two or more letters is left. The reviewed exceptions
are tests/i18n/allow.txt's (FILE<TAB>LITERAL, or FILE<TAB>re:REGEX for a family of
HTML, JavaScript or CSS literals). Prints FILE:LINE: "..." for each and exits 1
when there is one.

The report's words: a literal is marked when it is the argument of sw_tr, sw_trc,
sw_trn, SW_N_ or SW_NC_. Literals inside the program's messages (sw_fail, sw_log:
checked by --messages), JSON keys and comparisons are left alone.

The program's messages (--messages): the keywords xgettext extracts are read from
cmake/SwI18n.cmake (--keyword=NAME:ARG), so the check follows the build. A literal
is marked when it lies in the argument a keyword takes its message from (the format
of sw_fail, sw_log, cli_usage_error and the modules' wrappers, anything in sw_msg or
SW_N_). Unmarked, and reported:
  - a piece of a message: a literal with words passed to a message function
    (sw_fail, sw_log, ...) as another argument than its format ("%s" filled with an
    English word), unless it is wrapped in sw_msg;
  - the format of printf (the --help texts and the results on stdout) or of
    fprintf(stderr, ...) (progress and notes) not in sw_msg;
  - a message function whose format is not a literal (xgettext cannot see it; a
    wrapper forwarding its own `fmt` is fine);
  - a function declared with __attribute__((format(printf, N, ...))) that is no
    keyword of the build at argument N (its messages would not be extracted), unless
    it formats no message (FORMATTERS).
"""
import re
import sys

UNITS = r"\b(Hz|mm|MPa|kN|kg|m/s|km/h|µε|degC|t|m|s|z|x|y|N|D|E|r|f|d|w|S|L|T|sd|u|SN)\b"
CALLS_SKIPPED = ("sw_fail", "sw_log", "sw_fail_prefix", "json_object_get", "json_object_set_new",
                 "json_object_set", "json_str", "json_num", "jnum_or", "strcmp", "strncmp", "num",
                 "figure_begin", "json_pack", "json_real", "json_integer", "figure_done", "strstr",
                 "value_u", "estimate_text", "change_cell", "json_string", "word_is", "json_array_get",
                 "sw_assessment_get", "write_chart", "history_figure", "sw_ctx_init", "fopen",
                 "fig_field", "sw_asset_find", "pango_language_from_string", "cairo_pdf_surface_set_metadata",
                 "jnum", "jstr", "sw_msg")
MARKERS = ("sw_tr", "sw_trc", "sw_trn", "SW_N_", "SW_NC_", "sw_msg")
# functions with a printf format that is not a message to translate: the site's and
# the report's own buffers (their formats are HTML or come from sw_tr), snprintf
FORMATTERS = ("rp_printf", "rp_pathf", "reason")
# the functions whose format goes out as a message, their format's argument (besides
# the keywords of the build): the --help texts, the results and the notes
PRINTERS = {"printf": 1}
LIT = re.compile(r'"(?:[^"\\\n]|\\.)*"')


def words(s):
    s = re.sub(r"<[^>]*>", " ", s)
    s = re.sub(r"%[-+ #0-9.*$]*(zu|ll[dux]|l[dux]|j[ud]|[dufgsexXc%])", " ", s)
    s = re.sub(r"\\[nt\"\\r]", " ", s)
    s = re.sub(r"&[a-z]+;", " ", s)
    s = re.sub(UNITS, " ", s)
    return re.findall(r"[A-Za-z]{2,}", s)


def strip_comments(src):
    out = []
    i, n = 0, len(src)
    while i < n:
        if src.startswith("/*", i):
            j = src.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", src[i:j]))
            i = j
        elif src.startswith("//", i):
            j = src.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif src[i] == '"':
            m = LIT.match(src, i)
            j = m.end() if m else i + 1
            out.append(src[i:j])
            i = j
        elif src[i] == "'":
            m = re.compile(r"'(?:[^'\\\n]|\\.)*'").match(src, i)
            j = m.end() if m else i + 1
            out.append(" " * (j - i))
            i = j
        else:
            out.append(src[i])
            i += 1
    return "".join(out)


def enclosing(src, pos):
    """the calls whose parentheses enclose pos, innermost first: (name, argument
    index from 1, position of the opening parenthesis)"""
    calls, depth, commas = [], 0, 0
    i = pos - 1
    while i >= 0:
        c = src[i]
        if c in ")]":
            depth += 1
        elif c in "([":
            if depth == 0:
                if c == "(":
                    m = re.search(r"([A-Za-z_][A-Za-z_0-9]*)\s*$", src[:i])
                    calls.append((m.group(1) if m else "", commas + 1, i))
                commas = 0
            else:
                depth -= 1
        elif c == "," and depth == 0:
            commas += 1
        elif c in ";{}" and depth == 0:
            break
        i -= 1
    return calls


def enclosing_calls(src, pos):
    return [name for name, _, _ in enclosing(src, pos)]


def nth_arg(src, open_paren, n=1):
    """the text of argument n (from 1) of the call opened at open_paren, or None when
    the call has fewer"""
    depth, arg, i, start = 0, 1, open_paren + 1, open_paren + 1
    while i < len(src):
        c = src[i]
        if c in "([":
            depth += 1
        elif c in ")]":
            if depth == 0:
                break
            depth -= 1
        elif c == "," and depth == 0:
            if arg == n:
                break
            arg, start = arg + 1, i + 1
        i += 1
    return src[start:i].strip() if arg == n else None


def read_allow(root):
    exact, patterns = set(), []
    try:
        with open(f"{root}/tests/i18n/allow.txt", encoding="utf-8") as f:
            for line in f:
                line = line.rstrip("\n")
                if line and not line.startswith("#") and "\t" in line:
                    fn, lit = line.split("\t", 1)
                    if lit.startswith("re:"):
                        patterns.append((fn, re.compile(lit[3:])))
                    else:
                        exact.add((fn, lit))
    except FileNotFoundError:
        pass
    return exact, patterns


def allowed(allow, rel, lit):
    exact, patterns = allow
    return (rel, lit) in exact or any(fn == rel and p.search(lit) for fn, p in patterns)


def identifier_or_path(lit):
    # identifiers: field names, JSON keys (snake_case), a configuration's paths
    # ("dialects[%u].columns[%u].index"); file names and paths ("%s/report.pdf",
    # "fig-7-calibration-%s"), environment variables
    return bool(re.fullmatch(r"[a-z][a-z0-9]*(_[A-Za-z0-9]+)+", lit) or
                re.fullmatch(r"[a-z][A-Za-z0-9_]*(\[%u\])?((\.([A-Za-z_][A-Za-z0-9_]*|%s)|\[%u\]))+", lit) or
                re.search(r"(^|/|%s)[\w%.-]*\.(png|pdf|json|svg|csv)\b|^%s/|^fig-\d", lit) or
                re.fullmatch(r"[A-Z][A-Z0-9_]+", lit))


def read_keywords(root):
    """NAME -> the argument the build's xgettext takes the message from"""
    kw = {}
    with open(f"{root}/cmake/SwI18n.cmake", encoding="utf-8") as f:
        text = f.read()
    for name, spec in re.findall(r"--keyword=([A-Za-z_][A-Za-z_0-9]*)(?::([0-9c,]+))?", text):
        args = [a for a in (spec or "1").split(",") if not a.endswith("c")]
        kw[name] = int(args[0])
    return kw


def sources(root, files):
    for rel in files:
        with open(f"{root}/{rel}", encoding="utf-8") as f:
            src = strip_comments(f.read())
        # the same with the literals' contents blanked, for finding the enclosing calls
        bare = LIT.sub(lambda m: '"' + " " * (len(m.group(0)) - 2) + '"', src)
        yield rel, src, bare


def report_words(root, files, allow):
    bad = 0
    for rel, src, bare in sources(root, files):
        for m in LIT.finditer(src):
            lit = m.group(0)[1:-1]
            line_start = src.rfind("\n", 0, m.start()) + 1
            line_text = src[line_start:src.find("\n", m.start())]
            if line_text.lstrip().startswith("#"):
                continue
            if identifier_or_path(lit) or not words(lit) or allowed(allow, rel, lit):
                continue
            calls = enclosing_calls(bare, m.start())
            if calls and calls[0] in MARKERS:
                continue
            if any(c in CALLS_SKIPPED for c in calls[:1]) or any(c in ("sw_fail", "sw_log") for c in calls):
                continue
            line = src.count("\n", 0, m.start()) + 1
            print(f'{rel}:{line}: "{lit}" is not marked for translation (sw_tr)')
            bad += 1
    if bad:
        print(f"{bad} unmarked string(s): wrap them in sw_tr(tr, \"...\"), or list a reviewed "
              f"non-word in tests/i18n/allow.txt", file=sys.stderr)
    return bad


def messages(root, files, allow):
    kw = read_keywords(root)
    msg_funcs = {n: a for n, a in kw.items() if n not in MARKERS and not n.startswith("sw_tr")}
    bad = 0

    def say(rel, src, pos, text):
        nonlocal bad
        print(f"{rel}:{src.count(chr(10), 0, pos) + 1}: {text}")
        bad += 1

    for rel, src, bare in sources(root, files):
        # a printf-like function that is no keyword at its format
        for m in re.finditer(r"\b([A-Za-z_][A-Za-z_0-9]*)\s*\([^;{]*?\)\s*__attribute__\s*\(\(\s*format\s*\(\s*"
                             r"printf\s*,\s*(\d+)", bare):
            name, at = m.group(1), int(m.group(2))
            if name not in FORMATTERS and kw.get(name) != at:
                say(rel, src, m.start(), f"{name}: a printf format at argument {at} that is no xgettext "
                    f"keyword (add --keyword={name}:{at} --flag={name}:{at}:c-format to cmake/SwI18n.cmake)")
        # a message function whose format is not a literal
        for name, at in msg_funcs.items():
            for m in re.finditer(r"\b" + name + r"\s*\(", bare):
                if re.search(r"(sw_status_t|void|int|bool|static)\s+$", bare[max(0, m.start() - 40):m.start()]):
                    continue  # the declaration or definition
                fmt = nth_arg(bare, m.end() - 1, at)
                if fmt and '"' not in fmt and fmt != "fmt" and not fmt.startswith("sw_msg("):
                    say(rel, src, m.start(), f"{name}: the format '{fmt[:40]}' is not a literal: xgettext "
                        f"cannot extract it (write the message out, or pass it through sw_msg)")
        for m in LIT.finditer(src):
            lit = m.group(0)[1:-1]
            line_start = src.rfind("\n", 0, m.start()) + 1
            if src[line_start:m.start()].lstrip().startswith("#"):
                continue
            if identifier_or_path(lit) or not words(lit) or allowed(allow, rel, lit):
                continue
            calls = enclosing(bare, m.start())
            if any(n in MARKERS or msg_funcs.get(n) == a for n, a, _ in calls):
                continue  # marked: extracted by a keyword
            for n, a, op in calls:
                if n == "cli_usage_error" and a == 2:
                    break  # the command's name
                if n in msg_funcs:
                    say(rel, src, m.start(), f'"{lit}" is a piece of a message ({n}, argument {a}): '
                        f'wrap it in sw_msg("...") or write the message out whole')
                    break
                if PRINTERS.get(n) == a or (n == "fprintf" and a == 2 and nth_arg(bare, op) == "stderr"):
                    say(rel, src, m.start(), f'"{lit}" is printed by {n} untranslated: wrap it in sw_msg')
                    break
    if bad:
        print(f"{bad} unmarked message(s): wrap them in sw_msg(\"...\"), or list a reviewed non-word in "
              f"tests/i18n/allow.txt", file=sys.stderr)
    return bad


def main():
    args = sys.argv[1:]
    mode_messages = bool(args) and args[0] == "--messages"
    if mode_messages:
        args = args[1:]
    root, files = args[0], args[1:]
    allow = read_allow(root)
    bad = messages(root, files, allow) if mode_messages else report_words(root, files, allow)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
