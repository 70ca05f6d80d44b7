#!/usr/bin/env python3
"""Draws the angle-of-repose study's figures (docs/studies/angle_of_repose.md) from its output
and prints its tables in Markdown.

    plot.py <study output directory> <png directory>
"""
import re
import statistics
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "shared"))
import runs  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PatchCollection  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402

LENGTH_CASES = ["shape-1", "shape-2", "shape-3", "shape-4",
                "spheres-for-2", "spheres-for-3", "spheres-for-4"]
# The same with the rolling frictions read as EDEM's coefficients.
CASES = LENGTH_CASES + ["edem-" + c for c in LENGTH_CASES]
# Santos et al., Table 3 (Shapes 1-4, Table 1's parameters) and Table 5 (recalibrated spheres).
PAPER = {"shape-1": (28.9, 1.49), "shape-2": (48.4, 2.49), "shape-3": (46.2, 2.38),
         "shape-4": (51.3, 2.64), "spheres-for-2": (48.90, None),
         "spheres-for-3": (46.25, None), "spheres-for-4": (51.40, None)}
PAPER.update({"edem-" + c: v for c, v in list(PAPER.items())})
PAPER_SAVING = {"2": 79.65, "3": 85.29, "4": 82.05}




def pile(r):
    return statistics.mean(float(r[k]) for k in
                           ("pile_lf_deg", "pile_lb_deg", "pile_rf_deg", "pile_rb_deg"))


def finish(fig, ax, xlabel, ylabel, title, file, legend=8):
    """Labels, grid and legend of a one-axes figure, saved to file."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(alpha=0.3)
    if legend:
        ax.legend(fontsize=legend)
    fig.tight_layout()
    fig.savefig(file, dpi=120)


def last_frame(run):
    """Element positions and radii of a run's last ParaView frame (ASCII .vtp)."""
    frames = sorted(p for p in run.glob("box_[0-9]*.vtp"))
    text = frames[-1].read_text()

    def array(name):
        m = re.search(r'Name="%s"[^>]*>([^<]*)<' % name, text)
        return [float(v) for v in m.group(1).split()]

    xyz = array("position")
    return [(xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2], r)
            for k, r in enumerate(array("radius"))]


def main(out, png):
    out, png = Path(out), Path(png)
    png.mkdir(parents=True, exist_ok=True)
    by_case, cases = runs.by_case(out, CASES)

    # The angles against the paper's.
    fig, ax = plt.subplots(figsize=(8, 4.2))
    for k, c in enumerate(cases):
        angles = [pile(r) for r in by_case[c]]
        ax.plot([k + 0.1] * len(angles), angles, ".", color="tab:blue", alpha=0.5)
        ax.errorbar(k + 0.1, statistics.mean(angles),
                    yerr=statistics.stdev(angles) if len(angles) > 1 else 0,
                    fmt="o", color="tab:blue", capsize=4,
                    label="pebble (mean, sd over seeds)" if k == 0 else None)
        value, error = PAPER[c]
        ax.errorbar(k - 0.1, value, yerr=error or 0, fmt="s", color="tab:red", capsize=4,
                    label="Santos et al." if k == 0 else None)
    ax.set_xticks(range(len(cases)))
    ax.set_xticklabels(cases, rotation=20)
    finish(fig, ax, "", "angle of repose [deg]",
           "Piles in the flow box: Eq. 6's mean of four flank angles", png / "angles.png")

    # The kinetic energy of the first seed of each case (the paper's Figure 4).
    fig, ax = plt.subplots(figsize=(8, 4.2))
    for c in cases:
        seed = min(int(r["seed"]) for r in by_case[c])
        e = runs.rows(out / f"{c}-seed{seed}" / "energy.csv")
        ax.semilogy([float(r["time"]) for r in e],
                    [float(r["kinetic_translational_j"]) + float(r["kinetic_rotational_j"])
                     for r in e], label=c, lw=1)
    finish(fig, ax, "time [s]", "kinetic energy [J]",
           "Fill, first rest, gates open, flow, second rest", png / "energy.png")

    # Side views of the front layer at the end, first seed of each case read with lengths.
    shown = [c for c in LENGTH_CASES if c in by_case]
    fig, axes = plt.subplots(len(shown), 1, figsize=(7, 2.3 * len(shown)), squeeze=False)
    for ax, c in zip(axes[:, 0], shown):
        seed = min(int(r["seed"]) for r in by_case[c])
        run = next(r for r in by_case[c] if int(r["seed"]) == seed)
        elements = [e for e in last_frame(out / f"{c}-seed{seed}") if e[1] < 0.012]
        ax.add_collection(PatchCollection([Circle((x, z), r) for x, _, z, r in elements],
                                          facecolor="tab:blue", edgecolor="none", alpha=0.7))
        ax.set_xlim(min(e[0] for e in elements) - 0.01, max(e[0] for e in elements) + 0.01)
        ax.set_ylim(0, max(e[2] for e in elements) + 0.01)
        ax.set_aspect("equal")
        ax.set_title(f"{c}, seed {seed}: piles {pile(run):.1f} deg", fontsize=9)
        ax.tick_params(labelsize=7)
    fig.tight_layout()
    fig.savefig(png / "piles.png", dpi=80)

    # Cost: the stepping time per run, and the recalibrated spheres' saving.
    fig, ax = plt.subplots(figsize=(8, 4.2))
    walls = {c: statistics.mean(float(r["wall_s"]) for r in by_case[c]) / 60 for c in cases}
    ax.bar(range(len(cases)), [walls[c] for c in cases], color="tab:blue")
    for k, c in enumerate(cases):
        shape = c.replace("spheres-for-", "shape-")
        if shape != c and shape in walls:
            saving = 100 * (1 - walls[c] / walls[shape])
            ax.annotate(f"{saving:.0f} % less\n(paper {PAPER_SAVING[c[-1]]:.0f} %)",
                        (k, walls[c]), ha="center", va="bottom", fontsize=8)
    ax.set_xticks(range(len(cases)))
    ax.set_xticklabels(cases, rotation=20)
    finish(fig, ax, "", "wall time per run [min]", "Cost, one thread per run", png / "cost.png",
           legend=0)


