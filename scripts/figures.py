#!/usr/bin/python3
"""The figures of Seto et al., "Shear jamming and fragility in dense suspensions" (Granular Matter 21,
82 (2019)), from shearjam outputs.

    python3 scripts/figures.py FIG SOURCE_DIR --out PREFIX

FIG is fig2 ... fig6; PREFIX.png and PREFIX.pdf are written. SOURCE_DIR is a run folder (fig2, and
fig4 for one run) or a sweep folder with sweep.tsv (fig3 ... fig6, and fig4 pooled over seeds); for
fig3, fig5 and fig6 it may also be a sweep table itself (a copy of sweep.tsv, e.g. the shipped
docs/validation/sweep_*.tsv).

Stage outcomes follow summary.json: a zero-stress stage that came to rest is not jammed. Tables of
older versions, which marked it jammed, are read the same way. Z_min is the minimum over samples at
a fixed strain interval where the table has it (column Z_min_strain_interval); in older tables only
the every-step minimum exists, and the figures say so in their legend.

  fig2  one reversal run: sigma_xy, strain, |gdot| (log) and Z against time (paper Fig. 2).
  fig3  mu = inf sweep: gamma_J^(1), gamma_J^(2) against phi; Z of jammed states, Z_min after the
        reversal and the time-averaged Z of unjammed runs against phi, with Z = 3; sigma_xy/P of the
        first jammed state against phi (Fig. 3).
  fig4  stressed particles (P_i > <P>) of the first and second jammed states and the polar
        histograms of the contacts between stressed particles (Fig. 4): for a run, its two states
        superposed; for a sweep folder (or the data folder scripts/jammed_states.py writes from one),
        per area fraction (--phi chooses them, default up to three) both states' networks of the first
        seed jammed twice, their superposition, and both states' histograms pooled over the seeds.
  fig5  phi closest to 0.80: gamma_J^(1) and Z of the first jammed state against mu, and the
        time-averaged Z of the runs that did not jam (Fig. 5).
  fig6  mu = 0 sweep: as fig3 a-b, with Z = 4 (Fig. 6).

Needs Debian's python3-matplotlib (headless: the Agg backend). Run with /usr/bin/python3.
"""
import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def fail(message):
    sys.stderr.write("figures.py: " + message + "\n")
    sys.exit(2)


def read_tsv(path):
    if not os.path.exists(path):
        fail(path + ": no such file")
    with open(path, newline="") as f:
        return list(csv.DictReader(f, delimiter="\t"))


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


def mean_se(values):
    v = [x for x in values if not math.isnan(x)]
    if not v:
        return math.nan, math.nan
    m = sum(v) / len(v)
    se = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1) / len(v)) if len(v) > 1 else 0.0
    return m, se


def friction_value(text):
    """mu as a number: inf stays inf, off/0 is 0."""
    if text in ("off", "0", ""):
        return 0.0
    return number(text)


def sweep_table(source):
    """The sweep table of a sweep folder (SOURCE/sweep.tsv) or the table file itself."""
    return source if os.path.isfile(source) else os.path.join(source, "sweep.tsv")


def sweep_rows(source):
    table = sweep_table(source)
    rows = [r for r in read_tsv(table) if r["status"] == "done"]
    if not rows:
        fail(table + ": no finished runs")
    return rows


def by_run(rows):
    """{run name: {stage index: row}} (names, unlike task numbers, stay unique when the sweep.tsv
    files of several sweeps are concatenated)."""
    runs = {}
    for r in rows:
        runs.setdefault(r["name"], {})[int(r["stage"])] = r
    return runs


def per_phi(runs, select, value):
    """{phi: (mean, se)} of value(stages) over the runs that select(stages) accepts."""
    groups = {}
    for stages in runs.values():
        if 0 not in stages or not select(stages):
            continue
        v = value(stages)
        if v is not None and not math.isnan(v):
            groups.setdefault(number(stages[0]["area_fraction"]), []).append(v)
    return {phi: mean_se(v) for phi, v in sorted(groups.items())}


def plot_series(ax, series, label, marker="o"):
    if not series:
        return
    xs = list(series)
    ax.errorbar(xs, [series[x][0] for x in xs], yerr=[series[x][1] for x in xs], marker=marker, capsize=3,
                label=label, linestyle="-")


