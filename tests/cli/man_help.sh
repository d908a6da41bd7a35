#!/bin/sh
# The man page (man/strainwatch.1.scd), the program's --help and the bash completion
# (completions/strainwatch.bash) agree: the same commands, and for every command the
# same long and short options (-h/--help, which every command takes, aside); the fixed
# values an option lists in --help (--load a|b|...) are what the completion offers
# and what the man page names. Usage: sh man_help.sh BIN DATADIR
BIN=$1
DATA=$2
. "$(dirname "$0")/lib/harness.sh"
SRC=$(cd "$(dirname "$0")/../.." && pwd)

# the page from the source (the build's copy may be older), else the built one
PAGE=$T/strainwatch.1
if command -v scdoc > /dev/null 2>&1; then
  check 'scdoc < "$SRC/man/strainwatch.1.scd" > "$PAGE" 2> "$T/scdoc.err"' \
    "scdoc cannot render man/strainwatch.1.scd: $(cat "$T/scdoc.err" 2> /dev/null)"
elif [ -f "$(dirname "$BIN")/man/strainwatch.1" ]; then
  cp "$(dirname "$BIN")/man/strainwatch.1" "$PAGE"
else
  bad "neither scdoc nor a built $(dirname "$BIN")/man/strainwatch.1"
  finish
  exit
fi
check 'command -v bash > /dev/null' "bash is needed to try the completion"

# every comparison prints one line: "ok" or "bad WHAT"
python3 - "$BIN" "$PAGE" "$SRC/completions/strainwatch.bash" > "$T/results" << 'PY'
import re, subprocess, sys
BIN, PAGE, COMP = sys.argv[1:4]
HELP = {"-h", "--help"}
OPT = re.compile(r"(?:^|(?<=[^A-Za-z0-9_-]))(--[a-z][a-z0-9-]*|-[A-Za-z])(?![A-Za-z0-9])")
VALUES = re.compile(r"(?:^|(?<=[^A-Za-z0-9_-]))(--[a-z][a-z0-9-]*)[ =]([a-z0-9][A-Za-z0-9-]*(?:\|[A-Za-z0-9-]+)+)")

def out(ok, what):
    print("ok" if ok else "bad " + what)

def diff(name_a, a, name_b, b, what):
    msg = []
    if a - b: msg.append("in %s, not in %s: %s" % (name_a, name_b, " ".join(sorted(a - b))))
    if b - a: msg.append("in %s, not in %s: %s" % (name_b, name_a, " ".join(sorted(b - a))))
    out(not msg, "%s: %s" % (what, "; ".join(msg)))

def run(*args):
    p = subprocess.run([BIN, *args], capture_output=True, text=True)
    return p.returncode, p.stdout

def usage_block(text):
    """the usage lines: the first and the indented ones after it"""
    lines = text.splitlines()
    block = lines[:1]
    for l in lines[1:]:
        if not l[:1].isspace(): break
        block.append(l)
    return "\n".join(block)

def complete(*words):
    """COMPREPLY of _strainwatch for the words (the last is the one completed)"""
    script = ('. "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$((${#COMP_WORDS[@]} - 1)); '
              '_strainwatch; printf "%s\\n" "${COMPREPLY[@]}"')
    p = subprocess.run(["bash", "-c", script, "bash", COMP, "strainwatch", *words],
                       capture_output=True, text=True)
    return set(w for w in p.stdout.split("\n") if w)

# ---- the man page: sections, subsections, option terms (lines outside .RS/.RE) ----
def unfont(s):
    return re.sub(r"\\f[BIRP]|\\&", "", s)
man_opts, man_terms, section, sub, depth = {}, {}, None, None, 0
for line in open(PAGE, encoding="utf-8"):
    line = line.rstrip("\n")
    if line.startswith(".SH "):
        section, sub = line[4:].strip().strip('"'), None
    elif line.startswith(".SS "):
        sub = line[4:].strip().strip('"').split()[0]
    elif line.startswith(".RS"):
        depth += 1
    elif line.startswith(".RE"):
        depth -= 1
    elif depth == 0 and line.startswith("\\fB-"):
        key = "" if section == "OPTIONS" else sub if section == "COMMANDS" else None
        if key is None: continue
        term = unfont(line)
        opts = set(re.findall(r"\\fB(--?[A-Za-z][A-Za-z0-9-]*)", line))
        man_opts.setdefault(key, set()).update(opts)
        for o in opts: man_terms[(key, o)] = term
