#!/usr/bin/python3
"""The seed's figure 26: blade equilibrium flap, lag and torsion of the Table 8 rotor over azimuth,
with both reverse-flow formulations (the seed's "correct" mirrored one and reference 8's
sign-omitted one).

Usage: figure26_blade_response.py [ROTORAD] [MU] [OUT.png]
Runs `rotorad trim flt-rotor --speed MU --json` twice (default build/rotorad, mu 0.3: the seed's
advance ratio is not legible), evaluates blade 1's Fourier series and writes
docs/figures/figure26_blade_response.png and a markdown table of the harmonics on stdout. Needs
Debian's python3-matplotlib (run with /usr/bin/python3).
"""
import json
import math
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

rotorad = sys.argv[1] if len(sys.argv) > 1 else "build/rotorad"
mu = sys.argv[2] if len(sys.argv) > 2 else "0.3"
out = sys.argv[3] if len(sys.argv) > 3 else "docs/figures/figure26_blade_response.png"

FORMS = [("mirrored", "mirrored (seed, believed correct)"), ("sign-omitted", "sign omitted (reference 8)")]


def trim(form):
    cmd = [rotorad, "trim", "flt-rotor", "--speed", mu, "--json", "--set", f'rotor.aero.reverse_flow="{form}"']
    r = subprocess.run(cmd, capture_output=True, text=True)
    j = json.loads(r.stdout)
    if not j["converged"]:
        sys.exit(f"trim with {form} did not converge: {j.get('message')}")
    return j


def series(h, dof, psi):
    v = h[dof + "_0"]
    n = 1
    while f"{dof}_{n}c" in h:
        v += h[f"{dof}_{n}c"] * math.cos(n * psi) + h[f"{dof}_{n}s"] * math.sin(n * psi)
        n += 1
    return v


results = {form: trim(form) for form, _ in FORMS}
psi = [2 * math.pi * k / 180 for k in range(181)]
fig, axes = plt.subplots(3, 1, figsize=(6.5, 8), sharex=True)
for ax, dof in zip(axes, ["flap", "lag", "torsion"]):
    for (form, label), style in zip(FORMS, ["-", "--"]):
        h = results[form]["harmonics"]
        ax.plot([math.degrees(p) for p in psi], [math.degrees(series(h, dof, p)) for p in psi], style, label=label)
    ax.set_ylabel(f"{dof} (deg)")
    ax.grid(True, alpha=0.3)
axes[0].legend(fontsize=8)
axes[0].set_title(f"Table 8 rotor, blade equilibrium, mu = {mu}, C_W = 0.005")
axes[-1].set_xlabel("blade azimuth psi (deg)")
axes[-1].set_xticks(range(0, 361, 45))
fig.tight_layout()
fig.savefig(out, dpi=110)

print("| harmonic (deg) | " + " | ".join(f for f, _ in FORMS) + " |")
print("|---|" + "---|" * len(FORMS))
for dof in ["flap", "lag", "torsion"]:
    for k in ["0", "1c", "1s", "2c", "2s"]:
        name = f"{dof}_{k}"
        print(f"| {name} | " + " | ".join(f"{math.degrees(results[f]['harmonics'][name]):.3f}" for f, _ in FORMS) + " |")
