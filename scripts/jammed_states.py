#!/usr/bin/python3
"""The first and the second jammed state of a reversal sweep (Seto et al. 2019, Fig. 4): which
particles carry the stress in each, how many of them are the same, and the orientation of the
contacts between them.

    python3 scripts/jammed_states.py SWEEP_FOLDER --out DATA_FOLDER [--phi 0.77 0.83 0.85]

SWEEP_FOLDER is what `shearjam sweep --out` wrote (sweep.tsv and runs/, each run with the snapshots
NNNN_stage0_jammed.xyz and NNNN_stage1_jammed.xyz). DATA_FOLDER receives the small text files that
let docs/validation.md's Fig. 2, Fig. 4 and its tables be redrawn without the run folders:

  sweep.tsv              a copy of the sweep table (the orientation histograms of both states);
  stressed_overlap.tsv   per run jammed in both sheared stages: the stressed particles
                         (P_i > <P>) of each state, those stressed in both, and the chance level;
  networks/NAME.tsv      for the first seed at each --phi jammed in both stages: every particle's
                         radius, position and stressed flag in both states (Fig. 4a, b);
  fig2/NAME/timeseries.tsv  the time series of the run at phi = 0.77, seed 1 (Fig. 2).

The same functions read DATA_FOLDER back (figures.py fig4, validation_report.py), so the figure
drawn from the run folders and the one drawn from the shipped files are the same.
"""
import argparse
import csv
import math
import os
import shutil
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from figures import by_run, fail, jammed, number, read_snapshot, stage_end_snapshot, sweep_rows  # noqa: E402

OVERLAP_COLUMNS = ["name", "area_fraction", "seed", "particles", "stressed_first", "stressed_second",
                   "stressed_both", "both_over_first", "chance"]
NETWORK_COLUMNS = ["id", "radius", "x_first", "y_first", "stressed_first", "x_second", "y_second",
                   "stressed_second"]


def twice_jammed(source):
    """[(name, stages)] of the runs whose first and second stages both shear-jammed."""
    runs = by_run(sweep_rows(source))
    return sorted(((name, s) for name, s in runs.items() if jammed(s, 0) and jammed(s, 1)),
                  key=lambda kv: (number(kv[1][0]["area_fraction"]), int(kv[1][0]["seed"])))


def states(run_folder):
    """(first, second, box side): {id: (x, y, radius, stressed)} of both jammed states."""
    paths = [stage_end_snapshot(run_folder, k) for k in (0, 1)]
    if not all(paths):
        fail(run_folder + ": needs the snapshots of both jammed stages (snapshots/NNNN_stageK_jammed.xyz)")
    (first, side), (second, _) = read_snapshot(paths[0]), read_snapshot(paths[1])
    return first, second, side


def overlap_row(name, stages, first, second):
    s1 = {i for i, p in first.items() if p[3]}
    s2 = {i for i, p in second.items() if p[3]}
    both = len(s1 & s2)
    # The fraction of the first set still stressed if the second were drawn at random.
    chance = len(s2) / len(second)
    return {"name": name, "area_fraction": stages[0]["area_fraction"], "seed": stages[0]["seed"],
            "particles": len(first), "stressed_first": len(s1), "stressed_second": len(s2),
            "stressed_both": both, "both_over_first": "%.4f" % (both / len(s1) if s1 else math.nan),
            "chance": "%.4f" % chance}


def write_tsv(path, columns, rows, comment=None):
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        if comment:
            f.write("# " + comment + "\n")
        writer = csv.DictWriter(f, fieldnames=columns, delimiter="\t", lineterminator="\n")
        writer.writeheader()
        writer.writerows(rows)
    os.replace(tmp, path)


def copy_atomically(source, target):
    shutil.copyfile(source, target + ".tmp")
    os.replace(target + ".tmp", target)


def network_rows(first, second):
    return [{"id": i, "radius": "%g" % first[i][2],
             "x_first": "%.10g" % first[i][0], "y_first": "%.10g" % first[i][1], "stressed_first": int(first[i][3]),
             "x_second": "%.10g" % second[i][0], "y_second": "%.10g" % second[i][1],
             "stressed_second": int(second[i][3])} for i in sorted(first)]