def at_rest(stages, k):
    """Stage k had zero stress and its motion stopped. Older tables have no "at_rest" column and
    mark such a stage jammed (end "jammed" at stress 0)."""
    if k not in stages:
        return False
    row = stages[k]
    if row.get("end") == "at_rest":
        return True
    return row.get("end") == "jammed" and number(row["stress"]) == 0


def jammed(stages, k):
    """Stage k shear-jammed: the jamming thresholds held under a nonzero stress."""
    return k in stages and stages[k]["jammed"] == "1" and not at_rest(stages, k)


def zmin_fixed_interval(row):
    """Z_min over samples at a fixed strain interval, or nan where the table has none (older tables,
    whose "Z_min" is the every-step minimum)."""
    return number(row["Z_min"]) if row.get("Z_min_strain_interval") else math.nan


def zmin_every_step(row):
    """The minimum of Z over every integrator step (depends on the step density)."""
    if "Z_min_every_step" in row and row["Z_min_every_step"] != "":
        return number(row["Z_min_every_step"])
    return math.nan if row.get("Z_min_strain_interval") else number(row["Z_min"])


def zmin_series(runs):
    """(value function, legend label) for Z_min after the reversal: the fixed-interval minimum if
    every selected run has it, else the every-step one, labelled as such."""
    rows = [s[1] for s in runs.values() if jammed(s, 0) and 1 in s]
    if rows and all(r.get("Z_min_strain_interval") for r in rows):
        return (lambda s: zmin_fixed_interval(s[1])), r"$Z_{min}$ after reversal"
    return (lambda s: zmin_every_step(s[1])), r"$Z_{min}$ after reversal (every step)"


def fig2(source, fig, options):
    rows = read_tsv(os.path.join(source, "timeseries.tsv"))
    t = [number(r["time"]) for r in rows]
    panels = [("sigma_xy", r"$\sigma_{xy}$", False), ("strain", r"$\gamma$", False),
              ("shear_rate", r"$|\dot\gamma|$", True), ("Z_nonrattler", "Z", False)]
    axes = fig.subplots(len(panels), 1, sharex=True)
    for ax, (column, label, log) in zip(axes, panels):
        y = [abs(number(r[column])) if log else number(r[column]) for r in rows]
        if log:
            ax.set_yscale("log")
            pairs = [(a, b) for a, b in zip(t, y) if b > 0]
            ax.plot([p[0] for p in pairs], [p[1] for p in pairs], lw=1)
        else:
            ax.plot(t, y, lw=1)
        ax.set_ylabel(label)
    axes[-1].axhline(3, color="gray", ls="--", lw=0.8)
    axes[-1].set_xlabel(r"time ($t_0$)")
    axes[0].set_title("stress reversal: " + os.path.basename(os.path.normpath(source)))


def phi_panels(a, b, runs, isostatic):
    plot_series(a, per_phi(runs, lambda s: jammed(s, 0), lambda s: abs(number(s[0]["strain"]))), r"$\gamma_J^{(1)}$")
    plot_series(a, per_phi(runs, lambda s: jammed(s, 0) and jammed(s, 1), lambda s: abs(number(s[1]["strain"]))),
                r"$\gamma_J^{(2)}$", "s")
    a.set_yscale("log")
    a.set_xlabel(r"$\phi$")
    a.set_ylabel("jamming strain")
    a.legend()
    plot_series(b, per_phi(runs, lambda s: jammed(s, 0), lambda s: number(s[0]["Z"])), "Z (jammed)")
    zmin, zmin_label = zmin_series(runs)
    plot_series(b, per_phi(runs, lambda s: jammed(s, 0) and 1 in s, zmin), zmin_label, "v")
    plot_series(b, per_phi(runs, lambda s: not jammed(s, 0), lambda s: number(s[0]["Z_time_average"])),
                r"$\langle Z\rangle$ (unjammed)", "s")
    b.axhline(isostatic, color="gray", ls="--", lw=0.8)
    b.set_xlabel(r"$\phi$")
    b.set_ylabel("Z")
    b.legend()


