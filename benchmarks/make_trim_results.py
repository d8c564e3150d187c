#!/usr/bin/env python3
"""Turns the JSON of bench_trim_solvers (and optional sweep timings) into TRIM_RESULTS.md."""
import json
import platform
import sys
from datetime import date

solvers_path, sweep_path, out_path = sys.argv[1:4]
rows = json.load(open(solvers_path))
sweep = json.load(open(sweep_path)) if sweep_path != "-" else []

lines = ["# Trim solver benchmarks", ""]
lines.append(f"Measured by `scripts/run_benchmarks.sh` on {platform.node()} ({platform.machine()}), {date.today()}; "
             "Release build, `-O3 -march=native`. Each solve starts from the same initial guess "
             "(momentum-theory collective and inflow, everything else zero) and must reach max |F| <= 1e-9 "
             "(scaled residuals, `docs/model.md` 3.21). Wall time is the median of "
             f"{rows[0]['repeats']} solves in this one run. A model evaluation is one evaluation of the "
             "model at one trim azimuth; an AD pass of 8 directions counts as one (it costs about three "
             "double evaluations), and Ipopt's count includes the dense AD Jacobian that finds the sparsity "
             "structure.")
lines.append("")
lines.append("| case | point | unknowns | solver | converged | iterations | model evaluations | wall time (ms) |")
lines.append("|---|---|---|---|---|---|---|---|")
for r in rows:
    lines.append(f"| {r['case']} | {r['point']} | {r['unknowns']} | {r['solver']} | {r['converged']} | "
                 f"{r['iterations']} | {r['model_evaluations']} | {1000 * r['median_seconds']:.1f} |")
lines.append("")
lines.append("Ratios against the seed's method (Powell hybrid with central differences, `hybrid-fd`):")
lines.append("")
lines.append("| case | point | solver | model evaluations: baseline / solver | wall time: baseline / solver |")
lines.append("|---|---|---|---|---|")
base = {(r["case"], r["point"]): r for r in rows if r["solver"] == "hybrid-fd"}
for r in rows:
    if r["solver"] == "hybrid-fd":
        continue
    b = base[(r["case"], r["point"])]
    lines.append(f"| {r['case']} | {r['point']} | {r['solver']} | "
                 f"{b['model_evaluations'] / r['model_evaluations']:.2f}x | "
                 f"{b['median_seconds'] / r['median_seconds']:.2f}x |")
lines.append("")
if sweep:
    lines.append("Sweep throughput (`rotorad sweep uh60a`, continuation from the neighbouring point, "
                 "wall time of the whole command including start-up and the downwash-table cache load; "
                 "Ipopt with `--no-stick-bounds`, since the built-in case needs more than full forward stick "
                 "above about 115 kt and Ipopt would otherwise, correctly, report those points as not converged):")
    lines.append("")
    lines.append("| speeds (kt) | solver | workers | points | converged | wall time (s) | points per second |")
    lines.append("|---|---|---|---|---|---|---|")
    for s in sweep:
        lines.append(f"| {s['speeds']} | {s['solver']} | {s['jobs']} | {s['points']} | {s['converged']} | "
                     f"{s['seconds']:.2f} | {s['points'] / s['seconds']:.1f} |")
    lines.append("")
ip = [(base[(r["case"], r["point"])], r) for r in rows if r["solver"] == "ipopt"]
ev = [b["model_evaluations"] / r["model_evaluations"] for b, r in ip]
tm = [b["median_seconds"] / r["median_seconds"] for b, r in ip]
lines.append(f"What this shows: Ipopt with the exact sparse Jacobian needs {min(ev):.1f}-{max(ev):.1f}x fewer model "
             f"evaluations than the seed's method, whose Jacobians cost 2n residuals each, and runs "
             f"{min(tm):.2f}-{max(tm):.2f}x as fast in wall time. The time gain is smaller than the evaluation "
             "gain because Ipopt forms a Jacobian at every iteration, an AD pass costs about three double "
             "evaluations, and the interior-point machinery adds a few milliseconds for these 20-40 unknown "
             "systems. The Powell hybrid with the exact AD Jacobian (`hybrid-ad`, the default of `rotorad trim`) "
             "is the fastest square solver; Ipopt is the one that takes objectives, bounds and stick-travel limits.")
open(out_path, "w").write("\n".join(lines) + "\n")
