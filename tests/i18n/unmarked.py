#!/usr/bin/env python3
"""The user-facing string literals of the report's sources that are not marked for
translation (issue 23). A literal is user-facing when, with its Pango markup, printf
conversions, units and symbols taken out, a word of two or more letters is left; it is
marked when it is the argument of sw_tr, sw_trc, sw_trn or SW_N_. Literals inside
error and log calls (sw_fail, sw_log: the program's messages, not the report's),
JSON keys and comparisons, and the reviewed exceptions of allow.txt (FILE<TAB>LITERAL:
identifiers, field names, markup templates) are left alone. Prints FILE:LINE: "..."
for each and exits 1 when there is one.

usage: unmarked.py SOURCE_DIR FILE..."""
import re
import sys

UNITS = r"\b(Hz|mm|MPa|kN|kg|m/s|km/h|µε|degC|t|m|s|z|x|y|N|D|E|r|f|d|w|S|L|T|sd|u|SN)\b"
CALLS_SKIPPED = ("sw_fail", "sw_log", "sw_fail_prefix", "json_object_get", "json_object_set_new",
                 "json_object_set", "json_str", "json_num", "jnum_or", "strcmp", "strncmp", "num",
                 "figure_begin", "json_pack", "json_real", "json_integer", "figure_done", "strstr",
                 "value_u", "estimate_text", "change_cell", "json_string", "word_is", "json_array_get",
                 "sw_assessment_get", "write_chart", "history_figure", "sw_ctx_init", "fopen",
                 "fig_field", "sw_asset_find", "pango_language_from_string", "cairo_pdf_surface_set_metadata")
MARKERS = ("sw_tr", "sw_trc", "sw_trn", "SW_N_", "SW_NC_")
LIT = re.compile(r'"(?:[^"\\\n]|\\.)*"')


def words(s):
    s = re.sub(r"<[^>]*>", " ", s)
    s = re.sub(r"%[-+ #0-9.*]*(zu|ll[du]|l[du]|[dufgsexXc%])", " ", s)
    s = re.sub(r"\\[nt\"\\]", " ", s)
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


def enclosing_calls(src, pos):
    """names of the calls whose parentheses enclose pos, innermost first"""
    names, depth = [], 0
    i = pos - 1
    while i >= 0:
        c = src[i]
        if c == ")":
            depth += 1
        elif c == "(":
            if depth == 0:
                m = re.search(r"([A-Za-z_][A-Za-z_0-9]*)\s*$", src[:i])
                names.append(m.group(1) if m else "")
            else:
                depth -= 1
        elif c in ";{}" and depth == 0:
            break
        i -= 1
    return names


def main():
    root, files = sys.argv[1], sys.argv[2:]
    allow = set()
    try:
        with open(f"{root}/tests/i18n/allow.txt", encoding="utf-8") as f:
            for line in f:
                line = line.rstrip("\n")
                if line and not line.startswith("#") and "\t" in line:
                    allow.add(tuple(line.split("\t", 1)))
    except FileNotFoundError:
        pass
    bad = 0
    for rel in files:
        with open(f"{root}/{rel}", encoding="utf-8") as f:
            src = strip_comments(f.read())
        # the same with the literals' contents blanked, for finding the enclosing calls
        bare = LIT.sub(lambda m: '"' + " " * (len(m.group(0)) - 2) + '"', src)
        for m in LIT.finditer(src):
            lit = m.group(0)[1:-1]
            line_start = src.rfind("\n", 0, m.start()) + 1
            line_text = src[line_start:src.find("\n", m.start())]
            if line_text.lstrip().startswith("#"):
                continue
            # identifiers: field names, JSON keys (snake_case)
            if re.fullmatch(r"[a-z][a-z0-9]*(_[A-Za-z0-9]+)+", lit):
                continue
            # file names and paths ("%s/report.pdf", "fig-7-calibration-%s"), environment
            # variables
            if re.search(r"(^|/|%s)[\w%.-]*\.(png|pdf|json|svg|csv)\b|^%s/|^fig-\d", lit) or re.fullmatch(r"[A-Z][A-Z0-9_]+", lit):
                continue
            if not words(lit) or (rel, lit) in allow:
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
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
