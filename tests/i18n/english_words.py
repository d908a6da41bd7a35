#!/usr/bin/env python3
"""The English words left in the text of a report in another language (issue 23):
pdftotext's text on stdin; prints each word that is not a name, an identifier or a
unit, with its line, and exits 1 when there is one.

Allowed: units and symbols (Hz, mm, MPa, ...); identifiers, i.e. tokens with a digit
or a hyphen or an underscore (sensor, train and code ids: S05, CRH380A, CN-200-mixed,
tendon-mid, 2026-11-20T19:34:52Z-0007); the names below (the bridge, the program,
standards and the method's paper, cited as published); what a figure's name says
when the figure is missing (an identifier of the template)."""
import re
import sys

UNITS = {"Hz", "mm", "MPa", "GPa", "kN", "kg", "km", "m", "s", "t", "UTC", "dmax", "Amax", "max", "min", "sd"}
NAMES = {"strainwatch", "yang-zhuang", "EN", "UIC", "DE", "JP", "CN", "S-N", "Miner", "CRH", "Li", "Lv",
         "Okabe", "Ito", "Table", "row", "Fryba", "GB", "TB", "Z."}
# the method's paper and the standards, cited in their own language
CITATIONS = [
    "Condition assessment for high-speed railway bridges based on train-induced strain response",
    "Structural Engineering and Mechanics",
]


def main():
    text = sys.stdin.read()
    for c in CITATIONS:
        text = re.sub(r"\s+".join(map(re.escape, c.split())), " ", text)
    bad = 0
    for n, line in enumerate(text.split("\n"), 1):
        for tok in re.findall(r"[A-Za-z0-9_.\-]+", line):
            tok = tok.strip(".-")
            if not re.search(r"[A-Za-z]{2,}", tok):
                continue
            if re.search(r"[0-9_]", tok) or re.fullmatch(r"[A-Za-z]+(-[A-Za-z0-9]+)+", tok):
                continue  # an identifier
            words = re.findall(r"[A-Za-z]{2,}", tok)
            left = [w for w in words if w not in UNITS and w not in NAMES]
            if left:
                print(f"{n}: {' '.join(left)}   ({line.strip()[:100]})")
                bad += 1
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