def read_network(path):
    """(first, second, box side) from a networks/NAME.tsv file, as states() gives them."""
    with open(path) as f:
        side = float(f.readline().split("box side")[1].split(",")[0])
        rows = list(csv.DictReader(f, delimiter="\t"))
    first = {int(r["id"]): (float(r["x_first"]), float(r["y_first"]), float(r["radius"]), r["stressed_first"] == "1")
             for r in rows}
    second = {int(r["id"]): (float(r["x_second"]), float(r["y_second"]), float(r["radius"]),
                             r["stressed_second"] == "1") for r in rows}
    return first, second, side


def networks(source, phis):
    """{phi: (run name, first, second, side)}: the first seed at each phi jammed in both stages,
    from the run folders (a sweep folder with runs/) or from networks/ (a shipped data folder)."""
    chosen = {}
    for name, stages in twice_jammed(source):
        phi = number(stages[0]["area_fraction"])
        if phi in phis and phi not in chosen:
            shipped = os.path.join(source, "networks", name + ".tsv")
            if os.path.isfile(shipped):
                chosen[phi] = (name,) + read_network(shipped)
            elif os.path.isdir(os.path.join(source, "runs", name)):
                chosen[phi] = (name,) + states(os.path.join(source, "runs", name))
    return chosen


def overlaps(source):
    """The rows of stressed_overlap.tsv: read from the data folder, or computed from the runs."""
    shipped = os.path.join(source, "stressed_overlap.tsv")
    if os.path.isfile(shipped) and not os.path.isdir(os.path.join(source, "runs")):
        with open(shipped) as f:
            return list(csv.DictReader((line for line in f if not line.startswith("#")), delimiter="\t"))
    return [overlap_row(name, stages, *states(os.path.join(source, "runs", name))[:2])
            for name, stages in twice_jammed(source)]


def ship(source, out, phis):
    if not os.path.isdir(os.path.join(source, "runs")):
        fail(source + ": not a sweep folder with runs/")
    os.makedirs(os.path.join(out, "networks"), exist_ok=True)
    copy_atomically(os.path.join(source, "sweep.tsv"), os.path.join(out, "sweep.tsv"))
    write_tsv(os.path.join(out, "stressed_overlap.tsv"), OVERLAP_COLUMNS, overlaps(source),
              "stressed particles (P_i > <P>) of the first and second jammed states; chance: the fraction "
              "of the first set stressed again if the second set were drawn at random")
    for phi, (name, first, second, side) in sorted(networks(source, phis).items()):
        write_tsv(os.path.join(out, "networks", name + ".tsv"), NETWORK_COLUMNS, network_rows(first, second),
                  "%s: box side %.8f, positions in the first and the second jammed state" % (name, side))
    runs = os.path.join(source, "runs")
    reversal = sorted(n for n in os.listdir(runs) if "_phi0.77_" in n and n.endswith("_seed1"))
    if reversal:
        folder = os.path.join(out, "fig2", reversal[0])
        os.makedirs(folder, exist_ok=True)
        copy_atomically(os.path.join(runs, reversal[0], "timeseries.tsv"), os.path.join(folder, "timeseries.tsv"))
    print("wrote %s: sweep.tsv, stressed_overlap.tsv, networks/ (%s)%s" %
          (out, ", ".join("%g" % p for p in sorted(networks(out, phis))),
           ", fig2/%s/timeseries.tsv" % reversal[0] if reversal else ""))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("source", help="a reversal sweep folder (sweep.tsv and runs/)")
    parser.add_argument("--out", required=True, help="the data folder to write")
    parser.add_argument("--phi", type=float, nargs="+", default=[0.77, 0.83, 0.85],
                        help="area fractions whose networks are written (Fig. 4a, b)")
    args = parser.parse_args()
    ship(args.source, args.out, args.phi)


if __name__ == "__main__":
    main()
