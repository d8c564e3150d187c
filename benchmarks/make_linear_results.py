#!/usr/bin/env python3
"""Turns the JSON of bench_linearization into LINEAR_RESULTS.md."""
import json
import platform
import sys
from datetime import date

r = json.load(open(sys.argv[1]))
out = sys.argv[2]
lines = ["# Linearization benchmarks", "",
         f"Measured by `scripts/run_benchmarks.sh` on {platform.node()} ({platform.machine()}), {date.today()}; "
         "Release build, `-O3 -march=native`; median of "
         f"{r['repeats']} runs (the Floquet rows: {max(1, r['repeats'] // 3)}). The UH-60A linear model about the 100 kt trim, nonrotating coordinates: "
         f"{r['states']} states (flap and lag of four blades with rates, Euler angles and rates, inertial velocity, "
         f"three inflow states), {r['inputs']} inputs.", "",
         "| model | AD (ms) | central differences (ms) | FD / AD |", "|---|---|---|---|"]
for key, label in [("one_azimuth", "at one azimuth"), ("averaged", f"averaged over {r['points']} azimuths (A0)"),
                   ("harmonics", f"harmonic matrices (2 harmonics, {r['points']} azimuths)"),
                   ("floquet", f"Floquet monodromy ({r['floquet_steps']} Lobatto steps)")]:
    if f"{key}_ad_seconds" not in r:
        continue
    a, f = r[f"{key}_ad_seconds"], r[f"{key}_fd_seconds"]
    lines.append(f"| {label} | {1000 * a:.2f} | {1000 * f:.2f} | {f / a:.1f}x |")
lines += ["", f"The central-difference A differs from the exact one by at most {r['fd_max_relative_difference_A']:.1e} "
          "of its largest entry (step 1e-5 relative, the case's `linearization.perturbation`)."]
if "floquet_max_monodromy_difference" in r:
    lines += ["", f"The monodromy matrices from AD and from central differences differ by at most "
              f"{r['floquet_max_monodromy_difference']:.1e}."]
open(out, "w").write("\n".join(lines) + "\n")
