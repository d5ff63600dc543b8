#!/usr/bin/python3
"""The table of docs/validation/reloading/README.md: what a suspension does when the stress comes
back after a zero-stress stage (Seto et al. 2019, Sec. 3: "If stress is applied in the same
direction again, the system will not flow because the contact network remains").

    python3 scripts/reloading_tables.py LABEL SOURCE [LABEL SOURCE ...] > table.md

A SOURCE is a sweep folder or a sweep table (sweep.tsv) of three-stage runs: stress +1 until
jammed, 0 until at rest, then +1 (same direction) or -1 (opposite); LABEL names the row group
(e.g. "same, k_n = 150"). One row per label and area fraction, "mean ± standard error (n)" over the
runs whose first stage jammed: gamma_J(1); the sigma = 0 stage's recovery strain |gamma_0| (how
far it moved back, at rest in every counted run); the third stage's strain |gamma_3| to its jam,
and how many third stages jammed, with the 95 % Wilson interval; the ratios |gamma_3| / |gamma_0|
and |gamma_3| / gamma_J(1), run by run.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from figures import at_rest, by_run, jammed, number, sweep_rows  # noqa: E402
from validation_tables import cell, fraction_cell, strain_cell  # noqa: E402


def rows_of(label, source):
    groups = {}
    for stages in by_run(sweep_rows(source)).values():
        if not all(k in stages for k in (0, 1, 2)) or not jammed(stages, 0):
            continue
        groups.setdefault(number(stages[0]["area_fraction"]), []).append(stages)
    out = []
    for phi in sorted(groups):
        runs = groups[phi]
        gj = [abs(number(s[0]["strain"])) for s in runs]
        rec = [abs(number(s[1]["strain"])) for s in runs]
        third = [abs(number(s[2]["strain"])) for s in runs]
        rested = sum(at_rest(s, 1) for s in runs)
        jams = sum(jammed(s, 2) for s in runs)
        out.append(f"| {label} | {phi:.2f} | {len(runs)} | {strain_cell(gj)} | {strain_cell(rec)} ({rested} at rest) | "
                   f"{strain_cell(third)} | {fraction_cell(jams, len(runs))} | "
                   f"{cell([t / r for t, r in zip(third, rec)], 2)} | {cell([t / g for t, g in zip(third, gj)], 2)} |")
    return out


def main():
    args = sys.argv[1:]
    if not args or len(args) % 2:
        sys.exit(__doc__)
    print("| runs | phi | n | gamma_J(1) | recovery abs(gamma_0) | third stage abs(gamma_3) | third stage jammed [95 % CI] "
          "| gamma_3 / gamma_0 | gamma_3 / gamma_J(1) |")
    print("|---|---:|---:|---|---|---|---|---|---|")
    for label, source in zip(args[::2], args[1::2]):
        for line in rows_of(label, source):
            print(line)


if __name__ == "__main__":
    main()
