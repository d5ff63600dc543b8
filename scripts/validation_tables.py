#!/usr/bin/python3
"""The tables of docs/validation.md from finished sweeps: one row per friction coefficient and area
fraction, with ensemble means and standard errors over the seeds.

    python3 scripts/validation_tables.py SOURCE [SOURCE ...] > tables.md

A SOURCE is a sweep folder (sweep.tsv and runs/) or a sweep table (a copy of sweep.tsv, such as
the shipped docs/validation/sweep_*.tsv).

Every cell says over how many runs it is taken: "mean ± standard error (n)", "k/n". Columns: runs
finished; runs whose first stage shear-jammed, with the 95 % Wilson interval of that fraction;
gamma_J^(1) (jammed runs); Z and sigma_xy/P of the first jammed state; Z_min after the reversal
(stage 2 of the runs jammed in stage 1), as the minimum over samples at a fixed strain interval
(summary.json "Z_min", the interval in "Z_min_strain_interval"), and how many of them went below
the isostatic Z (3 for mu > 0, 4 for mu = 0); the same for the every-step minimum, which depends on
how densely the integrator stepped (the only one older tables have); gamma_J^(2) (runs jammed in
both stages); the time-averaged Z of the runs whose first stage did not jam; the largest overlap of
any stage. Where a sweep has a zero-stress stage, how many of those stages came to rest.

A second table gives, per area fraction at mu = inf, the anisotropy of the contacts between stressed
particles in the first jammed states (the 36-bin orientation histograms of summary.json, or of the
table's orientation_histogram column, pooled over the seeds): |<exp(2 i theta)>| (0: isotropic, 1:
all along one axis) and the axis it points along. Sources without the histograms are named instead.
"""
import cmath
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from figures import (at_rest, by_run, friction_value, jammed, mean_se, number, pool_histograms,  # noqa: E402
                     pooled_histograms, sweep_rows, zmin_every_step, zmin_fixed_interval)
import jammed_states  # noqa: E402

Z95 = 1.959963984540054  # the 0.975 quantile of the standard normal distribution


def wilson(k, n, z=Z95):
    """The 95 % Wilson score interval of a fraction k/n (E. B. Wilson, JASA 22, 209 (1927))."""
    if n == 0:
        return math.nan, math.nan
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return max(0.0, centre - half), min(1.0, centre + half)


def phi_text(phi):
    """Two decimals, as the paper writes area fractions; three where the grid is finer (0.835)."""
    return f"{phi:.2f}" if abs(round(phi, 2) - phi) < 1e-9 else f"{phi:.3f}"


def fraction_cell(k, n):
    if n == 0:
        return "0/0"
    lo, hi = wilson(k, n)
    return f"{k}/{n} [{lo:.2f}, {hi:.2f}]"


def finite(values):
    return [x for x in values if not math.isnan(x)]


def cell(values, digits=3):
    v = finite(values)
    m, se = mean_se(v)
    if math.isnan(m):
        return "-"
    return f"{m:.{digits}f} ± {se:.{digits}f} ({len(v)})" if len(v) > 1 else f"{m:.{digits}f} (1)"


def strain_cell(values):
    v = finite(values)
    m, se = mean_se(v)
    if math.isnan(m):
        return "-"
    return f"{m:.3g} ± {se:.2g} ({len(v)})" if len(v) > 1 else f"{m:.3g} (1)"


def zmin_cell(values, iso, missing):
    """Mean Z_min with its count below Z_iso; `missing`: what to say when the data has none."""
    v = finite(values)
    if not values:
        return "-"
    if not v:
        return missing
    return f"{cell(v)}; {sum(z < iso for z in v)}/{len(v)} < {iso}"


def load(sources):
    """{run name: stages}, {run name: the source's folder or None (a table file)}."""
    runs, folder = {}, {}
    for source in sources:
        these = by_run(sweep_rows(source))
        runs.update(these)
        folder.update({name: (None if os.path.isfile(source) else source) for name in these})
    return runs, folder


