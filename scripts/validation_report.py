#!/usr/bin/python3
"""Regenerates the tables and figures of docs/validation.md from a campaign's data, in one command:

    python3 scripts/validation_report.py DATA [--doc docs/validation.md] [--figures docs/validation] [--check]

DATA holds the campaign's sweeps, each as a sweep folder NAME/ (sweep.tsv and runs/, what
`shearjam sweep --out DATA/NAME` writes) or as a sweep table sweep_NAME.tsv (a copy of sweep.tsv,
as shipped in docs/validation/). The names are those of cases/validation_*.ini: mu_inf (Figs. 2,
3, 4), mu0 (Fig. 6), friction (Fig. 5, pooled with the mu_inf runs).

- The tables (scripts/validation_tables.py over every sweep) replace the text between the lines
  "<!-- begin generated tables -->" and "<!-- end generated tables -->" of the document.
- Figures, PNG and PDF into the figures folder: fig3 (mu_inf), fig6 (mu0), fig5 (friction and
  mu_inf pooled) from the tables alone; fig2 (the mu_inf run at phi = 0.77, seed 1) and fig4 (mu_inf
  pooled at phi = 0.77, 0.82, 0.85) need the run folders, and are left as they are, with a line
  saying so, where DATA has only tables.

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

BEGIN, END = "<!-- begin generated tables -->", "<!-- end generated tables -->"
ORDER = ["mu_inf", "mu0", "friction"]


def fail(message):
    sys.stderr.write("validation_report.py: " + message + "\n")
    sys.exit(2)


def find_sweeps(data):
    """{name: source}: a folder NAME/ with sweep.tsv wins over a table sweep_NAME.tsv."""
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
    return dict(sorted(found.items(), key=lambda kv: (ORDER.index(kv[0]) if kv[0] in ORDER else len(ORDER), kv[0])))


def replace_tables(doc_text, tables, doc):
    if doc_text.count(BEGIN) != 1 or doc_text.count(END) != 1 or doc_text.index(BEGIN) > doc_text.index(END):
        fail(doc + ": needs one line '" + BEGIN + "' followed by one line '" + END + "'")
    head, rest = doc_text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    return head + BEGIN + "\n" + tables + END + tail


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
    """The run folder of the mu_inf sweep at phi = 0.77, seed 1 (the paper's Fig. 2 case)."""
    runs = os.path.join(folder, "runs")
    names = sorted(n for n in os.listdir(runs) if "_phi0.77_" in n and n.endswith("_seed1")) if os.path.isdir(runs) else []
    return os.path.join(runs, names[0]) if names else None


def figures(sweeps, out):
    os.makedirs(out, exist_ok=True)
    mu_inf = sweeps.get("mu_inf")
    if mu_inf:
        figure("fig3", mu_inf, os.path.join(out, "fig3"))
    if sweeps.get("mu0"):
        figure("fig6", sweeps["mu0"], os.path.join(out, "fig6"))
    if sweeps.get("friction"):
        with tempfile.TemporaryDirectory() as pool:
            sources = [sweeps["friction"]] + ([mu_inf] if mu_inf else [])
            figure("fig5", pooled_table(sources, pool), os.path.join(out, "fig5"))
    if not mu_inf:
        return
    if os.path.isfile(mu_inf):
        print("fig2, fig4: %s is a table without run folders; the figures are left as they are" % mu_inf)
        return
    run = reversal_run(mu_inf)
    if run:
        figure("fig2", run, os.path.join(out, "fig2"))
    else:
        print("fig2: no run at phi = 0.77, seed 1 in %s; left as it is" % mu_inf)
    phis = validation_tables.histograms(*validation_tables.load([mu_inf]))[0]
    chosen = [p for p in (0.77, 0.82, 0.85) if p in phis] or sorted(phis)[:3]
    if chosen:
        figure("fig4", mu_inf, os.path.join(out, "fig4"), "--phi", *["%g" % p for p in chosen])
    else:
        print("fig4: no jammed mu = inf run in %s; left as it is" % mu_inf)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("data", help="folder of the campaign's sweeps (NAME/ folders or sweep_NAME.tsv tables)")
    parser.add_argument("--doc", default=os.path.join(HERE, "..", "docs", "validation.md"))
    parser.add_argument("--figures", default=None, help="folder for the figures (default: the document's validation/)")
    parser.add_argument("--check", action="store_true", help="only compare the document's tables with the data's")
    args = parser.parse_args()
    sweeps = find_sweeps(args.data)
    print("sweeps: " + ", ".join("%s (%s)" % kv for kv in sweeps.items()))
    tables = validation_tables.tables(list(sweeps.values()))
    if not os.path.isfile(args.doc):
        fail(args.doc + ": no such file")
    text = open(args.doc).read()
    new = replace_tables(text, tables, args.doc)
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
