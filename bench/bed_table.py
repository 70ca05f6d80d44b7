#!/usr/bin/env python3
"""Turns bench_bed's JSON output (--benchmark_out=FILE --benchmark_out_format=json, with
repetitions) into the markdown table of docs/benchmarks.md: the best repetition of ns per
particle-step and per contact (on a shared machine noise only ever adds time), and the ratio to
the hand-written baseline (a simulator in lanes, ".../lanes", to the baseline in lanes); then the
table of each simulator's scalar and vector paths side by side."""
import json
import sys

best = {}
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    if b.get("run_type") != "iteration":
        continue
    *policy, n = b["run_name"].split("/")[1:]
    key = ("/".join(policy), int(n))
    value = (b["particle_step"] * 1e9, b["contact"] * 1e9, b["contacts"])
    if key not in best or value[0] < best[key][0]:
        best[key] = value

policies = list(dict.fromkeys(p for p, _ in best))
policies.sort(key=lambda p: (not p.startswith("baseline"), p.count("/"), p))
sizes = sorted({n for _, n in best})
print("| simulator | " + " | ".join(f"N = {n}" for n in sizes) + " |")
print("|---|" + "---|" * len(sizes))
for policy in policies:
    cells = []
    for n in sizes:
        if (policy, n) not in best:
            cells.append("-")
            continue
        ps, c, _ = best[(policy, n)]
        reference = "baseline_hertz_mindlin/none" + ("/lanes" if policy.endswith("/lanes") else "")
        base = best.get((reference, n))
        ratio = f", {ps / base[0]:.2f}x" if base and not policy.startswith("baseline") else ""
        cells.append(f"{ps:.0f} ns ({c:.0f} ns/contact{ratio})")
    print(f"| {policy} | " + " | ".join(cells) + " |")
print()
print("touching contacts: " + ", ".join(f"N = {n}: {best[('baseline_hertz_mindlin/none', n)][2]:.0f}" for n in sizes
                                         if ("baseline_hertz_mindlin/none", n) in best))

print()
print("| simulator | " + " | ".join(f"N = {n}: scalar, lanes, lanes / scalar" for n in sizes) + " |")
print("|---|" + "---|" * len(sizes))
for policy in policies:
    if policy.endswith("/lanes") or not any((policy + "/lanes", n) in best for n in sizes):
        continue
    cells = []
    for n in sizes:
        scalar, lanes = best.get((policy, n)), best.get((policy + "/lanes", n))
        cells.append(f"{scalar[0]:.0f} ns, {lanes[0]:.0f} ns, {lanes[0] / scalar[0]:.2f}"
                     if scalar and lanes else "-")
    print(f"| {policy} | " + " | ".join(cells) + " |")
