#!/usr/bin/env python3
"""Checks the static site of a strainwatch output folder (issue 22), for the shell
tests: python3 site_check.py ROOT [LANG].

Every *.html page under ROOT: parses with balanced elements, has <html lang> (LANG
when given), a <title>, alternative text on every image; every href and src is
relative and resolves to a file inside ROOT (nothing fetched from a network); tidy
(Debian's HTML checker) reports neither error nor warning. From ROOT/index.html,
following the pages' links breadth first, the page of every span-period (a folder
with an assessment.json) is reached in at most three clicks. Prints one line per
problem and a summary; exits 1 when there is a problem."""
import html.parser
import os
import subprocess
import sys
import urllib.parse

VOID = {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta", "source", "track", "wbr"}


class Page(html.parser.HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.stack, self.problems, self.links, self.lang, self.title = [], [], [], None, False

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "html":
            self.lang = a.get("lang")
        if tag == "title":
            self.title = True
        if tag == "img" and not (a.get("alt") or "").strip():
            self.problems.append("an <img> without alternative text: %s" % a.get("src"))
        for k in ("href", "src"):
            if k in a:
                self.links.append((tag, a[k]))
        if tag not in VOID:
            self.stack.append((tag, self.getpos()))

    def handle_startendtag(self, tag, attrs):
        self.handle_starttag(tag, attrs)
        if tag not in VOID:
            self.stack.pop()

    def handle_endtag(self, tag):
        if tag in VOID:
            return
        if not self.stack or self.stack[-1][0] != tag:
            self.problems.append("line %d: </%s> closes %s" % (self.getpos()[0], tag,
                                                                  self.stack[-1] if self.stack else "nothing"))
            return
        self.stack.pop()


def check(root, lang):
    root = os.path.realpath(root)
    problems, graph = [], {}
    pages = sorted(os.path.join(d, f) for d, _, fs in os.walk(root) for f in fs if f.endswith(".html"))
    if not pages:
        return ["no page under %s" % root], 0
    for path in pages:
        rel = os.path.relpath(path, root)
        p = Page()
        with open(path, encoding="utf-8") as f:
            text = f.read()
        if not text.startswith("<!DOCTYPE html>"):
            problems.append("%s: no <!DOCTYPE html>" % rel)
        p.feed(text)
        p.close()
        problems += ["%s: %s" % (rel, m) for m in p.problems]
        if p.stack:
            problems.append("%s: unclosed %s" % (rel, p.stack))
        if not p.lang or (lang and p.lang != lang):
            problems.append("%s: <html lang=%r>, expected %r" % (rel, p.lang, lang or "a language"))
        if not p.title:
            problems.append("%s: no <title>" % rel)
        graph[path] = []
        for tag, url in p.links:
            u = urllib.parse.urlsplit(url)
            if u.scheme or u.netloc or url.startswith("/"):
                problems.append("%s: <%s> links outside the folder: %s" % (rel, tag, url))
                continue
            if not u.path:
                continue  # a fragment of the page itself
            target = os.path.realpath(os.path.join(os.path.dirname(path), urllib.parse.unquote(u.path)))
            if not (target + os.sep).startswith(root + os.sep) or not os.path.isfile(target):
                problems.append("%s: <%s> %s does not resolve inside the folder" % (rel, tag, url))
            elif tag == "a" and target.endswith(".html"):
                graph[path].append(target)
        r = subprocess.run(["tidy", "-q", "-e", "--show-warnings", "yes", path], capture_output=True, text=True)
        msg = (r.stdout + r.stderr).strip()
        if msg or r.returncode not in (0,):
            problems.append("%s: tidy (exit %d): %s" % (rel, r.returncode, msg[:300]))
    # three clicks from the line's index to every span-period
    start = os.path.join(root, "index.html")
    depth, queue = {start: 0}, [start]
    for page in queue:
        for t in graph.get(page, []):
            if t not in depth:
                depth[t] = depth[page] + 1
                queue.append(t)
    periods = sorted(d for d, _, fs in os.walk(root) if "assessment.json" in fs)
    for d in periods:
        page = os.path.join(d, "index.html")
        k = depth.get(page)
        if k is None or k > 3:
            problems.append("%s: %s clicks from index.html" % (os.path.relpath(page, root),
                                                             "not reached in any number of" if k is None else k))
    return problems, len(periods)


if __name__ == "__main__":
    try:
        subprocess.run(["tidy", "-v"], capture_output=True, check=True)
    except (OSError, subprocess.CalledProcessError):
        print("site_check: tidy is not installed (scripts/setup.sh installs it)")
        sys.exit(1)
    problems, n = check(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else None)
    for m in problems:
        print(m)
    print("site_check: %d span-period(s), %d problem(s)" % (n, len(problems)))
    sys.exit(1 if problems else 0)
