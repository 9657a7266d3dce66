#!/usr/bin/python3
"""A quick look at a `kiesel analyze` table: `kiesel analyze ... --plot out.png` runs this script.

usage: plot_table.py TABLE.csv OUT.png [TITLE]

A time series (first column time) becomes one line per column; a distribution (columns time,
*_bin_lo, *_bin_hi, count, fraction, outside) one outline of the fractions per time, at most 8
times. Exit code 3 when matplotlib is missing (the CLI says so), 1 for an unreadable table.
"""
import csv
import sys


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 1
    table, out = argv[1], argv[2]
    title = argv[3] if len(argv) > 3 else ""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print(f"matplotlib is not installed for {sys.executable}", file=sys.stderr)
        return 3
    with open(table, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        print(f"{table}: empty table", file=sys.stderr)
        return 1
    header = rows[0]
    data = [[float(x) for x in r] for r in rows[1:]]
    cols = [list(c) for c in zip(*data)] if data else [[] for _ in header]
    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=100)
    if len(header) >= 5 and header[1].split(" ")[0].endswith("_bin_lo"):
        times = sorted(set(cols[0]))
        if len(times) > 8:
            times = [times[round(k * (len(times) - 1) / 7)] for k in range(8)]
        for t in times:
            rows_t = [k for k in range(len(data)) if cols[0][k] == t]
            edges = [cols[1][k] for k in rows_t] + [cols[2][rows_t[-1]]]
            ax.stairs([cols[4][k] for k in rows_t], edges, label=f"t = {t:g} s")
        ax.set_xlabel(header[1].replace("_bin_lo", ""))
        ax.set_ylabel("fraction")
        ax.legend()
    else:
        marker = "." if len(data) < 60 else None
        for k in range(1, len(header)):
            ax.plot(cols[0], cols[k], marker=marker, label=header[k])
        ax.set_xlabel(header[0])
        if len(header) == 2:
            ax.set_ylabel(header[1])
        else:
            ax.legend()
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