man_cmds = set(k for k in man_opts if k)
# a command without options has a subsection too
man_cmds |= set(re.findall(r"^\.SS (\S+)", open(PAGE, encoding="utf-8").read(), re.M))

# ---- the commands ----
rc, main_help = run("--help")
out(rc == 0, "strainwatch --help: exit %d" % rc)
help_cmds = re.findall(r"^  ([a-z]+)(?: |$)", main_help, re.M)
out(len(help_cmds) >= 10, "strainwatch --help lists only %d commands" % len(help_cmds))
diff("strainwatch --help", set(help_cmds), "the man page", man_cmds, "commands")
diff("strainwatch --help", set(help_cmds), "the completion", complete(""), "commands")

# ---- the global options ----
g_usage = usage_block(main_help.split("usage:", 1)[1] if "usage:" in main_help else "")
g_help = set(OPT.findall(g_usage))
g_man = man_opts.get("", set())
g_comp = set(w.rstrip("=") for w in complete("-"))
missing = g_help - g_man
out(not missing, "global options in strainwatch --help, not in the man page: " + " ".join(sorted(missing)))
diff("the man page", g_man, "the completion", g_comp, "global options")
for o in sorted(g_man - HELP - {"--version"}):
    arg = o + "=never" if o == "--progress" else o
    rc, _ = run(arg, "config", "show")
    out(rc == 0, "global option %s of the man page: 'strainwatch %s config show' exits %d" % (o, arg, rc))
for o, vals in VALUES.findall(g_usage):
    want = set(vals.split("|"))
    diff("strainwatch --help", want, "the completion", complete(o, "=", ""), "values of %s" % o)
    term = man_terms.get(("", o), "")
    lost = [v for v in want if not re.search(r"(?<![A-Za-z0-9-])%s(?![A-Za-z0-9-])" % re.escape(v), term)]
    out(not lost, "man page, %s: values %s not named" % (o, " ".join(lost)))

# ---- every command's options ----
for c in help_cmds:
    args = [c, "--help"]
    words = [c, "show"] if c == "config" else [c]
    rc, text = run(*args)
    out(rc == 0, "strainwatch %s --help: exit %d" % (c, rc))
    h = set(OPT.findall(usage_block(text))) - HELP
    out(len(h) > 0, "strainwatch %s --help: no options found in its usage lines" % c)
    m = man_opts.get(c, set()) - HELP
    comp = complete(*words, "-") - HELP
    diff("'%s --help'" % c, h, "the man page", m, "%s options" % c)
    diff("'%s --help'" % c, h, "the completion", comp, "%s options" % c)
    for o, vals in VALUES.findall(text):
        want = set(vals.split("|"))
        diff("'%s --help'" % c, want, "the completion", complete(*words, o, ""), "%s %s values" % (c, o))
        term = man_terms.get((c, o), "")
        lost = [v for v in want if not re.search(r"(?<![A-Za-z0-9-])%s(?![A-Za-z0-9-])" % re.escape(v), term)]
        out(not lost, "man page, %s %s: values %s not named" % (c, o, " ".join(lost)))
PY
check '[ -s "$T/results" ]' "the comparison printed nothing"
while IFS= read -r r; do
  case $r in
    ok) ok ;;
    *) bad "${r#bad }" ;;
  esac
done < "$T/results"

# the page renders without warnings (groff, where installed: not in Debian minbase)
if command -v groff > /dev/null 2>&1; then
  groff -man -Tutf8 -ww -z "$PAGE" > "$T/groff.err" 2>&1
  grc=$?
  check '[ "$grc" -eq 0 ] && [ ! -s "$T/groff.err" ]' "groff -man: $(head -c 400 "$T/groff.err")"
else
  echo "groff not installed: rendering check skipped"
fi

finish
