#!/usr/bin/python3
"""Layers that hold. docs/architecture.md's table says which layers each layer uses; CMakeLists.txt's
shearjam_layer(NAME USES ...) lines build the libraries from the same graph. This test checks that
the two graphs are the same, that every folder of src/ and include/shearjam/ is a layer, and that
every #include "shearjam/L/..." in a layer K names K, a layer K uses, or one those use in turn.
(The build enforces the last by itself, tests/layer_build_test.sh; this test names every offender
at once and runs without a compiler.)
Usage: tests/layering_test.py SOURCE_DIR. Exit 1 listing every disagreement."""
import os
import re
import sys

source = sys.argv[1]
table = open(os.path.join(source, "docs", "architecture.md")).read()
documented = {}
for name, uses in re.findall(r"^\| `([a-z]+)/` \| ([^|]*) \|", table, re.M):
    documented[name] = [u.strip() for u in uses.split(",") if u.strip() not in ("", "-")]
if len(documented) < 5:
    sys.exit("docs/architecture.md: no layer table (| `layer/` | uses | what it holds |) found")

cmake = open(os.path.join(source, "CMakeLists.txt")).read()
built = {}
for name, args in re.findall(r"^shearjam_layer\((\w+)([^)]*)\)", cmake, re.M):
    words = args.split()
    uses = []
    if "USES" in words:
        for w in words[words.index("USES") + 1:]:
            if w.isupper():
                break
            uses.append(w)
    built[name] = uses

bad = []
if list(documented) != list(built) or any(set(documented[k]) != set(built.get(k, [])) for k in documented):
    for k in sorted(set(documented) | set(built)):
        if set(documented.get(k, ["(absent)"])) != set(built.get(k, ["(absent)"])):
            bad.append("layer %s: docs/architecture.md says it uses %s, CMakeLists.txt %s" % (
                k, documented.get(k, "(absent)"), built.get(k, "(absent)")))
    if list(documented) != list(built):
        bad.append("the layers are listed in another order: docs %s, CMake %s" % (list(documented), list(built)))

sees = {}
for layer in documented:  # the table lists a layer after the ones it uses (CMake needs that too)
    seen = {layer}
    for dep in documented[layer]:
        if dep not in sees:
            bad.append("layer %s uses %s, which is not listed above it" % (layer, dep))
            continue
        seen |= sees[dep]
    sees[layer] = seen

for layer in documented:
    for root in (os.path.join(source, "include", "shearjam", layer), os.path.join(source, "src", layer)):
        for folder, _, files in os.walk(root):
            for name in files:
                path = os.path.join(folder, name)
                for n, line in enumerate(open(path, errors="replace"), 1):
                    m = re.match(r'\s*#\s*include\s+"shearjam/([a-z]+)/', line)
                    if m and m.group(1) not in sees[layer]:
                        bad.append("%s:%d: %s includes %s, which it does not use" % (
                            os.path.relpath(path, source), n, layer, m.group(1)))
known = set(os.listdir(os.path.join(source, "src"))) | set(os.listdir(os.path.join(source, "include", "shearjam")))
for folder in sorted(known - set(documented)):
    bad.append("%s/ is not in the layer table of docs/architecture.md" % folder)
if bad:
    print("\n".join(bad))
    sys.exit(1)
print("layers hold: " + "; ".join("%s uses %s" % (k, ", ".join(v) or "nothing") for k, v in documented.items()))
