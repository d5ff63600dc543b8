#!/usr/bin/python3
"""Layers that hold: every #include "shearjam/L/..." in include/shearjam/K and src/K must name a layer L
at or above K in the table of docs/architecture.md (read from there, so the document is the rule).
Usage: tests/layering_test.py SOURCE_DIR. Exit 1 listing every include that points down a layer."""
import os
import re
import sys

source = sys.argv[1]
table = open(os.path.join(source, "docs", "architecture.md")).read()
order = re.findall(r"^\| `([a-z]+)/` \|", table, re.M)
if len(order) < 5:
    sys.exit("docs/architecture.md: no layer table found")
rank = {layer: k for k, layer in enumerate(order)}
bad = []
for layer in order:
    for root in (os.path.join(source, "include", "shearjam", layer), os.path.join(source, "src", layer)):
        for folder, _, files in os.walk(root):
            for name in files:
                path = os.path.join(folder, name)
                for n, line in enumerate(open(path, errors="replace"), 1):
                    m = re.match(r'\s*#\s*include\s+"shearjam/([a-z]+)/', line)
                    if not m:
                        continue
                    target = m.group(1)
                    if target not in rank:
                        bad.append("%s:%d: includes unknown layer %s" % (os.path.relpath(path, source), n, target))
                    elif rank[target] > rank[layer]:
                        bad.append("%s:%d: %s includes %s, which is below it" % (
                            os.path.relpath(path, source), n, layer, target))
known = set(os.listdir(os.path.join(source, "src"))) | set(os.listdir(os.path.join(source, "include", "shearjam")))
for folder in sorted(known - set(order)):
    bad.append("%s/ is not in the layer table of docs/architecture.md" % folder)
if bad:
    print("\n".join(bad))
    sys.exit(1)
print("layers hold: " + " > ".join(order))
