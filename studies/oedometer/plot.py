#!/usr/bin/env python3
"""Draws the oedometer study's figures (docs/studies/oedometer.md) from its output directory.

    plot.py <study output directory> <png directory>
"""
import csv
import statistics
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

E_SCALED = 78e9 / 16900
COLOURS = {"spheres": "tab:blue", "clumps": "tab:orange"}
NAMES = {"spheres": "spheres (S)", "clumps": "multi-spheres (MS)"}


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def label(ax, xlabel, ylabel, title):
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)


def per_seed(ax, by_cycle, value, style, colour, label):
    """The mean of value(row) over the seeds of each cycle, with their standard deviation."""
    ks = sorted(by_cycle)
    values = [[value(r) for r in by_cycle[k]] for k in ks]
    ax.set_xticks(ks)
    ax.errorbar(ks, [statistics.mean(v) for v in values],
                yerr=[statistics.stdev(v) if len(v) > 1 else 0 for v in values], fmt=style,
                color=colour, capsize=3, label=label)


def main():
    out_dir, png = Path(sys.argv[1]), Path(sys.argv[2])
    png.mkdir(parents=True, exist_ok=True)
    cycles = rows(out_dir / "cycles.csv")
    controls = sorted({r["control"] for r in cycles})

    # Pressure against void ratio through the cycles, the first seed of each kind (Fig. 11).
    fig, axes = plt.subplots(1, len(controls), figsize=(6 * len(controls), 4.2), squeeze=False)
    for ax, control in zip(axes[0], controls):
        for grains in ("spheres", "clumps"):
            runs = sorted(out_dir.glob(f"{grains}-{control}-seed*/compression.csv"))
            if not runs:
                continue
            data = rows(runs[0])
            ax.plot([float(r["void_ratio_under_stamp"]) for r in data],
                    [float(r["relative_pressure"]) for r in data], color=COLOURS[grains],
                    lw=0.8, label=f"{NAMES[grains]}, {runs[0].parent.name.split('-')[-1]}")
        label(ax, "void ratio under the stamp e", "p = P / E'", f"{control} control")
    fig.tight_layout()
    fig.savefig(png / "pressure_void_ratio.png", dpi=110)

    # Moduli and densification per cycle, mean and standard deviation over seeds (Fig. 13).
    fig, axes = plt.subplots(len(controls), 2, figsize=(11, 3.8 * len(controls)), squeeze=False)
    for row, control in enumerate(controls):
        for grains in ("spheres", "clumps"):
            by_cycle = defaultdict(list)
            for r in cycles:
                if r["control"] == control and r["grains"] == grains:
                    by_cycle[int(r["cycle"])].append(r)
            if not by_cycle:
                continue
            for column, style in (("loading_modulus_pa", "o-"), ("unloading_modulus_pa", "s--")):
                per_seed(axes[row][0], by_cycle, lambda r, c=column: float(r[c]) / E_SCALED,
                         style, COLOURS[grains], f"{NAMES[grains]}, {column.split('_')[0]}")
            per_seed(axes[row][1], by_cycle, lambda r: float(r["contact_void_ratio"]), "o-",
                     COLOURS[grains], NAMES[grains])
        label(axes[row][0], "cycle", "constrained modulus M / E'", f"{control} control")
        label(axes[row][1], "cycle", "void ratio where the stamp meets the bed",
              f"{control} control")
    fig.tight_layout()
    fig.savefig(png / "modulus_and_densification.png", dpi=110)


if __name__ == "__main__":
    main()
