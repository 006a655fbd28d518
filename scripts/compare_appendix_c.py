#!/usr/bin/env python3
"""Maintainer aid: lists every difference between eomc's solved tractor equations and the
Appendix C transcription, to write tests/data/tractor_appendix_c_exceptions.csv by hand.
Usage: build/generator/eomc print models/tractor.toml --format json > g.json
       scripts/compare_appendix_c.py g.json tests/data/tractor_appendix_c.csv"""
import csv, json, re, sys

def listing_name(col):
    if col.endswith("_dot"):
        base = col[:-4]
        if base.startswith("x"):
            return "V" + base.upper()
        m = re.match(r"([A-Za-z]+)(.*)", base)
        return m.group(1).upper() + "D" + m.group(2).upper()
    return col.upper()

g = json.load(open(sys.argv[1]))["G"]
cols = {listing_name(c): j for j, c in enumerate(g["columns"])}
rows = [r for r in open(sys.argv[2]) if not r.startswith("#")]
seen = set()
for r in csv.DictReader(rows):
    eq, term, p = int(r["equation"]), r["term"], float(r["value"])
    seen.add((eq, term))
    v = g["values"][eq - 1][cols[term]]
    diff = v - p
    rel = abs(diff) / abs(p) if p else float("inf")
    ok = abs(diff) <= 0.5e-4 + 2e-6 * abs(p)
    if not ok:
        print(f"DIFF eq {eq:2d} {term:6s} printed {r['value']:>14s} eomc {v:16.6f} diff {diff:+.6f} rel {rel:.2e} | {r['note']}")
for i, row in enumerate(g["values"]):
    for name, j in cols.items():
        if abs(row[j]) > 1e-4 and (i + 1, name) not in seen and not name.startswith("A"):
            print(f"MISSING eq {i+1:2d} {name:6s} eomc {row[j]:16.6f}")