def fig3(source, fig, options):
    runs = {k: v for k, v in by_run(sweep_rows(source)).items() if math.isinf(friction_value(v[0]["friction"]))}
    if not runs:
        fail(source + ": no mu = inf runs in sweep.tsv")
    fig.set_size_inches(13, 4)
    a, b, c = fig.subplots(1, 3)
    phi_panels(a, b, runs, 3)
    fig.suptitle(r"$\mu = \infty$")
    plot_series(c, per_phi(runs, lambda s: jammed(s, 0), lambda s: number(s[0]["sigma_xy_over_P"])), "jammed")
    c.set_xlabel(r"$\phi$")
    c.set_ylabel(r"$\sigma_{xy}/P$")


def fig6(source, fig, options):
    runs = {k: v for k, v in by_run(sweep_rows(source)).items() if friction_value(v[0]["friction"]) == 0}
    if not runs:
        fail(source + ": no mu = 0 runs in sweep.tsv")
    fig.set_size_inches(9, 4)
    phi_panels(*fig.subplots(1, 2), runs, 4)
    fig.suptitle(r"$\mu = 0$")


def fig5(source, fig, options):
    """gamma_J^(1) and Z of the first jammed state against mu, and beside Z the time-averaged Z of
    the runs whose first stage did not jam (Fig. 5b); mu = inf and mu = 0 drawn at the ends of the
    log axis."""
    runs = by_run(sweep_rows(source))
    phis = sorted({number(s[0]["area_fraction"]) for s in runs.values()})
    phi = min(phis, key=lambda p: abs(p - 0.80))
    jam, flow = {}, {}
    for s in runs.values():
        if number(s[0]["area_fraction"]) == phi:
            (jam if jammed(s, 0) else flow).setdefault(friction_value(s[0]["friction"]), []).append(s)
    finite = sorted({m for m in list(jam) + list(flow) if 0 < m < math.inf}) or [1.0]
    top, bottom = 2 * finite[-1], finite[0] / 2
    x = lambda m: top if math.isinf(m) else (bottom if m == 0 else m)  # noqa: E731
    fig.set_size_inches(9, 4)
    a, b = fig.subplots(1, 2)
    for ax, panels in ((a, [(jam, lambda s: abs(number(s[0]["strain"])), r"$\gamma_J^{(1)}$", "o")]),
                       (b, [(jam, lambda s: number(s[0]["Z"]), "Z (jammed)", "o"),
                            (flow, lambda s: number(s[0]["Z_time_average"]), r"$\langle Z \rangle$ (not jammed)", "s")])):
        for groups, value, label, marker in panels:
            series = {x(m): mean_se([value(s) for s in groups[m]]) for m in groups}
            plot_series(ax, dict(sorted(series.items())), label, marker)
        ax.set_xscale("log")
        ax.set_xlabel(r"$\mu$ ($\infty$ drawn at %g, 0 at %g)" % (top, bottom))
        ax.legend(fontsize=8)
    a.set_ylabel(r"$\gamma_J^{(1)}$")
    b.set_ylabel("Z")
    fig.suptitle(r"$\phi$ = %g" % phi)


def read_snapshot(path):
    with open(path) as f:
        n = int(f.readline())
        header = f.readline()
        props = header.split("Properties=")[1].split()[0].split(":")
        names, k = [], 0
        while k < len(props):
            names += [props[k]] * int(props[k + 2])
            k += 3
        rows = [f.readline().split() for _ in range(n)]
    col = {name: names.index(name) for name in ("id", "pos", "radius", "stressed")}
    lattice = [float(v) for v in header.split('Lattice="')[1].split('"')[0].split()]
    p = col["pos"]
    return {int(r[col["id"]]): (float(r[p]), float(r[p + 1]), float(r[col["radius"]]), r[col["stressed"]] == "1")
            for r in rows}, lattice[0]


def stage_end_snapshot(source, stage):
    folder = os.path.join(source, "snapshots")
    names = sorted(f for f in os.listdir(folder) if f.endswith(".xyz") and "_stage%d_jammed" % stage in f)
    return os.path.join(folder, names[-1]) if names else None


