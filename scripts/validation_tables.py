#!/usr/bin/python3
"""The tables of docs/validation.md from finished sweeps: one row per friction coefficient and area
fraction, with ensemble means and standard errors over the seeds.

    python3 scripts/validation_tables.py SWEEP_DIR [SWEEP_DIR ...] > tables.md

Columns: runs; runs whose first stage jammed; gamma_J^(1) (jammed runs); Z and sigma_xy/P of the
first jammed state; Z_min after the reversal (stage 2, runs jammed in stage 1) and how many of them
went below the isostatic Z (3 for mu > 0, 4 for mu = 0); gamma_J^(2) (runs jammed in both stages);
the time-averaged Z of the runs whose first stage did not jam; the largest overlap of any stage.
A second table gives, per area fraction at mu = inf, the anisotropy of the contacts between stressed
particles in the first jammed states (the 36-bin orientation histograms of summary.json pooled over
the seeds): |<exp(2 i theta)>| (0: isotropic, 1: all along one axis) and the axis it points along.
"""
import cmath
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from figures import by_run, friction_value, jammed, mean_se, number, sweep_rows  # noqa: E402


def cell(values, digits=3):
    m, se = mean_se(values)
    if math.isnan(m):
        return "-"
    return f"{m:.{digits}f} ± {se:.{digits}f}" if len(values) > 1 else f"{m:.{digits}f}"


def strain_cell(values):
    m, se = mean_se(values)
    if math.isnan(m):
        return "-"
    return f"{m:.3g} ± {se:.2g}" if len(values) > 1 else f"{m:.3g}"


def main():
    if len(sys.argv) < 2:
        sys.stderr.write(__doc__)
        sys.exit(2)
    runs, folder = {}, {}
    for source in sys.argv[1:]:
        these = by_run(sweep_rows(source))
        runs.update(these)
        folder.update({name: source for name in these})
    groups = {}
    for stages in runs.values():
        if 0 in stages:
            key = (friction_value(stages[0]["friction"]), number(stages[0]["area_fraction"]))
            groups.setdefault(key, []).append(stages)
    print("| mu | phi | runs | jammed | gamma_J(1) | Z (jammed) | sigma_xy/P (jammed) | Z_min after reversal "
          "| below Z_iso | gamma_J(2) | <Z> unjammed | largest overlap |")
    print("|---|---|---:|---:|---|---|---|---|---:|---|---|---:|")
    for (mu, phi), members in sorted(groups.items(), key=lambda kv: (-kv[0][0], kv[0][1])):
        jam = [s for s in members if jammed(s, 0)]
        reversed_ = [s for s in jam if 1 in s]
        iso = 4 if mu == 0 else 3
        zmin = [number(s[1]["Z_min"]) for s in reversed_]
        overlap = max(number(r["max_overlap"]) for s in members for r in s.values())
        print(f"| {'inf' if math.isinf(mu) else f'{mu:g}'} | {phi:.2f} | {len(members)} | {len(jam)} "
              f"| {strain_cell([abs(number(s[0]['strain'])) for s in jam])} "
              f"| {cell([number(s[0]['Z']) for s in jam])} "
              f"| {cell([number(s[0]['sigma_xy_over_P']) for s in jam])} "
              f"| {cell(zmin)} | {sum(z < iso for z in zmin)}/{len(zmin)} "
              f"| {strain_cell([abs(number(s[1]['strain'])) for s in reversed_ if jammed(s, 1)])} "
              f"| {cell([number(s[0]['Z_time_average']) for s in members if not jammed(s, 0)])} "
              f"| {overlap:.4f} |")
    anisotropy_table(runs, folder)


def anisotropy_table(runs, folder):
    """runs: {name: stages}; folder: {name: the sweep folder holding the run}."""
    pooled = {}
    for name, stages in runs.items():
        if not (0 in stages and jammed(stages, 0) and math.isinf(friction_value(stages[0]["friction"]))):
            continue
        summary = json.load(open(os.path.join(folder[name], "runs", name, "summary.json")))
        h = summary["stages"][0].get("orientation_histogram") or []
        phi = number(stages[0]["area_fraction"])
        acc = pooled.setdefault(phi, [0] * len(h))
        pooled[phi] = [x + y for x, y in zip(acc, h)]
    if not pooled:
        return
    print()
    print("| phi (mu = inf) | stressed contacts | anisotropy abs<exp(2i theta)> | axis (degrees) |")
    print("|---|---:|---:|---:|")
    for phi, h in sorted(pooled.items()):
        n = sum(h)
        if n == 0:
            continue
        bins = len(h)
        # Bin k covers [k, k+1) pi / bins of [0, pi): its centre's angle, doubled.
        z = sum(c * cmath.exp(2j * math.pi * (k + 0.5) / bins) for k, c in enumerate(h)) / n
        print(f"| {phi:.2f} | {n} | {abs(z):.3f} | {math.degrees(cmath.phase(z)) / 2 % 180:.0f} |")


if __name__ == "__main__":
    main()
