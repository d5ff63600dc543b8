#!/usr/bin/python3
"""Work-precision of the two integration routes, BDF (CVODE) and explicit Euler (the paper's scheme).

Short runs, before the trajectories part chaotically: N = 256 discs at phi = 0.80 and 0.84, mu = inf
and 0.5. A contact-free start has no contacts for the first few per cent of strain, so each scene
starts from a pre-sheared state (BDF at rtol 1e-7 from the random packing, stress +1, to strain
0.07 at phi = 0.80 and 0.012 at 0.84, where contact networks are forming; its final configuration,
springs at zero). Then one stage of stress +1 for a fixed time T (chosen per scene so that the
strain grows by about 0.01). Every run ends exactly at T, so the states compare directly. The reference is BDF at rtol
1e-11 (max order 5), checked against 1e-10; then BDF at rtol 1e-3 ... 1e-9 with max order 2 and 5,
and explicit Euler at several displacement caps (its step bound scaled with the cap, 10 t0 per a as
in the defaults). Errors at T against the reference: max and RMS
position error (in a, Lees-Edwards minimum image), strain and shear rate; costs: wall seconds, RHS
evaluations (one factorisation of R each) and all factorisations (RHS and roots).

Writes docs/work_precision.tsv and docs/work_precision.{png,pdf}; prints the table and the observed
order of each method (slope of log error against log RHS evaluations).

Usage: bench/work_precision.py [--quick] [--docs DIR] [--keep DIR]
  --quick: two scenes, fewer points (a minute or two; for trying the script)
Environment: SHEARJAM (the binary; default build/shearjam).
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
BINARY = os.environ.get("SHEARJAM", os.path.join(HERE, "..", "build", "shearjam"))
N = 256
STRAIN_INCREMENT = 0.01
PRESTRAIN = {0.80: 0.07, 0.84: 0.012}


def run(out, overrides):
    if os.path.exists(os.path.join(out, "summary.json")):
        return load(out)
    args = [BINARY, "run", "--quiet", "--overwrite", "--out", out]
    for key, value in overrides.items():
        args += ["--set", f"{key}={value}"]
    subprocess.run(args, check=True)
    return load(out)


def load(out):
    summary = json.load(open(os.path.join(out, "summary.json")))
    with open(os.path.join(out, "timeseries.tsv")) as f:
        rows = [line.rstrip("\n").split("\t") for line in f]
    last = dict(zip(rows[0], rows[-1]))
    conf = read_configuration(os.path.join(out, "final.conf"))
    return dict(summary=summary, shear_rate=float(last["shear_rate"]), **conf)


def read_configuration(path):
    box, strain, xy = None, None, []
    for line in open(path):
        parts = line.split()
        if not parts or parts[0].startswith("#"):
            continue
        if parts[0] == "box":
            box = (float(parts[1]), float(parts[2]))
        elif parts[0] == "strain":
            strain = float(parts[1])
        elif parts[0] == "particles":
            continue
        else:
            xy.append((float(parts[2]), float(parts[3])))
    return dict(box=box, strain=strain, xy=xy)


def errors(result, reference):
    lx, ly = reference["box"]
    shift = reference["strain"] * ly
    worst, squares = 0.0, 0.0
    for (x, y), (xr, yr) in zip(result["xy"], reference["xy"]):
        dy = y - yr
        images = round(dy / ly)
        dy -= images * ly
        dx = x - xr - images * shift  # an image across y is displaced by gamma L_y
        dx -= lx * round(dx / lx)
        d2 = dx * dx + dy * dy
        worst = max(worst, math.sqrt(d2))
        squares += d2
    return dict(max_position=worst, rms_position=math.sqrt(squares / len(reference["xy"])),
                strain=abs(result["strain"] - reference["strain"]),
                shear_rate=abs(result["shear_rate"] - reference["shear_rate"]))


def scene_overrides(work, phi, mu):
    shared = {"system.particles": N, "system.area_fraction": phi, "system.seed": 1, "protocol.stage": 1}
    pre = run(f"{work}/pre-phi{phi}", {**shared, "protocol.max_strain": PRESTRAIN[phi], "integrator.rtol": "1e-7"})
    if pre["summary"]["stages"][0]["end"] != "strain_limit":
        sys.exit(f"the pre-shear at phi = {phi} ended {pre['summary']['stages'][0]['end']}, not at its strain")
    return {**shared, "system.configuration": f"{work}/pre-phi{phi}/final.conf", "effects.friction": mu,
            "protocol.max_strain": 1}


def observed_order(points):
    """Least-squares slope of log(max position error) against log(RHS evaluations), negated."""
    pts = [(math.log(p["rhs_evals"]), math.log(p["max_position"])) for p in points if p["max_position"] > 0]
    if len(pts) < 2:
        return float("nan")
    mx = sum(x for x, _ in pts) / len(pts)
    my = sum(y for _, y in pts) / len(pts)
    sxx = sum((x - mx) ** 2 for x, _ in pts)
    return -sum((x - mx) * (y - my) for x, y in pts) / sxx if sxx > 0 else float("nan")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--docs", default=os.path.join(HERE, "..", "docs"))
    parser.add_argument("--keep", default=None, help="keep the runs here (and reuse finished ones)")
    a = parser.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix="work-precision-")
    scenes = [(0.80, "inf"), (0.84, "inf"), (0.80, "0.5"), (0.84, "0.5")]
    rtols = ["1e-3", "1e-4", "1e-5", "1e-6", "1e-7", "1e-8", "1e-9"]
    caps = ["3e-3", "1e-3", "3e-4", "1e-4", "3e-5"]
    if a.quick:
        scenes, rtols, caps = scenes[:1] + scenes[2:3], ["1e-3", "1e-5", "1e-7"], ["3e-3", "1e-3"]

    table = []
    for phi, mu in scenes:
        name = f"phi{phi}-mu{mu}"
        base = scene_overrides(work, phi, mu)
        # T: the time at which a BDF run at the default rtol has added the strain increment.
        probe = run(f"{work}/{name}-probe", {**base, "protocol.max_strain": STRAIN_INCREMENT})
        T = probe["summary"]["stages"][0]["duration"]
        timed = {**base, "protocol.max_stage_time": repr(T)}
        reference = run(f"{work}/{name}-ref11", {**timed, "integrator.rtol": "1e-11"})
        check = run(f"{work}/{name}-ref10", {**timed, "integrator.rtol": "1e-10"})
        ref_error = errors(check, reference)
        print(f"{name}: T = {T:.6g}, strain at T {reference['strain']:.5f}; reference 1e-11 vs 1e-10: "
              f"max position {ref_error['max_position']:.2e} a, strain {ref_error['strain']:.2e}", file=sys.stderr)
        runs = [("bdf_q2", r, {"integrator.rtol": r, "integrator.max_order": 2}) for r in rtols]
        runs += [("bdf_q5", r, {"integrator.rtol": r, "integrator.max_order": 5}) for r in rtols]
        # Euler's dial is its cap, with the step bound scaled with it (10 t0 per a, the defaults'
        # ratio): at the default bound alone the step is the bound, and the cap does nothing.
        runs += [("euler", c, {"integrator.method": "explicit_euler", "integrator.max_displacement": c,
                               "integrator.explicit_max_step": repr(10 * float(c))}) for c in caps]
        for method, dial, extra in runs:
            r = run(f"{work}/{name}-{method}-{dial}", {**timed, **extra})
            solver = r["summary"]["solver"]
            row = dict(phi=phi, mu=mu, method=method, dial=dial, T=T, **errors(r, reference),
                       wall_s=r["summary"]["wall_seconds"], steps=solver["steps"], rhs_evals=solver["rhs_evals"],
                       factorizations=solver["factorizations"], reference_error=ref_error["max_position"])
            table.append(row)
            print(f"  {method} {dial}: max err {row['max_position']:.2e} a, {row['steps']} steps, "
                  f"{row['rhs_evals']} rhs, {row['wall_s']:.2f} s", file=sys.stderr)

    columns = ["phi", "mu", "method", "dial", "T", "max_position", "rms_position", "strain", "shear_rate",
               "wall_s", "steps", "rhs_evals", "factorizations", "reference_error"]
    os.makedirs(a.docs, exist_ok=True)
    tsv = os.path.join(a.docs, "work_precision.tsv")
    with open(tsv + ".tmp", "w") as f:
        f.write("\t".join(columns) + "\n")
        for row in table:
            f.write("\t".join(f"{row[c]:.6g}" if isinstance(row[c], float) else str(row[c]) for c in columns) + "\n")
    os.replace(tsv + ".tmp", tsv)

    print("scene\tmethod\tobserved order (error ~ rhs_evals^-p)")
    for phi, mu in scenes:
        for method in ["bdf_q2", "bdf_q5", "euler"]:
            # Only points clearly above the reference's own error say anything about the order.
            pts = [r for r in table if r["phi"] == phi and r["mu"] == mu and r["method"] == method
                   and r["max_position"] > 10 * r["reference_error"]]
            print(f"phi={phi} mu={mu}\t{method}\t{observed_order(pts):.2f}")
    plot(table, scenes, a.docs)


def plot(table, scenes, docs):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    styles = {"bdf_q2": ("BDF, order <= 2", "o-"), "bdf_q5": ("BDF, order <= 5", "s-"),
              "euler": ("explicit Euler (cap)", "^--")}
    fig, axes = plt.subplots(2, len(scenes), figsize=(3.6 * len(scenes), 6.4), squeeze=False)
    for col, (phi, mu) in enumerate(scenes):
        for row, (cost, label) in enumerate([("wall_s", "wall time (s)"), ("rhs_evals", "RHS evaluations")]):
            ax = axes[row][col]
            for method, (name, style) in styles.items():
                # Joined in the order of the dial (loosest first), not of the cost: wall times are noisy.
                pts = [(r[cost], r["max_position"]) for r in sorted(
                    (r for r in table if r["phi"] == phi and r["mu"] == mu and r["method"] == method
                     and r["max_position"] > 0), key=lambda r: -float(r["dial"]))]
                if pts:
                    ax.loglog(*zip(*pts), style, label=name, markersize=4)
            refs = [r["reference_error"] for r in table if r["phi"] == phi and r["mu"] == mu]
            if refs and refs[0] > 0:
                ax.axhline(refs[0], color="grey", lw=0.8, ls=":", label="reference 1e-11 vs 1e-10")
            ax.set_xlabel(label)
            if col == 0:
                ax.set_ylabel("max position error at T (a)")
            if row == 0:
                ax.set_title(f"N = {N}, phi = {phi}, mu = {mu}")
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    for ext in ("png", "pdf"):
        path = os.path.join(docs, f"work_precision.{ext}")
        fig.savefig(path + ".tmp." + ext)
        os.replace(path + ".tmp." + ext, path)


if __name__ == "__main__":
    main()