def polar(ax, counts, label, colour=None):
    bins = len(counts)
    width = math.pi / bins
    total = max(sum(counts), 1)
    angles = [(k + 0.5) * width for k in range(bins)]
    # Contacts are undirected: each bin also covers its opposite direction.
    ax.bar(angles + [a + math.pi for a in angles], [c / total for c in counts] * 2, width=width, alpha=0.6,
           label=label, color=colour)


def run_histogram(stages, stage, folder):
    """The orientation histogram of the contacts between stressed particles at the end of stage
    `stage` of one run: the table's orientation_histogram column, or the run's summary.json in the
    sweep folder `folder` (older tables); None where neither has it."""
    text = stages[stage].get("orientation_histogram", "")
    if text:
        return [int(x) for x in text.split()]
    summary = os.path.join(folder, "runs", stages[0]["name"], "summary.json") if folder else ""
    if not os.path.isfile(summary):
        return None
    return json.load(open(summary))["stages"][stage].get("orientation_histogram") or None


def pool_histograms(runs, folder, stage):
    """({phi: histogram}, names of the runs without one): the contacts between stressed particles
    in the jammed stage `stage` (0: first, 1: second) of the mu = inf runs {name: stages}, pooled
    over the seeds; folder[name] is the run's sweep folder (None for a table alone)."""
    pooled, lacking = {}, set()
    for name, stages in runs.items():
        if not (0 in stages and math.isinf(friction_value(stages[0]["friction"])) and jammed(stages, stage)):
            continue
        h = run_histogram(stages, stage, folder[name])
        if not h:
            lacking.add(name)
            continue
        phi = number(stages[0]["area_fraction"])
        pooled[phi] = [x + y for x, y in zip(pooled.get(phi, [0] * len(h)), h)]
    return pooled, lacking


def pooled_histograms(source, stage):
    """pool_histograms over one sweep folder or table: {phi: histogram}."""
    runs = by_run(sweep_rows(source))
    folder = None if os.path.isfile(source) else source
    return pool_histograms(runs, {name: folder for name in runs}, stage)[0]


def draw_stressed(ax, side, layers):
    """Discs of the stressed particles, wrapped into the box: layers of ({id: (x, y, r)}, colour)."""
    for particles, colour in layers:
        for x, y, r in particles.values():
            ax.add_patch(plt.Circle((x % side, y % side), r, color=colour, lw=0))
    ax.set_xlim(0, side)
    ax.set_ylim(0, side)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])


def fig4_run(source, fig):
    first, second = stage_end_snapshot(source, 0), stage_end_snapshot(source, 1)
    if not first:
        fail(source + ": no snapshot of a jammed first stage (snapshots/NNNN_stage0_jammed.xyz)")
    a = fig.add_subplot(1, 2, 1)
    for path, colour, label in ((first, "tab:red", "first jammed"), (second, "tab:blue", "second jammed")):
        if not path:
            continue
        particles, side = read_snapshot(path)
        for i, (x, y, r, stressed) in particles.items():
            if stressed:
                a.add_patch(plt.Circle((x % side, y % side), r, color=colour, alpha=0.45, lw=0))
        a.plot([], [], "o", color=colour, alpha=0.45, label=label)
    a.set_aspect("equal")
    a.autoscale()
    a.legend(loc="upper right", fontsize=8)
    a.set_title("stressed particles (overlap: both)")
    summary = json.load(open(os.path.join(source, "summary.json")))
    b = fig.add_subplot(1, 2, 2, projection="polar")
    for k, label in ((0, "first"), (1, "second")):
        if k < len(summary["stages"]) and summary["stages"][k].get("orientation_histogram"):
            polar(b, summary["stages"][k]["orientation_histogram"], label)
    b.legend(fontsize=8)
    b.set_title("stressed contacts")


