#!/usr/bin/env python3
"""Draws the seed-coater study's figures (docs/studies/seed_coater.md) from its output and
prints its tables in Markdown.

    plot.py <study output directory> <png directory>
"""
import statistics
import sys
from pathlib import Path

import matplotlib

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "shared"))
import runs  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SPHERES = ["spheres-0.01", "spheres-0.05", "spheres-0.1", "spheres-0.2", "spheres-0.3"]
CLUMPS = ["clumps-5", "clumps-10", "clumps-15", "clumps-20"]
# The spheres with the constant torque against relative rolling.
RELATIVE = ["ct-" + c for c in SPHERES]
CASES = SPHERES + CLUMPS + RELATIVE
# The paper's experiment after the baffle: the histograms' peaks and the means of both methods.
PEAK_RADIAL, PEAK_TANGENTIAL = -0.55, 0.39
MEAN_RADIAL, MEAN_TANGENTIAL = -0.58, 0.42




def style(case):
    """Spheres (EDEM's model) solid, clumps dashed, spheres with the constant torque dotted."""
    return "-" if case in SPHERES else ":" if case in RELATIVE else "--"


def finish(fig, ax, xlabel, ylabel, file):
    """Labels, grid and legend of a one-axes figure, saved to file."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(file, dpi=120)


def mean_sd(values):
    return statistics.mean(values), statistics.stdev(values) if len(values) > 1 else 0.0


def histograms(out, case, seeds):
    """Bin centres and the histograms' mean over the seeds, per column."""
    tables = [runs.rows(out / f"{case}-seed{s}" / "histograms.csv") for s in seeds]
    centres = [0.5 * (float(r["bin_low_m_s"]) + float(r["bin_high_m_s"])) for r in tables[0]]
    columns = ["after_radial", "after_tangential", "before_radial", "before_tangential"]
    return centres, {c: [statistics.mean(float(t[k][c]) for t in tables)
                         for k in range(len(centres))] for c in columns}


