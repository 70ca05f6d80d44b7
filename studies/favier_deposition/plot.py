#!/usr/bin/env python3
"""Draws the deposition study's figures from its results.csv (docs/studies/favier_deposition.md).

    plot.py <results.csv> <png directory>
"""
import csv
import re
import statistics
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SETS = ["pair", "cylinder", "taper"]
VARIANTS = [("axisymmetric", "exact"), ("axisymmetric", "favier"),
            ("general", "exact"), ("general", "favier")]
COLOURS = {"exact": "tab:blue", "favier": "tab:orange"}
MARKERS = {"axisymmetric": "o", "general": "s"}


def label(bodies, mass):
    return f"{bodies}, {'exact union' if mass == 'exact' else 'summed spheres'}"


def grouped(rows):
    runs = defaultdict(list)
    for r in rows:
        runs[(r["set"], r["bodies"], r["mass"])].append(r)
    return runs


def scatter_panel(ax, runs, column, ylabel):
    for v, (bodies, mass) in enumerate(VARIANTS):
        for s, name in enumerate(SETS):
            values = [float(r[column]) for r in runs.get((name, bodies, mass), [])]
            if not values:
                continue
            x = s + (v - 1.5) * 0.18
            ax.plot([x] * len(values), values, MARKERS[bodies], color=COLOURS[mass],
                    alpha=0.45, markersize=4)
            spread = statistics.stdev(values) if len(values) > 1 else 0
            ax.errorbar(x, statistics.mean(values), yerr=spread, fmt=MARKERS[bodies],
                        color=COLOURS[mass], markersize=8, capsize=4,
                        label=label(bodies, mass) if s == 0 else None)
    ax.set_xticks(range(len(SETS)), SETS)
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)


def side_view(ax, svg, title):
    """Draws the circles of a run's side_view.svg (x-z, far elements first)."""
    text = svg.read_text()
    height = float(re.search(r'height="([0-9.]+)"', text).group(1))
    for cx, cy, r, fill in re.findall(
            r'<circle cx="([-0-9.e]+)" cy="([-0-9.e]+)" r="([0-9.e]+)" fill="rgb\(([0-9,]+)\)"',
            text):
        colour = tuple(int(c) / 255 for c in fill.split(","))
        ax.add_patch(plt.Circle((float(cx), height - float(cy)), float(r), facecolor=colour,
                                edgecolor="black", lw=0.2))
    ax.set_xlim(0, 600)
    ax.set_ylim(0, height)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_title(title, fontsize=9)


def main():
    rows = list(csv.DictReader(open(sys.argv[1], newline="")))
    out = Path(sys.argv[2])
    out.mkdir(parents=True, exist_ok=True)
    runs = grouped(rows)
    seeds = max(len(v) for v in runs.values())

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    scatter_panel(axes[0], runs, "packing", "solid fraction of the bed's core")
    scatter_panel(axes[1], runs, "p2", "order P2 of the axes about the vertical")
    axes[1].axhline(0, color="grey", lw=0.8)
    axes[1].axhline(-0.5, color="grey", lw=0.8, ls=":")
    axes[0].legend(fontsize=8, loc="lower left")
    fig.suptitle(f"Favier et al. (1999) deposition: {seeds} seeds per point "
                 "(small: each seed; large: mean and standard deviation)", fontsize=10)
    fig.tight_layout()
    fig.savefig(out / "packing_and_order.png", dpi=110)

    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8), sharey=True)
    centres = [0.05 + 0.1 * k for k in range(10)]
    for ax, name in zip(axes, SETS):
        for bodies, mass in VARIANTS:
            rs = runs.get((name, bodies, mass), [])
            if not rs:
                continue
            share = [statistics.mean(float(r[f"cos{k}"]) / float(r["particles"]) for r in rs)
                     for k in range(10)]
            ax.plot(centres, share, MARKERS[bodies] + "-", color=COLOURS[mass],
                    label=label(bodies, mass), markersize=4)
        ax.axhline(0.1, color="grey", lw=0.8, ls=":", label="isotropic")
        ax.set_title(name)
        ax.set_xlabel("|cos| of the axis to the vertical (0 flat, 1 upright)")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("share of the particles")
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "orientation.png", dpi=110)

    fig, ax = plt.subplots(figsize=(6.5, 4))
    scatter_panel(ax, runs, "us_per_particle_step", "stepping time per particle-step [us]")
    ax.set_ylim(bottom=0)
    ax.legend(fontsize=8)
    ax.set_title("one core; whole run including the fall", fontsize=10)
    fig.tight_layout()
    fig.savefig(out / "cost.png", dpi=110)

    runs_dir = Path(sys.argv[1]).parent
    views = [(name, runs_dir / name / "axisymmetric-exact-seed1" / "side_view.svg") for name in SETS]
    views = [(name, v) for name, v in views if v.exists()]
    if views:
        fig, axes = plt.subplots(1, len(views), figsize=(3.2 * len(views), 6))
        for ax, (name, v) in zip(axes if len(views) > 1 else [axes], views):
            side_view(ax, v, f"{name}: seed 1, axisymmetric, exact union")
        fig.tight_layout()
        fig.savefig(out / "side_views.png", dpi=110)


if __name__ == "__main__":
    main()
