#!/usr/bin/python3
"""Regenerates the tables and figures of docs/validation.md from a campaign's data, in one command:

    python3 scripts/validation_report.py DATA [--doc docs/validation.md] [--figures docs/validation] [--check]

DATA holds the campaign's sweeps, each as a sweep folder NAME/ (sweep.tsv and runs/, what
`shearjam sweep --out DATA/NAME` writes) or as a sweep table sweep_NAME.tsv (a copy of sweep.tsv,
as shipped in docs/validation/). The names are those of cases/validation_*.ini: mu_inf (Fig. 3),
mu0 (Fig. 6), friction (Fig. 5, pooled with the mu_inf runs); and second_jam, the reversal sweep
of cases/second_jammed_state_N250.ini (Figs. 2 and 4): its sweep folder, or the data folder that
scripts/jammed_states.py writes from it (docs/validation/second_jam/).

- The tables of mu_inf, mu0 and friction (scripts/validation_tables.py) replace the text between
  the lines "<!-- begin generated tables -->" and "<!-- end generated tables -->" of the document;
  second_jam's (its results, the anisotropy of both jammed states and the overlap of their
  stressed particles) the text between "<!-- begin generated jammed states -->" and
  "<!-- end generated jammed states -->"; frictionless's (cases/frictionless_fine_N250.ini) that
  of "<!-- begin generated frictionless -->" and its end line; friction_gamma5's
  (cases/friction_gamma5_N250.ini) that of "<!-- begin generated friction to gamma_max 5 -->".
- Figures, PNG and PDF into the figures folder: fig3 (mu_inf), fig6 (frictionless, else mu0), fig5
  (friction, mu_inf and mu0 pooled), fig2 (second_jam's run at phi = 0.77, seed 1) and fig4
  (second_jam at phi = 0.77, 0.83, 0.85), each from the shipped files as well as from the run
  folders.

--check writes nothing: exit 1 if the document's tables differ from the data's (its figures are
not compared). Run with /usr/bin/python3 (Debian's matplotlib).
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import validation_tables  # noqa: E402

ORDER = ["mu_inf", "mu0", "friction"]
# The reversal sweeps run with the paper's protocol (gamma_max = 5, +1, -1, 0), each with its own
# tables (other ensembles than the first campaign's, so never pooled with it):
# cases/second_jammed_state_N250.ini (Figs. 2 and 4) and cases/frictionless_fine_N250.ini (Fig. 6).
# cases/friction_gamma5_N250.ini reruns the first campaign's mu = 0.5 and 0.2 to gamma_max = 5
# (stage +1 only): a table of its own.
STATES, FRICTIONLESS, FRICTION5 = "second_jam", "frictionless", "friction_gamma5"
# {block name: the sweeps whose tables fill it}, between "<!-- begin generated NAME -->" and
# "<!-- end generated NAME -->".
BLOCKS = {"tables": ORDER, "jammed states": [STATES], "frictionless": [FRICTIONLESS],
          "friction to gamma_max 5": [FRICTION5]}


def markers(block):
    return "<!-- begin generated %s -->" % block, "<!-- end generated %s -->" % block


def fail(message):
    sys.stderr.write("validation_report.py: " + message + "\n")
    sys.exit(2)


def find_sweeps(data):
    """{name: source}: a folder NAME/ with sweep.tsv (a sweep folder, or for second_jam the data
    folder scripts/jammed_states.py writes) wins over a table sweep_NAME.tsv."""
    if not os.path.isdir(data):
        fail(data + ": not a folder")
    found = {}
    for entry in sorted(os.listdir(data)):
        path = os.path.join(data, entry)
        if entry.startswith("sweep_") and entry.endswith(".tsv") and os.path.isfile(path):
            found.setdefault(entry[len("sweep_"):-len(".tsv")], path)
    for entry in sorted(os.listdir(data)):
        path = os.path.join(data, entry)
        if os.path.isfile(os.path.join(path, "sweep.tsv")):
            found[entry] = path
    if not found:
        fail(data + ": no sweep folder (NAME/sweep.tsv) and no sweep table (sweep_NAME.tsv)")
    known = [name for names in BLOCKS.values() for name in names]
    unknown = sorted(set(found) - set(known))
    if unknown:
        fail(data + ": sweeps of no table block: " + ", ".join(unknown) + " (known: " + ", ".join(known) + ")")
    return dict(sorted(found.items(), key=lambda kv: known.index(kv[0])))


def block_tables(block, sources):
    """The markdown of one block: the results table, and for the second jammed state the
    anisotropy of both states and the overlap of their stressed particles."""
    if block == "tables":
        return validation_tables.tables(sources)
    text = validation_tables.results_table(validation_tables.load(sources)[0]) + "\n"
    if block == "jammed states":
        text += "\n" + validation_tables.jammed_states_table(sources[0])
    return text


def replace_block(doc_text, tables, doc, block):
    begin, end = markers(block)
    if doc_text.count(begin) != 1 or doc_text.count(end) != 1 or doc_text.index(begin) > doc_text.index(end):
        fail(doc + ": needs one line '" + begin + "' followed by one line '" + end + "'")
    head, rest = doc_text.split(begin, 1)
    _, tail = rest.split(end, 1)
    return head + begin + "\n" + tables + end + tail


def pooled_table(sources, folder):
    """One sweep table of the given sources' rows (Fig. 5 pools friction with mu = inf)."""
    rows, fields = [], []
    for source in sources:
        path = source if os.path.isfile(source) else os.path.join(source, "sweep.tsv")
        with open(path, newline="") as f:
            reader = csv.DictReader(f, delimiter="\t")
            fields += [c for c in reader.fieldnames if c not in fields]
            rows += list(reader)
    out = os.path.join(folder, "sweep.tsv")
    with open(out, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=fields, delimiter="\t", restval="")
        writer.writeheader()
        writer.writerows(rows)
    return out


