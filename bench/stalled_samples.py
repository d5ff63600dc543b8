#!/usr/bin/env python3
"""Stretches of a run where the sampled shear rate and the strain disagree: two consecutive samples
of one stage more than 100 t0 apart, |shear rate| above the jam threshold (1e-8) at both, while the
strain moves by less than 1 % of what the smaller rate would move it over that time. A state the
integrator accepted without solving its step looks like this (docs/performance.md, "Newton's
convergence test"). Prints per time series the longest such stretch.
Usage: bench/stalled_samples.py RUN/timeseries.tsv ..."""
import csv
import sys

for path in sys.argv[1:]:
    rows = list(csv.DictReader(open(path), delimiter="\t"))
    longest, where = 0.0, None
    for a, b in zip(rows, rows[1:]):
        if a["stage"] != b["stage"]:
            continue
        dt = float(b["time"]) - float(a["time"])
        rate = min(abs(float(a["shear_rate"])), abs(float(b["shear_rate"])))
        if dt < 100 or rate < 1e-8:
            continue
        if abs(float(b["strain"]) - float(a["strain"])) < 0.01 * rate * dt and dt > longest:
            longest, where = dt, f"stage {a['stage']} from t = {float(a['time']):.6g}, rates {a['shear_rate']} {b['shear_rate']}"
    print(f"{path}\t{'stalled' if where else 'ok'}\t{longest:.6g}\t{where or ''}")
