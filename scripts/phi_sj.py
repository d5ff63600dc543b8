#!/usr/bin/python3
"""The shear-jamming threshold of a phi_SJ sweep: where half the runs' first stage jams.

    python3 scripts/phi_sj.py SOURCE [SOURCE ...]

A SOURCE is a sweep folder or a sweep table (docs/validation/phi_sj/sweep_N*.tsv). For each N and
mu: the first-stage jam fraction at every area fraction with its 95 % Wilson interval, and phi_SJ,
where the fraction crosses 1/2, interpolated linearly between the two area fractions that bracket
the crossing. Its interval is where the Wilson bounds cross 1/2 (the upper bound gives the lower
end, the lower bound the upper end); an end that no bracket gives (the fraction never falls below,
or never rises above, 1/2 in the grid run) is written as a bound on the grid: "< 0.76", "> 0.80".
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from figures import by_run, friction_value, jammed, number, sweep_rows  # noqa: E402
from validation_tables import fraction_cell, phi_text, wilson  # noqa: E402


def crossing(points):
    """The phi where the piecewise-linear curve [(phi, f)] first reaches 1/2 from below, or None."""
    for (p0, f0), (p1, f1) in zip(points, points[1:]):
        if f0 < 0.5 <= f1:
            return p0 + (p1 - p0) * (0.5 - f0) / (f1 - f0)
    return None


def threshold(fractions):
    """phi_SJ and its interval from {phi: (k, n)}, as text: the crossings of the jam fraction and of
    its Wilson bounds (the upper bound crosses first: the interval's low end)."""
    phis = sorted(fractions)
    curves = [[(p, f(*fractions[p])) for p in phis] for f in
              (lambda k, n: k / n, lambda k, n: wilson(k, n)[1], lambda k, n: wilson(k, n)[0])]
    texts = []
    for curve in curves:
        x = crossing(curve)
        if x is not None:
            texts.append(f"{x:.4f}")
        elif curve[0][1] >= 0.5:
            texts.append("< " + phi_text(phis[0]))  # half or more jam already at the lowest phi run
        else:
            texts.append("> " + phi_text(phis[-1]))  # fewer than half jam up to the highest
    return texts


def report(sources):
    groups = {}
    for source in sources:
        for stages in by_run(sweep_rows(source)).values():
            if 0 not in stages:
                continue
            key = (int(stages[0]["particles"]), friction_value(stages[0]["friction"]))
            phi = number(stages[0]["area_fraction"])
            k, n = groups.setdefault(key, {}).get(phi, (0, 0))
            groups[key][phi] = (k + jammed(stages, 0), n + 1)
    out = []
    for (n_particles, mu), fractions in sorted(groups.items()):
        phis = sorted(fractions)
        mu_text = "inf" if math.isinf(mu) else f"{mu:g}"
        cells = ", ".join(f"{phi_text(p)}: {fraction_cell(*fractions[p])}" for p in phis)
        est, low, high = threshold(fractions)
        out.append(f"N = {n_particles}, mu = {mu_text}: first-stage jams {cells}")
        out.append(f"  phi_SJ = {est} [{low}, {high}]")
    return "\n".join(out) + "\n"


def main():
    if len(sys.argv) < 2:
        sys.stderr.write(__doc__)
        sys.exit(2)
    sys.stdout.write(report(sys.argv[1:]))


if __name__ == "__main__":
    main()
