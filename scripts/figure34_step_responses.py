#!/usr/bin/python3
"""The seed's figures 34-41: UH-60A responses to 1-inch steps in each control at 1 and 100 kt,
nonlinear (`rotorad simulate`) and linearized (`--linear`), as angular rates and accelerometers.

Usage: figure34_step_responses.py [ROTORAD] [OUT_DIR]
Writes OUT_DIR/figure34_steps_1kt.png and figure38_steps_100kt.png (default docs/figures) and a
markdown table of the 2-second responses on stdout. The seed's inputs are 1-inch steps at
t = 0.5 s, integrated for 8 s with TOLINT 1e-3 and 401 points (Table 10); here 4 s are plotted
(the unstable hover modes diverge afterwards). Needs python3-matplotlib (/usr/bin/python3).
"""
import csv
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

rotorad = sys.argv[1] if len(sys.argv) > 1 else "build/rotorad"
out_dir = sys.argv[2] if len(sys.argv) > 2 else "docs/figures"
CONTROLS = ["collective", "longitudinal", "lateral", "pedal"]
OUTPUTS = [("p", "p (deg/s)", 57.29578), ("q", "q (deg/s)", 57.29578), ("r", "r (deg/s)", 57.29578),
           ("a_z", "a_z (ft/s^2)", 1.0)]
TF = 4.0


def simulate(speed, control):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "s.csv")
        args = [rotorad, "simulate", "uh60a", "--speed", str(speed), "--input", f"{control}:step:1in@0.5",
                "--tf", str(TF), "--points", "201", "--linear", "--out", out]
        r = subprocess.run(args, capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"{' '.join(args)} failed:\n{r.stderr}")
        with open(out, newline="") as f:
            return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


print("| speed (kt) | 1-in step | output | nonlinear at 2 s | linearized at 2 s |")
print("|---|---|---|---|---|")
for speed, fig_no in ((1, 34), (100, 38)):
    fig, axes = plt.subplots(len(OUTPUTS), len(CONTROLS), figsize=(14, 9), sharex=True)
    for col, control in enumerate(CONTROLS):
        rows = simulate(speed, control)
        t = [r["t"] for r in rows]
        for row, (key, label, scale) in enumerate(OUTPUTS):
            ax = axes[row, col]
            ax.plot(t, [scale * r[key] for r in rows], label="nonlinear")
            ax.plot(t, [scale * r["linear_" + key] for r in rows], "--", label="linearized")
            ax.grid(True, alpha=0.3)
            if col == 0:
                ax.set_ylabel(label)
            if row == 0:
                ax.set_title(f"1-in {control} step")
            at2 = min(rows, key=lambda r: abs(r["t"] - 2.0))
            print(f"| {speed} | {control} | {key} | {scale * at2[key]:.3f} | {scale * at2['linear_' + key]:.3f} |")
        axes[-1, col].set_xlabel("time (s)")
    axes[0, 0].legend(fontsize=8)
    fig.suptitle(f"UH-60A, {speed} kt: responses to 1-inch steps at t = 0.5 s")
    fig.tight_layout()
    fig.savefig(f"{out_dir}/figure{fig_no}_steps_{speed}kt.png", dpi=90)
