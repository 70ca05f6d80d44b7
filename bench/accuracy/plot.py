#!/usr/bin/env python3
"""Draws the run-time-against-error plots of docs/accuracy.md from bench_accuracy's CSV files.

    plot.py <csv directory> <png directory>
"""
import csv
import statistics
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def by_simulator(data):
    curves = defaultdict(list)
    for r in data:
        curves[r["simulator"]].append(r)
    return curves


def finish(fig, axes, out, title=None):
    """Grid and legend on every axis, the title, and the figure written to out."""
    for ax in axes:
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def error_against_time(data, step_key, title, ylabel, out, columns=("error",)):
    fig, axes = plt.subplots(1, len(columns), figsize=(6.4 * len(columns), 4.8), squeeze=False)
    for ax, column in zip(axes[0], columns):
        for name, curve in by_simulator(data).items():
            x = [float(r["seconds"]) for r in curve]
            y = [max(float(r[column]), 1e-16) for r in curve]
            ax.loglog(x, y, "o-", label=name)
            for r, xi, yi in zip(curve, x, y):
                ax.annotate(r[step_key], (xi, yi), fontsize=6, alpha=0.6)
        ax.set_xlabel("wall time per run [s]")
        ax.set_ylabel(column.replace("_", " ") if column != "error" else ylabel)
    finish(fig, axes[0], out, title)


def seeded(data, out, column, quantity, scene, title):
    """A quantity measured over several seeds per step: its mean and spread against the step,
    and its deviation from the smallest step's mean against the wall time."""
    groups = defaultdict(lambda: defaultdict(list))
    times = defaultdict(lambda: defaultdict(list))
    for r in data:
        groups[r["simulator"]][float(r["dt_over_rayleigh"])].append(float(r[column]))
        times[r["simulator"]][float(r["dt_over_rayleigh"])].append(float(r["seconds"]))
    fig, (left, right) = plt.subplots(1, 2, figsize=(12.8, 4.8))
    for name, by_step in groups.items():
        steps = sorted(by_step)
        reference = statistics.mean(by_step[steps[0]])
        mean = [statistics.mean(by_step[s]) for s in steps]
        spread = [statistics.stdev(by_step[s]) if len(by_step[s]) > 1 else 0 for s in steps]
        left.errorbar(steps, mean, yerr=spread, marker="o", capsize=3, label=name)
        t = [statistics.mean(times[name][s]) for s in steps[1:]]
        deviation = [abs(m - reference) for m in mean[1:]]
        right.errorbar(t, deviation, yerr=spread[1:], marker="o", capsize=3, label=name)
        for s, ti, d in zip(steps[1:], t, deviation):
            right.annotate(f"{s:g}", (ti, d), fontsize=6, alpha=0.6)
    left.set_xscale("log")
    left.set_xlabel("dt / T_R")
    left.set_ylabel(f"{quantity} (mean and spread over seeds)")
    right.set_xscale("log")
    right.set_xlabel(f"wall time per {scene} [s]")
    right.set_ylabel("|mean - mean at 0.02 T_R| (bars: seed spread)")
    finish(fig, (left, right), out, title)


def shape(data, out):
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    twin = ax.twinx()
    solids = defaultdict(list)
    for r in data:
        solids[r["solid"]].append(r)
    for solid, curve in solids.items():
        n = [int(r["elements"]) for r in curve]
        ax.semilogy(n, [abs(float(r["volume_error"])) for r in curve], "o-",
                    label=f"{solid}: |volume error|")
        ax.semilogy(n, [float(r["surface_deviation_over_diameter"]) for r in curve], "s:",
                    label=f"{solid}: surface deviation / diameter")
        timed = [r for r in curve if r["ns_per_body_step"]]
        if timed:
            twin.plot([int(r["elements"]) for r in timed],
                      [float(r["ns_per_body_step"]) for r in timed], "^--", alpha=0.6,
                      label=f"{solid}: ns per body-step")
    ax.set_xlabel("elements")
    ax.grid(True, which="both", alpha=0.3)
    twin.set_ylabel("ns per body-step (settled bed of 500)")
    lines, labels = ax.get_legend_handles_labels()
    more, more_labels = twin.get_legend_handles_labels()
    ax.legend(lines + more, labels + more_labels, fontsize=6)
    ax.set_title("Solids of aspect ratio 2 inscribed with n spheres")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def main():
    source, target = Path(sys.argv[1]), Path(sys.argv[2])
    target.mkdir(parents=True, exist_ok=True)
    plots = {
        "impact": lambda data, out: error_against_time(
            data, "dt_over_rayleigh", "Binary impact (labels: dt / T_R)",
            "largest relative error", out,
            ("restitution_error", "contact_time_error", "peak_force_error")),
        "oblique": lambda data, out: error_against_time(
            data, "dt_over_rayleigh", "Oblique impact in gross sliding (labels: dt / T_R)",
            "largest relative error", out, ("spin_error", "tangential_restitution_error")),
        "rotation": lambda data, out: error_against_time(
            data, "steps_per_period", "Torque-free top, 10 periods (labels: steps per period)",
            "orientation error [rad]", out, ("error", "energy_drift")),
        "bulk": lambda data, out: seeded(
            data, out, "packing", "packing fraction", "pour",
            "Poured bed: packing fraction against the step, per rolling model"),
        "heap": lambda data, out: seeded(
            data, out, "angle_degrees", "flank angle [degrees]", "collapse",
            "Heap from a collapsing column: flank angle against the step, per rolling model"),
        "shape": shape,
    }
    for case, draw in plots.items():  # the cases the sweep wrote (it may have run one only)
        if (source / f"{case}.csv").exists():
            draw(rows(source / f"{case}.csv"), target / f"{case}.png")


if __name__ == "__main__":
    main()