def figure(name, source, prefix, *extra):
    command = [sys.executable, os.path.join(HERE, "figures.py"), name, source, "--out", prefix, *extra]
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        fail(" ".join(command) + " failed:\n" + result.stderr)
    print("%s: %s" % (name, result.stdout.strip()))


def reversal_run(folder):
    """The run of a reversal sweep at phi = 0.77, seed 1 (the paper's Fig. 2 case): its run folder,
    or the copy of its time series in a shipped data folder (fig2/NAME/)."""
    for sub in ("runs", "fig2"):
        runs = os.path.join(folder, sub)
        names = sorted(n for n in os.listdir(runs) if "_phi0.77_" in n and n.endswith("_seed1")) if os.path.isdir(runs) else []
        if names:
            return os.path.join(runs, names[0])
    return None


def figures(sweeps, out):
    os.makedirs(out, exist_ok=True)
    mu_inf = sweeps.get("mu_inf")
    if mu_inf:
        figure("fig3", mu_inf, os.path.join(out, "fig3"))
    if sweeps.get(FRICTIONLESS) or sweeps.get("mu0"):
        figure("fig6", sweeps.get(FRICTIONLESS) or sweeps["mu0"], os.path.join(out, "fig6"))
    if sweeps.get("friction"):
        with tempfile.TemporaryDirectory() as pool:
            # mu = inf and mu = 0 at the ends of Fig. 5's axis (the sweeps' runs at the same phi).
            sources = [sweeps["friction"]] + [sweeps[n] for n in ("mu_inf", "mu0") if n in sweeps]
            figure("fig5", pooled_table(sources, pool), os.path.join(out, "fig5"))
    states = sweeps.get(STATES)
    if not states:
        print("fig2, fig4: no %s sweep; left as they are" % STATES)
        return
    run = reversal_run(states)
    if run:
        figure("fig2", run, os.path.join(out, "fig2"))
    else:
        print("fig2: no run at phi = 0.77, seed 1 in %s; left as it is" % states)
    phis = validation_tables.pooled_histograms(states, 0)
    chosen = [p for p in (0.77, 0.83, 0.85) if p in phis] or sorted(phis)[:3]
    figure("fig4", states, os.path.join(out, "fig4"), "--phi", *["%g" % p for p in chosen])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("data", help="folder of the campaign's sweeps (NAME/ folders or sweep_NAME.tsv tables)")
    parser.add_argument("--doc", default=os.path.join(HERE, "..", "docs", "validation.md"))
    parser.add_argument("--figures", default=None, help="folder for the figures (default: the document's validation/)")
    parser.add_argument("--check", action="store_true", help="only compare the document's tables with the data's")
    args = parser.parse_args()
    sweeps = find_sweeps(args.data)
    print("sweeps: " + ", ".join("%s (%s)" % kv for kv in sweeps.items()))
    if not os.path.isfile(args.doc):
        fail(args.doc + ": no such file")
    text = new = open(args.doc).read()
    for block, names in BLOCKS.items():
        sources = [sweeps[n] for n in names if n in sweeps]
        if sources:
            new = replace_block(new, block_tables(block, sources), args.doc, block)
        elif markers(block)[0] in new:
            print("%s: no %s sweep in %s; its tables are left as they are" % (block, "/".join(names), args.data))
    if args.check:
        if new != text:
            sys.stderr.write("validation_report.py: %s: its tables differ from those of %s; regenerate with\n"
                             "  /usr/bin/python3 scripts/validation_report.py %s --doc %s\n"
                             % (args.doc, args.data, args.data, args.doc))
            sys.exit(1)
        print("%s: tables up to date" % args.doc)
        return
    with open(args.doc, "w") as f:
        f.write(new)
    print("%s: tables written" % args.doc)
    figures(sweeps, args.figures or os.path.join(os.path.dirname(os.path.abspath(args.doc)), "validation"))


if __name__ == "__main__":
    main()