def results_table(runs):
    groups = {}
    for stages in runs.values():
        if 0 in stages:
            key = (friction_value(stages[0]["friction"]), number(stages[0]["area_fraction"]))
            groups.setdefault(key, []).append(stages)
    zero_stress = any(number(r["stress"]) == 0 for s in runs.values() for r in s.values())
    out = ["| mu | phi | runs | jammed [95 % CI] | gamma_J(1) | Z (jammed) | sigma_xy/P (jammed) "
           "| Z_min after reversal, fixed strain interval | Z_min after reversal, every step "
           "| gamma_J(2) | <Z> unjammed | largest overlap |" + (" sigma = 0 stages at rest |" if zero_stress else ""),
           "|---|---|---:|---|---|---|---|---|---|---|---|---:|" + ("---:|" if zero_stress else "")]
    for (mu, phi), members in sorted(groups.items(), key=lambda kv: (-kv[0][0], kv[0][1])):
        jam = [s for s in members if jammed(s, 0)]
        reversed_ = [s for s in jam if 1 in s]
        iso = 4 if mu == 0 else 3
        overlap = max(number(r["max_overlap"]) for s in members for r in s.values())
        row = (f"| {'inf' if math.isinf(mu) else f'{mu:g}'} | {phi_text(phi)} | {len(members)} "
               f"| {fraction_cell(len(jam), len(members))} "
               f"| {strain_cell([abs(number(s[0]['strain'])) for s in jam])} "
               f"| {cell([number(s[0]['Z']) for s in jam])} "
               f"| {cell([number(s[0]['sigma_xy_over_P']) for s in jam])} "
               f"| {zmin_cell([zmin_fixed_interval(s[1]) for s in reversed_], iso, 'not in data')} "
               f"| {zmin_cell([zmin_every_step(s[1]) for s in reversed_], iso, 'not in data')} "
               f"| {strain_cell([abs(number(s[1]['strain'])) for s in reversed_ if jammed(s, 1)])} "
               f"| {cell([number(s[0]['Z_time_average']) for s in members if not jammed(s, 0)])} "
               f"| {overlap:.4f} (all {len(members)}) |")
        if zero_stress:
            rest = [(s, k) for s in members for k, r in s.items() if number(r["stress"]) == 0]
            row += f" {sum(at_rest(s, k) for s, k in rest)}/{len(rest)} |"
        out.append(row)
    intervals = sorted({number(r["Z_min_strain_interval"]) for s in runs.values() for r in s.values()
                        if r.get("Z_min_strain_interval")})
    out.append("")
    if intervals:
        out.append("Fixed strain interval of Z_min: " + ", ".join(f"{x:g}" for x in intervals) + ".")
    else:
        out.append("The fixed-strain-interval Z_min is not in these tables (written by an older shearjam, "
                   "whose Z_min is the every-step minimum): that column needs the sweeps run again.")
    return "\n".join(out)


def anisotropy(h):
    """|<exp(2 i theta)>| of a histogram over [0, pi) (0: isotropic, 1: all along one axis) and the
    axis it points along, in degrees."""
    bins, n = len(h), sum(h)
    # Bin k covers [k, k+1) pi / bins of [0, pi): its centre's angle, doubled.
    z = sum(c * cmath.exp(2j * math.pi * (k + 0.5) / bins) for k, c in enumerate(h)) / n
    return abs(z), math.degrees(cmath.phase(z)) / 2 % 180


def anisotropy_table(runs, folder):
    pooled, lacking = pool_histograms(runs, folder, 0)
    out = []
    if pooled:
        counts = {}
        for stages in runs.values():
            if 0 in stages and jammed(stages, 0) and math.isinf(friction_value(stages[0]["friction"])):
                phi = number(stages[0]["area_fraction"])
                counts[phi] = counts.get(phi, 0) + 1
        out += ["| phi (mu = inf) | jammed runs pooled | stressed contacts | anisotropy abs<exp(2i theta)> "
                "| axis (degrees) |", "|---|---:|---:|---:|---:|"]
        for phi, h in sorted(pooled.items()):
            if sum(h) == 0:
                continue
            a, axis = anisotropy(h)
            out.append(f"| {phi_text(phi)} | {counts[phi]} | {sum(h)} | {a:.3f} | {axis:.0f} |")
    if lacking:
        if out:
            out.append("")
        out.append(f"The orientation histograms of {len(lacking)} jammed mu = inf runs are not in the tables "
                   "given (older sweep tables carry no orientation_histogram column; the run folders' "
                   "summary.json files have them).")
    return "\n".join(out)


def jammed_states_table(source):
    """Per area fraction of a reversal sweep at mu = inf: the anisotropy of the contacts between
    stressed particles in the first and the second jammed state (pooled over the runs jammed in
    that stage) and how many of the first state's stressed particles are stressed in the second
    (runs jammed in both), against the fraction a random choice of the second set would give."""
    first, second = pooled_histograms(source, 0), pooled_histograms(source, 1)
    rows = {}
    for r in jammed_states.overlaps(source):
        rows.setdefault(number(r["area_fraction"]), []).append(r)
    out = ["| phi (mu = inf) | anisotropy, first jammed (runs; axis) | anisotropy, second jammed (runs; axis) "
           "| first state's stressed particles stressed in the second | at random |",
           "|---|---|---|---|---|"]
    runs = by_run(sweep_rows(source))
    for phi in sorted(set(first) | set(second)):
        cells = []
        for stage, pooled in ((0, first), (1, second)):
            n = sum(1 for s in runs.values() if number(s[0]["area_fraction"]) == phi and jammed(s, stage))
            if phi in pooled and sum(pooled[phi]):
                a, axis = anisotropy(pooled[phi])
                cells.append(f"{a:.3f} ({n}; {axis:.0f})")
            else:
                cells.append("-")
        members = rows.get(phi, [])
        both = cell([number(r["both_over_first"]) for r in members])
        chance = cell([number(r["chance"]) for r in members])
        out.append(f"| {phi_text(phi)} | {cells[0]} | {cells[1]} | {both} | {chance} |")
    return "\n".join(out) + "\n"


def tables(sources):
    runs, folder = load(sources)
    return results_table(runs) + "\n\n" + anisotropy_table(runs, folder) + "\n"


def main():
    if len(sys.argv) < 2:
        sys.stderr.write(__doc__)
        sys.exit(2)
    sys.stdout.write(tables(sys.argv[1:]))


if __name__ == "__main__":
    main()
