#!/usr/bin/env python3
"""Turns the JSON of bench_sensitivity into SENSITIVITY_RESULTS.md (and the profile lines given as
a third argument, the top of `perf report` of the same run, when there are any)."""
import json
import platform
import sys
from datetime import date

r = json.load(open(sys.argv[1]))
out = sys.argv[2]
profile = open(sys.argv[3]).read().strip() if len(sys.argv) > 3 else ""
ratio = r["time_ratio"]
lines = ["# Sensitivity benchmarks", "",
         f"Measured by `scripts/run_benchmarks.sh` on {platform.node()} ({platform.machine()}), {date.today()}; "
         f"Release build; median of {r['repeats']} runs. All derivatives of the {r['case']} {r['speed_kt']:.0f} kt "
         f"{r['reduce']} eigenvalues with respect to {len(r['parameters'])} case parameters "
         "(benchmarks/sensitivity.cpp), in one run:", "",
         "| method | wall time (s) | ratio |", "|---|---|---|",
         f"| `analysis::sensitivity` (implicit function theorem, tangent derivatives, Richardson in p; "
         f"{r['model_rebuilds']} model rebuilds) | {r['sensitivity_seconds']:.3f} | {ratio:.2f} |",
         f"| central differences of re-trims (warm-started) and re-linearizations, step 1e-4 relative | "
         f"{r['differences_seconds']:.3f} | 1 |", "",
         f"The issue's aim is a ratio of 0.2 or less; measured {ratio:.2f}. "
         + ("Met." if ratio <= 0.2 else "Not met: each parameter costs four rebuilt models and four linearizations "
            "(the Richardson points) where the differences need two of each and two warm-started re-trims."), ""]
if "accuracy" in r:
    lines += ["Accuracy against a reference (Richardson-extrapolated differences of re-trims at steps 1e-3 and "
              "5e-4 relative, trims converged to 1e-13): the largest error over the simple eigenvalues, relative to "
              "the largest |dlambda/dp| of the parameter. A parameter that moves no eigenvalue (scale below 1e-8) is "
              "listed with its scale only.", "",
              "| parameter | max abs dlambda/dp | sensitivity error | re-trim difference error |", "|---|---|---|---|"]
    for a in r["accuracy"]:
        if a["scale"] < 1e-8:
            lines.append(f"| `{a['parameter']}` | {a['scale']:.1e} (no effect) | - | - |")
        else:
            lines.append(f"| `{a['parameter']}` | {a['scale']:.3g} | {a['error_sensitivity']:.1e} | "
                         f"{a['error_differences']:.1e} |")
    good = [a for a in r["accuracy"] if a["scale"] >= 1e-8]
    if good:
        lines += ["", f"Sensitivities: {min(a['error_sensitivity'] for a in good):.0e} to "
                  f"{max(a['error_sensitivity'] for a in good):.0e}; re-trim differences: "
                  f"{min(a['error_differences'] for a in good):.0e} to {max(a['error_differences'] for a in good):.0e}."]
if profile:
    lines += ["", "Profile of the sensitivity run (`perf report --no-children`, top entries):", "", "```", profile, "```"]
open(out, "w").write("\n".join(lines) + "\n")
