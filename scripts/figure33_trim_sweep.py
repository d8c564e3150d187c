#!/usr/bin/python3
"""The seed's figure 33: UH-60A trim against airspeed, with and without the main-rotor wake on the
tail, controls in percent of travel and the pitch attitude.

Usage: figure33_trim_sweep.py [ROTORAD] [OUT_DIR]
1. `rotorad sweep uh60a --speed 0:5:150` with the built-in case (stabilator at 0 deg, roll and pitch
   adjusted), with and without the wake (`tail.wake.enabled=false`): the convergence check.
2. The seed's own trims at 25-kt steps: stabilator at 40 deg for 0-50 kt, 11.3 deg at 75 kt and
   4 deg for 100-150 kt; roll and pitch adjusted up to 50 kt, pitch and heading (roll fixed at 0)
   above, all with `rotorad trim`.
Writes OUT_DIR/figure33_trim.png (default docs/figures), the CSV files beside it, and a markdown
table on stdout. Needs Debian's python3-matplotlib (run with /usr/bin/python3).
"""
import csv
import json
import math
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

rotorad = sys.argv[1] if len(sys.argv) > 1 else "build/rotorad"
out_dir = sys.argv[2] if len(sys.argv) > 2 else "docs/figures"
os.makedirs(out_dir, exist_ok=True)
NO_WAKE = ["--set", "tail.wake.enabled=false"]
QUANTITIES = [("collective_percent", "collective (%)"), ("longitudinal_percent", "longitudinal (%)"),
              ("lateral_percent", "lateral (%)"), ("pedal_percent", "pedal (%)"), ("pitch_deg", "pitch attitude (deg)")]


def sweep(tag, extra):
    path = os.path.join(out_dir, f"figure33_sweep_{tag}.csv")
    cmd = [rotorad, "sweep", "uh60a", "--speed", "0:5:150", "--jobs", "2", "--restart", "--out", path] + extra
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode not in (0, 1):
        sys.exit(f"{' '.join(cmd)} failed:\n{r.stderr}")
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def seed_point(speed, extra):
    incidence = 40.0 if speed <= 50 else 11.3 if speed < 100 else 4.0
    args = [rotorad, "trim", "uh60a", "--speed", str(speed), "--json"] + extra
    for i in (0, 1):  # both stabilator halves
        args += ["--set", f"tail.surfaces[{i}].incidence={math.radians(incidence)!r}"]
    if speed > 50:
        args += ["--set", 'trim.fixed_dofs=["theta_y","theta_z"]']
    r = subprocess.run(args, capture_output=True, text=True)
    j = json.loads(r.stdout)
    row = {"speed_kt": speed, "converged": j["converged"], "incidence_deg": incidence,
           "pitch_deg": j["attitude"]["pitch_deg"]}
    for p in j["pilot_controls"]:
        row[p["name"] + "_percent"] = p["percent"]
    return row


sweeps = {"wake": sweep("wake", []), "no wake": sweep("no_wake", NO_WAKE)}
seed = {"wake": [seed_point(v, []) for v in range(0, 151, 25)],
        "no wake": [seed_point(v, NO_WAKE) for v in range(0, 151, 25)]}

fig, axes = plt.subplots(len(QUANTITIES), 1, figsize=(6.5, 11), sharex=True)
for ax, (key, label) in zip(axes, QUANTITIES):
    for (tag, rows), style in zip(sweeps.items(), ["-", "--"]):
        ok = [r for r in rows if r["converged"] in ("true", "1", "True")]
        ax.plot([float(r["speed_kt"]) for r in ok], [float(r[key]) for r in ok], style, color="C0",
                label=f"built-in case, {tag}")
    for (tag, rows), marker in zip(seed.items(), ["o", "s"]):
        ax.plot([r["speed_kt"] for r in rows], [r[key] for r in rows], marker, color="C1", fillstyle="none",
                label=f"seed's stabilator settings, {tag}")
    ax.set_ylabel(label)
    ax.grid(True, alpha=0.3)
axes[0].legend(fontsize=7)
axes[0].set_title("UH-60A trim, straight and level flight")
axes[-1].set_xlabel("airspeed (kt)")
fig.tight_layout()
fig.savefig(os.path.join(out_dir, "figure33_trim.png"), dpi=110)

for tag, rows in sweeps.items():
    bad = [r["speed_kt"] for r in rows if r["converged"] not in ("true", "1", "True")]
    print(f"sweep ({tag}): {len(rows)} points, {len(rows) - len(bad)} converged" + (f", failed at {bad}" if bad else ""))
print()
print("| airspeed (kt) | stabilator (deg) | wake | collective (%) | longitudinal (%) | lateral (%) | pedal (%) | pitch (deg) |")
print("|---|---|---|---|---|---|---|---|")
for tag, rows in seed.items():
    for r in rows:
        print(f"| {r['speed_kt']} | {r['incidence_deg']} | {tag} | {r['collective_percent']:.1f} | "
              f"{r['longitudinal_percent']:.1f} | {r['lateral_percent']:.1f} | {r['pedal_percent']:.1f} | "
              f"{r['pitch_deg']:.2f} |" + ("" if r["converged"] else " not converged"))
