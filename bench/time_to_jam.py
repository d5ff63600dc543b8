#!/usr/bin/python3
"""Time to jam: BDF at its defaults against explicit Euler at its default cap, from the same initial
configuration (the random packing of seed 1), one stage of stress +1 (mu = inf).

For each N and phi: steps, factorisations of R and wall time to the first |gdot| < 1e-4 (from the
time series, so at its sampling: a row at least every 20 steps) and to the confirmed jammed state.
The wall time to |gdot| < 1e-4 is the run's wall time times the share of its factorisations spent
by then (evaluations dominate both methods' cost). A run that passes --limit seconds is stopped by
SIGTERM (the code stops after the current step and writes its summary): its row then gives lower
bounds, marked '>'.

Writes docs/time_to_jam.tsv (atomically; the rows of this call replace the file's rows of the same
N, phi and method, the others are kept) and prints this call's rows.
Usage: bench/time_to_jam.py [--sizes 250,500,1000] [--phis 0.77,0.80,0.84] [--methods bdf,explicit_euler]
                            [--limit 1800] [--keep DIR]
Environment: SHEARJAM (the binary; default build/shearjam).
"""
import argparse
import json
import os
import signal
import subprocess
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
BINARY = os.environ.get("SHEARJAM", os.path.join(HERE, "..", "build", "shearjam"))
SLOW = 1e-4


def run(out, overrides, limit):
    if not os.path.exists(os.path.join(out, "summary.json")):
        args = [BINARY, "run", "--quiet", "--overwrite", "--out", out]
        for key, value in overrides.items():
            args += ["--set", f"{key}={value}"]
        p = subprocess.Popen(args)
        try:
            p.wait(timeout=limit)
        except subprocess.TimeoutExpired:
            p.send_signal(signal.SIGTERM)  # stops after the current step, summary written
            p.wait()
    return measure(out)


def measure(out):
    summary = json.load(open(os.path.join(out, "summary.json")))
    stage = summary["stages"][0]
    with open(os.path.join(out, "timeseries.tsv")) as f:
        header = f.readline().rstrip("\n").split("\t")
        rows = [dict(zip(header, line.rstrip("\n").split("\t"))) for line in f]
    slow = next((r for r in rows[1:] if abs(float(r["shear_rate"])) < SLOW), None)
    total_factorizations = summary["solver"]["factorizations"]
    wall = summary["wall_seconds"]
    work = stage.get("work", {})
    result = dict(end=stage["end"], strain=stage["strain"], steps=summary["solver"]["steps"],
                  factorizations=total_factorizations, wall_s=wall, slow_steps=None, slow_wall_s=None,
                  events=work.get("events"), steps_per_event=work.get("steps_per_event"))
    if slow:
        result["slow_steps"] = int(slow["steps"])
        result["slow_wall_s"] = wall * int(slow["factorizations"]) / max(total_factorizations, 1)
    return result


def cell(value, bounded, fmt):
    if value is None:
        return "-"
    return (">" if bounded else "") + fmt % value


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sizes", default="250,500,1000")
    parser.add_argument("--phis", default="0.77,0.80,0.84")
    parser.add_argument("--methods", default="bdf,explicit_euler")
    parser.add_argument("--limit", type=float, default=1800, help="seconds per run before SIGTERM")
    parser.add_argument("--keep", default=None)
    parser.add_argument("--docs", default=os.path.join(HERE, "..", "docs"))
    a = parser.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix="time-to-jam-")
    columns = ["N", "phi", "method", "end", "strain", "steps_to_slow", "wall_s_to_slow", "steps_to_jam",
               "factorizations_to_jam", "wall_s_to_jam", "contact_events", "steps_per_event"]
    lines = ["\t".join(columns)]
    ratios = []
    for n in a.sizes.split(","):
        for phi in a.phis.split(","):
            base = {"system.particles": n, "system.area_fraction": phi, "system.seed": 1, "protocol.stage": 1,
                    "protocol.max_strain": 5}
            got = {}
            for method in a.methods.split(","):
                r = run(f"{work}/N{n}-phi{phi}-{method}", {**base, "integrator.method": method}, a.limit)
                got[method] = r
                cut = r["end"] != "jammed"  # stopped by the limit: the totals are lower bounds
                lines.append("\t".join([n, phi, method, r["end"], "%.4f" % r["strain"],
                                        cell(r["slow_steps"], False, "%d") if r["slow_steps"] else cell(r["steps"], True, "%d"),
                                        cell(r["slow_wall_s"], False, "%.1f") if r["slow_steps"] else cell(r["wall_s"], True, "%.1f"),
                                        cell(r["steps"], cut, "%d"), cell(r["factorizations"], cut, "%d"),
                                        cell(r["wall_s"], cut, "%.1f"), cell(r["events"], cut, "%d"),
                                        cell(r["steps_per_event"], False, "%.3f")]))
                print(lines[-1], flush=True)
            b, e = got.get("bdf"), got.get("explicit_euler")
            if b and e and b["end"] == "jammed":
                bound = "" if e["end"] == "jammed" else ">"
                ratios.append(f"N = {n}, phi = {phi}: Euler/BDF steps {bound}{e['steps'] / b['steps']:.1f}, "
                              f"wall {bound}{e['wall_s'] / b['wall_s']:.1f}")
    os.makedirs(a.docs, exist_ok=True)
    path = os.path.join(a.docs, "time_to_jam.tsv")
    ran = {tuple(line.split("\t")[:3]) for line in lines[1:]}
    if os.path.exists(path):
        with open(path) as f:
            kept = [line.rstrip("\n") for line in f.readlines()[1:] if line.strip()]
        # Rows from before a column existed get "-" in it.
        kept = [line + "\t-" * (len(columns) - len(line.split("\t"))) for line in kept]
        lines += [line for line in kept if tuple(line.split("\t")[:3]) not in ran]
    order = {"bdf": 0, "explicit_euler": 1}
    lines[1:] = sorted(lines[1:], key=lambda l: (int(l.split("\t")[0]), float(l.split("\t")[1]),
                                                 order.get(l.split("\t")[2], 2)))
    with open(path + ".tmp", "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(path + ".tmp", path)
    print("\n".join(ratios))


if __name__ == "__main__":
    main()