def tables(out):
    """The doc's tables in Markdown, printed: per case the angles over the seeds and the cost;
    per calibration target its steps."""
    by_case, _ = runs.by_case(out, CASES)

    def sd(v):
        return statistics.stdev(v) if len(v) > 1 else 0.0

    print("| case | paper [deg] | pebble [deg] | per seed | heap on the plate [deg] | "
          "second rest after [s] | wall per run [s] | us per particle-step |")
    print("|---|---|---|---|---|---|---|---|")
    for c in CASES:
        if c not in by_case:
            continue
        case_runs = sorted(by_case[c], key=lambda r: int(r["seed"]))
        angles = [pile(r) for r in case_runs]
        plate = [statistics.mean(float(r[k]) for k in ("plate_lf_deg", "plate_lb_deg",
                                                        "plate_rf_deg", "plate_rb_deg"))
                 for r in case_runs]
        value, error = PAPER[c]
        paper = f"{value:.2f}" + (f" +- {error:.2f}" if error else "")
        print(f"| {c} | {paper} | {statistics.mean(angles):.1f} +- {sd(angles):.1f} | "
              + " ".join(f"{a:.1f}" for a in angles)
              + f" | {statistics.mean(plate):.1f} +- {sd(plate):.1f} | "
              f"{statistics.mean(float(r['flow_time_s']) for r in case_runs):.2f} | "
              f"{statistics.mean(float(r['wall_s']) for r in case_runs):.0f} | "
              f"{statistics.mean(float(r['us_per_particle_step']) for r in case_runs):.3f} |")
    walls = {c: statistics.mean(float(r["wall_s"]) for r in by_case[c]) for c in by_case}
    print()
    print("| spheres for | their wall [s] | the shape's [s] | saving | paper's saving |")
    print("|---|---|---|---|---|")
    for prefix in ("", "edem-"):
        for k in ("2", "3", "4"):
            c, shape = f"{prefix}spheres-for-{k}", f"{prefix}shape-{k}"
            if c in walls and shape in walls:
                print(f"| {prefix}Shape {k} | {walls[c]:.0f} | {walls[shape]:.0f} | "
                      f"{100 * (1 - walls[c] / walls[shape]):.1f} % | {PAPER_SAVING[k]} % |")
    for path in sorted((out / "calibration").glob("*.csv")):
        print()
        print(f"{path.stem}:")
        print("| mu_s,pp | eta_pp [mm] | angle [deg] | error [deg] | runs | wall per run [s] |")
        print("|---|---|---|---|---|---|")
        for r in runs.rows(path):
            print(f"| {float(r['sliding_friction']):.2f} | "
                  f"{1e3 * float(r['rolling_friction_m']):.4f} | {float(r['angle_deg']):.2f} | "
                  f"{float(r['error_deg']):.2f} | {r['runs']} | {float(r['wall_s']):.0f} |")


def calibration(out, png):
    """Every sphere run of the calibrations (shared by the targets): the mean angle and its
    standard error per sliding and rolling friction, and each target clump's band."""
    by_pair = defaultdict(list)
    for path in (out / "calibration" / "runs").glob("*-seed*/result.csv"):
        for r in runs.rows(path):
            m = re.match(r"mu([0-9.]+)-eta([0-9.]+)mm", r["case"])
            by_pair[(float(m.group(1)), float(m.group(2)))].append(pile(r))
    if not by_pair:
        return
    fig, ax = plt.subplots(figsize=(8, 4.2))
    for k, mu in enumerate(sorted({mu for mu, _ in by_pair})):
        at = sorted((eta, statistics.mean(v), sd_of_mean(v))
                    for (m, eta), v in by_pair.items() if m == mu)
        ax.errorbar([a[0] for a in at], [a[1] for a in at], yerr=[a[2] for a in at],
                    fmt="o-", color=f"C{k}", capsize=3, lw=1, label=f"spheres, mu_s {mu:.2f}")
    finished = runs.results(out)
    for k, path in enumerate(sorted((out / "calibration").glob("*.csv"))):
        angles = [pile(r) for r in finished if r["case"] == path.stem]
        if len(angles) > 1:
            mean, error = statistics.mean(angles), sd_of_mean(angles)
            ax.axhspan(mean - error, mean + error, color="0.5", alpha=0.2)
            # side by side: two clumps of nearly one angle would print over each other
            ax.text(0.02 + 0.15 * k, mean, f"{path.stem} {mean:.1f}", fontsize=7, va="bottom",
                    transform=ax.get_yaxis_transform())
    finish(fig, ax, "particle-particle rolling friction eta [mm]", "angle of repose [deg]",
           "Calibration runs (mean of their seeds) and the clumps' bands",
           png / "calibration.png", legend=7)


def sd_of_mean(values):
    return statistics.stdev(values) / len(values) ** 0.5 if len(values) > 1 else 0.0


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
    calibration(Path(sys.argv[1]), Path(sys.argv[2]))
    tables(Path(sys.argv[1]))