def fig4(source, fig, options):
    """One run: its two states superposed. A sweep folder, or a data folder written by
    scripts/jammed_states.py: the paper's Fig. 4 for each chosen phi (a column): the stressed
    particles of the first and of the second jammed state of the first seed jammed twice (a), the
    two superposed at the second state's positions, purple where stressed in both (b), and the
    orientations of the contacts between stressed particles in both states, pooled over the seeds (c)."""
    if os.path.isfile(source):
        fail(source + ": fig4 needs a run folder, a sweep folder or a jammed-states data folder")
    if not os.path.exists(os.path.join(source, "sweep.tsv")):
        fig.set_size_inches(10, 5)
        return fig4_run(source, fig)
    import jammed_states  # the networks and overlaps, from run folders or shipped files
    pooled = [pooled_histograms(source, k) for k in (0, 1)]
    if not pooled[0]:
        fail(source + ": no jammed mu = inf run with an orientation histogram")
    chosen = options.phi or sorted(pooled[0])[:: max(1, len(pooled[0]) // 3)][:3]
    missing = [p for p in chosen if p not in pooled[0]]
    if missing:
        fail(source + ": no jammed mu = inf run with an orientation histogram at phi = " +
             ", ".join("%g" % p for p in missing))
    nets = jammed_states.networks(source, chosen)
    fig.set_size_inches(3.2 * len(chosen), 12.5 if nets else 3.6)
    rows = 4 if nets else 1
    for k, phi in enumerate(chosen):
        if nets:
            if phi in nets:
                name, first, second, side = nets[phi]
                s1 = {i: p[:3] for i, p in first.items() if p[3]}
                s2 = {i: p[:3] for i, p in second.items() if p[3]}
                both = {i: second[i][:3] for i in s1.keys() & s2.keys()}
                only2 = {i: p for i, p in s2.items() if i not in both}
                only1 = {i: second[i][:3] for i in s1 if i not in both}
                for row, (layers, title) in enumerate((
                        ([(s1, "black")], r"$\phi$ = %g: first jammed ($+\sigma'$)" % phi),
                        ([(s2, "black")], r"second jammed ($-\sigma'$)"),
                        ([(only1, "tab:blue"), (only2, "tab:red"), (both, "purple")],
                         "first (blue), second (red), both (purple)"))):
                    ax = fig.add_subplot(rows, len(chosen), row * len(chosen) + k + 1)
                    draw_stressed(ax, side, layers)
                    ax.set_title(title, fontsize=9)
                fig.axes[-3].set_xlabel(name, fontsize=7)
            else:
                ax = fig.add_subplot(rows, len(chosen), k + 1)
                ax.axis("off")
                ax.text(0.5, 0.5, r"$\phi$ = %g: no run jammed twice" % phi, ha="center", transform=ax.transAxes)
        ax = fig.add_subplot(rows, len(chosen), (rows - 1) * len(chosen) + k + 1, projection="polar")
        for stage, label, colour in ((0, "first", "tab:blue"), (1, "second", "tab:red")):
            if phi in pooled[stage]:
                polar(ax, pooled[stage][phi], label, colour)
        ax.tick_params(labelsize=6)
        ax.set_title(r"$\phi$ = %g: stressed contacts" % phi, fontsize=9)
        ax.legend(fontsize=7, loc="lower right")


FIGURES = {"fig2": fig2, "fig3": fig3, "fig4": fig4, "fig5": fig5, "fig6": fig6}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("figure", choices=sorted(FIGURES))
    parser.add_argument("source")
    parser.add_argument("--out", required=True, help="PREFIX: writes PREFIX.png and PREFIX.pdf")
    parser.add_argument("--phi", type=float, nargs="+",
                        help="fig4 of a sweep: the area fractions to pool (default: up to three, evenly spread)")
    args = parser.parse_args()
    if not os.path.isdir(args.source) and not (args.source.endswith(".tsv") and os.path.isfile(args.source)):
        fail(args.source + ": not a run or sweep folder, nor a sweep table (.tsv)")
    fig = plt.figure(figsize=(7, 8) if args.figure == "fig2" else (9, 4), constrained_layout=True)
    FIGURES[args.figure](args.source, fig, args)  # each figure reads the options it has
    for ext in ("png", "pdf"):
        # No creation date in the PDF: the same data give the same file, so redrawn figures do not
        # show up as changes.
        fig.savefig(args.out + "." + ext, dpi=150, metadata={"CreationDate": None} if ext == "pdf" else None)
    print("wrote %s.png and %s.pdf" % (args.out, args.out))


if __name__ == "__main__":
    main()
