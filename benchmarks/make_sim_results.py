#!/usr/bin/env python3
"""Turns the JSON of bench_simulation into SIM_RESULTS.md."""
import json
import platform
import sys
from datetime import date

r = json.load(open(sys.argv[1]))
out = sys.argv[2]
lines = ["# Simulation benchmarks", "",
         f"Measured by `scripts/run_benchmarks.sh` on {platform.node()} ({platform.machine()}, "
         f"{r.get('hardware_threads', '?')} hardware threads), {date.today()}; Release build, `-O3 -march=native`. "
         f"The UH-60A flap-lag model ({r['case']}: flap and lag of four blades, six fuselage DOF, three inflow "
         f"states) in rotating blade coordinates, {r.get('flight', '')}, "
         f"{r['rotor_revolutions']:.1f} rotor revolutions, TOLINT {r.get('tolerance', 1e-3)}, "
         f"{r['output_points']} output points, {r['repetitions']} repetitions (median; best in brackets). "
         f"One double model evaluation costs {r['double_evaluation_us']:.1f} us, a full AD Jacobian over the "
         f"{r['solved_accelerations']} solved accelerations ({r['ad_passes']} AD passes of 8) {r['ad_jacobian_us']:.1f} us; "
         "the simulator takes up to three leftover columns from double evaluations instead of a last AD pass "
         "(exact, since E is affine in the accelerations).", "",
         "| integrator | steps | derivatives | real-time factor | model | mass matrix | linear solve | integrator |",
         "|---|---|---|---|---|---|---|---|"]
for run in r["runs"]:
    sp = run["split_fraction"]
    lines.append(f"| {run['integrator']} | {run['steps']} | {run['rhs_evaluations']} | "
                 f"{run['real_time_factor']:.0f}x ({run['real_time_factor_best']:.0f}x) | "
                 f"{100 * sp['model_evaluation']:.0f} % | {100 * sp['mass_matrix_ad']:.0f} % | "
                 f"{100 * sp['linear_solve']:.0f} % | {100 * sp['integrator_overhead']:.1f} % |")
lines += ["", "The issue's aim is 100x real time on one core for the flap-lag model. Most of the cost is the exact "
          "mass matrix at every derivative; Verner 6(5) (the seed's DVERK) lands on every output time and so "
          "takes more steps than Dormand-Prince 5(4) with dense output."]
open(out, "w").write("\n".join(lines) + "\n")
