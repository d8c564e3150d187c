#!/usr/bin/python3
"""The seed's figures 27-31: Bousman's hingeless rotor on a pitch/roll gimbal in hover (air
resonance). Modal frequencies and the damping of the regressing lag, body pitch and body roll
modes against rotor speed at 0 and 9 deg blade pitch, and the regressing lag damping against blade
pitch at several rotor speeds.

Usage: figure27_air_resonance.py [ROTORAD] [OUT_DIR]
Runs `rotorad linearize bousman --set rotor.omega=W --hold pitch_0=P --json` over the grid
(nonrotating coordinates; the hover model is constant over azimuth), writes
OUT_DIR/figure27_frequencies.png, figure29_damping.png, figure30_pitch_sweep.png (default
docs/figures) and a markdown table on stdout. Needs python3-matplotlib (/usr/bin/python3).
"""
import json
import math
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

rotorad = sys.argv[1] if len(sys.argv) > 1 else "build/rotorad"
out_dir = sys.argv[2] if len(sys.argv) > 2 else "docs/figures"


def modes(rpm, pitch_deg):
    omega = rpm * 2 * math.pi / 60
    args = [rotorad, "linearize", "bousman", "--set", f"rotor.omega={omega!r}", "--hold", f"pitch_0={pitch_deg}",
            "--json"]
    r = subprocess.run(args, capture_output=True, text=True)
    if r.returncode != 0:
        return None
    return [e for e in json.loads(r.stdout)["eigenvalues"] if e["im"] > 1e-9]


def pick(ms, prefix, lowest=True):
    c = [e for e in ms if e["label"].startswith(prefix)]
    if not c:
        return None
    return min(c, key=lambda e: e["im"]) if lowest else max(c, key=lambda e: e["im"])


def identified(ms):
    return {"regressing lag": pick(ms, "lag_1"), "body pitch": pick(ms, "theta_y"), "body roll": pick(ms, "theta_x"),
            "regressing flap": pick(ms, "flap_1")}


rpms = list(range(100, 1001, 20))
data = {}
for pitch in (0, 9):
    data[pitch] = []
    for rpm in rpms:
        ms = modes(rpm, pitch)
        if ms is not None:
            data[pitch].append((rpm, ms, identified(ms)))

# figure 27/28: frequencies of all oscillatory modes (Hz) against rotor speed
fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
for ax, pitch in zip(axes, (0, 9)):
    for rpm, ms, _ in data[pitch]:
        ax.plot([rpm] * len(ms), [e["im"] / (2 * math.pi) for e in ms], ".", color="0.6", ms=3)
    for name, color in [("regressing lag", "C3"), ("body pitch", "C0"), ("body roll", "C2")]:
        pts = [(rpm, idd[name]["im"] / (2 * math.pi)) for rpm, _, idd in data[pitch] if idd[name]]
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "-", color=color, label=name)
    ax.set_title(f"blade pitch {pitch} deg")
    ax.set_xlabel("rotor speed (rpm)")
    ax.set_ylim(0, 20)
    ax.grid(True, alpha=0.3)
axes[0].set_ylabel("modal frequency (Hz)")
axes[0].legend(fontsize=8)
fig.suptitle("Bousman rotor on a gimbal, hover: modal frequencies (nonrotating)")
fig.tight_layout()
fig.savefig(f"{out_dir}/figure27_frequencies.png", dpi=100)

# figure 29 style: damping (real part, 1/s) of the regressing lag, body pitch and roll modes
fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
for ax, pitch in zip(axes, (0, 9)):
    for name, color in [("regressing lag", "C3"), ("body pitch", "C0"), ("body roll", "C2")]:
        pts = [(rpm, idd[name]["re"]) for rpm, _, idd in data[pitch] if idd[name]]
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "-", color=color, label=name)
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_title(f"blade pitch {pitch} deg")
    ax.set_xlabel("rotor speed (rpm)")
    ax.set_ylim(-6, 1)
    ax.grid(True, alpha=0.3)
axes[0].set_ylabel("real part of the eigenvalue (1/s)")
axes[0].legend(fontsize=8)
fig.suptitle("Bousman rotor, hover: modal damping against rotor speed")
fig.tight_layout()
fig.savefig(f"{out_dir}/figure29_damping.png", dpi=100)

# figures 30-31: regressing lag damping against blade pitch at several rotor speeds
pitches = [p / 2 for p in range(-8, 21)]
fig, ax = plt.subplots(figsize=(6.5, 4.5))
for rpm in (620, 650, 700, 750, 800, 900):
    pts = []
    for pitch in pitches:
        ms = modes(rpm, pitch)
        if ms:
            lag = identified(ms)["regressing lag"]
            if lag:
                pts.append((pitch, lag["re"]))
    ax.plot([p[0] for p in pts], [p[1] for p in pts], "-", label=f"{rpm} rpm")
ax.axhline(0.0, color="k", lw=0.8)
ax.set_xlabel("blade pitch (deg)")
ax.set_ylabel("regressing lag real part (1/s)")
ax.grid(True, alpha=0.3)
ax.legend(fontsize=8)
ax.set_title("Bousman rotor, hover: regressing lag damping against blade pitch")
fig.tight_layout()
fig.savefig(f"{out_dir}/figure30_pitch_sweep.png", dpi=100)

print("| rotor speed (rpm) | pitch (deg) | regressing lag (Hz, 1/s) | body pitch (Hz, 1/s) | body roll (Hz, 1/s) |")
print("|---|---|---|---|---|")
for pitch in (0, 9):
    for rpm, _, idd in data[pitch]:
        if rpm % 100 == 0:
            cells = []
            for name in ("regressing lag", "body pitch", "body roll"):
                e = idd[name]
                cells.append(f"{e['im'] / (2 * math.pi):.2f}, {e['re']:.3f}" if e else "-")
            print(f"| {rpm} | {pitch} | " + " | ".join(cells) + " |")
