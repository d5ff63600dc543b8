#!/usr/bin/python3
"""Convergence of what users report: the first jamming strain gamma_J and Z of the first jammed
state, per seed, as rtol tightens (BDF, scales at their defaults, mu = inf, stage +1).

For each seed the values at every rtol are compared with the tightest one: the number of agreeing
significant digits, -log10(|x - x_tightest| / |x_tightest|), shows how far the dial converges the
answer before the chaotic flow takes over (a trajectory that parted at some strain goes on to a
different jammed state, and tightening the tolerance further no longer brings it back).

Writes docs/reported_convergence.tsv (atomically) and prints it.
Usage: bench/reported_convergence.py [--particles 128] [--phi 0.80] [--seeds 3] [--rtols 1e-4,...,1e-9] [--keep DIR]
Environment: SHEARJAM (the binary; default build/shearjam).
"""
import argparse
import json
import math
import os
import subprocess
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
BINARY = os.environ.get("SHEARJAM", os.path.join(HERE, "..", "build", "shearjam"))


def run(out, overrides):
    if not os.path.exists(os.path.join(out, "summary.json")):
        args = [BINARY, "run", "--quiet", "--overwrite", "--out", out]
        for key, value in overrides.items():
            args += ["--set", f"{key}={value}"]
        subprocess.run(args, check=True)
    return json.load(open(os.path.join(out, "summary.json")))


def digits(x, reference):
    if x == reference:
        return "all"
    return "%.1f" % max(0.0, -math.log10(abs(x - reference) / abs(reference)))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--particles", default="128")
    parser.add_argument("--phi", default="0.80")
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--rtols", default="1e-4,1e-5,1e-6,1e-7,1e-8,1e-9")
    parser.add_argument("--keep", default=None)
    parser.add_argument("--docs", default=os.path.join(HERE, "..", "docs"))
    a = parser.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix="reported-convergence-")
    rtols = a.rtols.split(",")
    lines = ["seed\trtol\tjammed\tgamma_J\tZ\tsteps\tdigits_gamma_J\tdigits_Z"]
    for seed in range(1, a.seeds + 1):
        got = {}
        for rtol in rtols:
            s = run(f"{work}/seed{seed}-{rtol}",
                    {"system.particles": a.particles, "system.area_fraction": a.phi, "system.seed": seed,
                     "protocol.stage": 1, "protocol.max_strain": 3, "integrator.rtol": rtol})
            got[rtol] = (s["stages"][0], s["solver"]["steps"])
        ref = got[rtols[-1]][0]
        for rtol in rtols:
            st, steps = got[rtol]
            lines.append("\t".join([str(seed), rtol, str(st["jammed"]), "%.10g" % st["strain"], "%.10g" % st["Z"],
                                    str(steps), digits(st["strain"], ref["strain"]), digits(st["Z"], ref["Z"])]))
            print(lines[-1], flush=True)
    os.makedirs(a.docs, exist_ok=True)
    path = os.path.join(a.docs, "reported_convergence.tsv")
    with open(path + ".tmp", "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(path + ".tmp", path)


if __name__ == "__main__":
    main()