def main(out, png):
    out, png = Path(out), Path(png)
    png.mkdir(parents=True, exist_ok=True)
    by_case, cases = runs.by_case(out, CASES)

    # The histograms in both cubes, every case (the paper's Figures 7 to 10, 12 and 13).
    fig, axes = plt.subplots(2, 2, figsize=(11, 7.5), sharex=True)
    for c in cases:
        centres, h = histograms(out, c, [int(r["seed"]) for r in by_case[c]])
        for ax, column in zip(axes.flat, h):
            ax.plot(centres, h[column], style(c), marker=".", label=c)
    for ax, column in zip(axes.flat, ["after_radial", "after_tangential", "before_radial",
                                      "before_tangential"]):
        if column == "after_radial":
            ax.axvline(PEAK_RADIAL, color="k", lw=2, alpha=0.4, label="experiment's peak")
        if column == "after_tangential":
            ax.axvline(PEAK_TANGENTIAL, color="k", lw=2, alpha=0.4, label="experiment's peak")
        ax.set_title(column.replace("_", " ") + " velocity")
        ax.set_ylabel("fraction of samples")
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("velocity [m/s] (radial: + outwards; tangential: + with the base)")
    axes[0, 0].legend(fontsize=7)
    fig.suptitle("Seeds' velocities in the 50 mm cubes (11 bins, mean over seeds)")
    fig.tight_layout()
    fig.savefig(png / "histograms.png", dpi=120)

    # The mean speeds after the baffle against the spheres' rolling friction, the clumps as
    # bands.
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    spheres = [c for c in SPHERES if c in by_case]
    for key, colour, paper, label in (("after_mean_radial_m_s", "tab:blue", MEAN_RADIAL, "v_r"),
                                      ("after_mean_tangential_m_s", "tab:red", MEAN_TANGENTIAL,
                                       "v_t")):
        if spheres:
            m = [mean_sd([float(r[key]) for r in by_case[c]]) for c in spheres]
            ax.errorbar([float(by_case[c][0]["rolling_friction"]) for c in spheres],
                        [v for v, _ in m], yerr=[s for _, s in m], fmt="o-", color=colour,
                        capsize=3, label=f"spheres, {label}")
        for c in [c for c in CLUMPS if c in by_case]:
            v, _ = mean_sd([float(r[key]) for r in by_case[c]])
            ax.axhline(v, color=colour, ls="--", alpha=0.5)
            ax.text(0.31, v, c, fontsize=7, color=colour, va="center")
        ax.axhline(paper, color=colour, lw=3, alpha=0.2, label=f"paper's mean {label}")
    ax.set_xscale("log")
    finish(fig, ax, "spheres' rolling friction mu_r", "mean velocity after the baffle [m/s]",
           png / "means.png")

    # The bed's kinetic energy over time, the first seed of each case: steady, or locking.
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    for c in cases:
        seed = min(int(r["seed"]) for r in by_case[c])
        d = runs.rows(out / f"{c}-seed{seed}" / "drive.csv")
        ax.semilogy([float(r["time"]) for r in d], [float(r["kinetic_j"]) for r in d],
                    style(c), lw=1, label=c)
    finish(fig, ax, "time [s]", "kinetic energy of the seeds [J]", png / "energy.png")

    # Cost per run and per particle-step.
    fig, ax = plt.subplots(figsize=(7.5, 3.8))
    walls = [mean_sd([float(r["wall_s"]) for r in by_case[c]]) for c in cases]
    ax.bar(range(len(cases)), [w for w, _ in walls], yerr=[s for _, s in walls], capsize=3,
           color=["tab:blue" if c in SPHERES else "tab:green" if c in RELATIVE else "tab:orange"
                  for c in cases])
    ax.set_xticks(range(len(cases)))
    ax.set_xticklabels(cases, rotation=25)
    ax.set_ylabel("wall time per run [s]")
    ax.grid(alpha=0.3, axis="y")
    fig.tight_layout()
    fig.savefig(png / "cost.png", dpi=120)

    print("| case | runs | after: v_r mean | v_r mode | v_t mean | v_t mode | seeds | contacts "
          "| before: v_r mean | v_t mean | seeds | contacts | drive torque [N m] "
          "| wall [s] | us / particle-step |")
    print("|---" * 15 + "|")
    for c in cases:
        case_runs = by_case[c]

        def cell(key):
            m, s = mean_sd([float(r[key]) for r in case_runs])
            return f"{m:.3f} +- {s:.3f}"

        def contacts(prefix):
            return statistics.mean(0.5 * float(r[prefix + "_particles"]) *
                                   float(r[prefix + "_coordination"]) for r in case_runs)

        def mean(key):
            return statistics.mean(float(r[key]) for r in case_runs)

        print(f"| {c} | {len(case_runs)} | {cell('after_mean_radial_m_s')} "
              f"| {mean('after_mode_radial_m_s'):.2f} | {cell('after_mean_tangential_m_s')} "
              f"| {mean('after_mode_tangential_m_s'):.2f} | {mean('after_particles'):.1f} "
              f"| {contacts('after'):.0f} | {cell('before_mean_radial_m_s')} "
              f"| {cell('before_mean_tangential_m_s')} | {mean('before_particles'):.1f} "
              f"| {contacts('before'):.0f} | {cell('drive_torque_Nm')} | {mean('wall_s'):.0f} "
              f"| {mean('us_per_particle_step'):.3f} |")
    # Which rolling friction matches which clump: the total-variation distance between the
    # spheres' histograms and the clump's (half the summed absolute differences of the bin
    # fractions: 0 for the same histogram, 1 for histograms with no bin in common).
    spheres = [c for c in SPHERES if c in by_case]
    if spheres:
        print()
        print("| clump | cube, component | " +
              " | ".join(f"mu_r {by_case[c][0]['rolling_friction']}" for c in spheres) +
              " | nearest |")
        print("|---" * (len(spheres) + 3) + "|")
        for clump in [c for c in CLUMPS if c in by_case]:
            _, target = histograms(out, clump, [int(r["seed"]) for r in by_case[clump]])
            for column in target:
                distances = []
                for c in spheres:
                    _, h = histograms(out, c, [int(r["seed"]) for r in by_case[c]])
                    distances.append(0.5 * sum(abs(a - b) for a, b in zip(h[column], target[column])))
                nearest = spheres[distances.index(min(distances))]
                print(f"| {clump} | {column.replace('_', ' ')} | " +
                      " | ".join(f"{d:.3f}" for d in distances) + f" | {nearest} |")
    print()
    print("| case | runs | process time [s] | wall per run [s] | wall per simulated second [s] "
          "| us per particle-step | time step [us] |")
    print("|---" * 7 + "|")
    for c in cases:
        case_runs = by_case[c]
        wall = statistics.mean(float(r["wall_s"]) for r in case_runs)
        simulated = float(case_runs[0]["measured_to_s"])
        print(f"| {c} | {len(case_runs)} | {simulated:.0f} | {wall:.0f} | {wall / simulated:.0f} "
              f"| {statistics.mean(float(r['us_per_particle_step']) for r in case_runs):.3f} "
              f"| {1e6 * float(case_runs[0]['time_step_s']):.1f} |")
    print()
    print("| clump | volume error | RMS surface distance [mm] |")
    print("|---|---|---|")
    for c in [c for c in CLUMPS if c in by_case]:
        r = by_case[c][0]
        print(f"| {c} | {float(r['volume_error']):.1e} | {1e3 * float(r['surface_rms_m']):.2f} |")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
