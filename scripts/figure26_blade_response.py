#!/usr/bin/python3
"""The seed's figure 26: blade equilibrium flap, lag and torsion of the Table 8 rotor over azimuth,
with both reverse-flow formulations (the seed's "correct" mirrored one and reference 8's
sign-omitted one).

Usage: figure26_blade_response.py [ROTORAD] [MU] [OUT_DIR]
Runs `rotorad trim flt-rotor --speed MU --json` twice (default build/rotorad, mu 0.3: the seed's
advance ratio is not legible), evaluates blade 1's Fourier series, writes
OUT_DIR/figure26_blade_response.png (default docs/figures) and prints the markdown section.
As a module: compute(), plot(), markdown() (used by scripts/validation_report.py).
Needs Debian's python3-matplotlib (run with /usr/bin/python3).
"""
import math
import sys

from figure_common import plt, run_json, savefig, table, image, RunError

FORMS = [("mirrored", "mirrored (seed, believed correct)"), ("sign-omitted", "sign omitted (reference 8)")]
DOFS = ["flap", "lag", "torsion"]
PNG = "figure26_blade_response.png"
N_PSI = 360


def trim(rotorad, mu, form):
    j = run_json([rotorad, "trim", "flt-rotor", "--speed", mu, "--json",
                  "--set", f'rotor.aero.reverse_flow="{form}"'], ok=(0, 1))
    if not j["converged"]:
        raise RunError(f"trim of flt-rotor with {form} did not converge: {j.get('message')}")
    return j


def series(h, dof, psi):
    v = h[dof + "_0"]
    n = 1
    while f"{dof}_{n}c" in h:
        v += h[f"{dof}_{n}c"] * math.cos(n * psi) + h[f"{dof}_{n}s"] * math.sin(n * psi)
        n += 1
    return v


def compute(rotorad, mu="0.3", jobs=2):
    trims = {form: trim(rotorad, mu, form) for form, _ in FORMS}
    psi = [2 * math.pi * k / N_PSI for k in range(N_PSI + 1)]
    curves = {form: {dof: [math.degrees(series(trims[form]["harmonics"], dof, p)) for p in psi] for dof in DOFS}
              for form, _ in FORMS}
    # the formulations' difference over azimuth, relative to the peak of the mirrored response
    diff = {}
    for dof in DOFS:
        a, b = curves["mirrored"][dof], curves["sign-omitted"][dof]
        d = [abs(x - y) for x, y in zip(a, b)]
        k = max(range(len(d)), key=lambda i: d[i])
        lo = hi = k  # the contiguous azimuth range around the largest difference where it exceeds half of it
        while lo > 0 and d[lo - 1] > 0.5 * d[k]:
            lo -= 1
        while hi < len(d) - 1 and d[hi + 1] > 0.5 * d[k]:
            hi += 1
        diff[dof] = {"relative": d[k] / max(abs(x) for x in a), "psi_deg": 360.0 * k / N_PSI,
                     "half_range_deg": (360.0 * lo / N_PSI, 360.0 * hi / N_PSI)}
    return {"mu": mu, "trims": trims, "psi_deg": [math.degrees(p) for p in psi], "curves": curves, "diff": diff}


def plot(data, fig_dir):
    fig, axes = plt.subplots(3, 1, figsize=(6.5, 8), sharex=True)
    for ax, dof in zip(axes, DOFS):
        for (form, label), style in zip(FORMS, ["-", "--"]):
            ax.plot(data["psi_deg"], data["curves"][form][dof], style, label=label)
        ax.set_ylabel(f"{dof} (deg)")
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=8)
    axes[0].set_title(f"Table 8 rotor, blade equilibrium, mu = {data['mu']}, C_W = 0.005")
    axes[-1].set_xlabel("blade azimuth psi (deg)")
    axes[-1].set_xticks(range(0, 361, 45))
    fig.tight_layout()
    return [savefig(fig, fig_dir, PNG, dpi=110)]


def harmonics_table(data):
    rows = []
    for dof in DOFS:
        for k in ["0", "1c", "1s", "2c", "2s"]:
            name = f"{dof}_{k}"
            rows.append([name] + [f"{math.degrees(data['trims'][f]['harmonics'][name]):.3f}" for f, _ in FORMS])
    return table(["harmonic (deg)"] + [f for f, _ in FORMS], rows)


def markdown(data, fig_rel="figures"):
    d = data["diff"]
    t = d["torsion"]
    pct = {k: round(100 * v["relative"]) for k, v in d.items()}
    order = sorted(DOFS, key=lambda k: -d[k]["relative"])
    order_text = ("torsion most, flap less and lag least"
                  if order == ["torsion", "flap", "lag"] else
                  f"the order is {', '.join(order)} (largest first), NOT the torsion, flap, lag order expected")
    res = max(data["trims"][f]["residual_norm"] for f, _ in FORMS)
    return f"""## Figure 26: blade equilibrium of the Table 8 rotor, both reverse-flow formulations

`rotorad trim flt-rotor --speed {data['mu']}` (nondimensional: advance ratio {data['mu']}, which the OCR does not
show; C_W = 0.005 from the chosen g, nhTRM = 6, flap, lag and torsion with the roll and pitch moment,
x and z force equations, Table 8), once with `rotor.aero.reverse_flow = "mirrored"` (the seed's
interpretation, believed correct) and once with `"sign-omitted"` (reference 8's formulation, which
the seed reintroduced to compare with it). Both trims converge (max |F| <= {res:.0e}). Module
`scripts/figure26_blade_response.py`.

{image(fig_rel, PNG, "figure 26")}

{harmonics_table(data)}

What agrees with the seed: the formulation changes the torsion response strongly (the largest
difference over azimuth is {pct['torsion']} % of the torsion's peak, at psi = {t['psi_deg']:.0f} deg, and more than half of
it between {t['half_range_deg'][0]:.0f} and {t['half_range_deg'][1]:.0f} deg, on the retreating side where the reverse-flow region lies),
the lag response {pct['lag']} % and the flap response {pct['flap']} % (at psi = {d['flap']['psi_deg']:.0f} deg): {order_text}.
`tests/test_trim_physics.cpp` checks that ordering.
What cannot be compared: the seed's curves themselves are unreadable in the OCR, and so is its
advance ratio; the magnitudes above are rotorad's, not read off the figure.
"""


def main():
    rotorad = sys.argv[1] if len(sys.argv) > 1 else "build/rotorad"
    mu = sys.argv[2] if len(sys.argv) > 2 else "0.3"
    out_dir = sys.argv[3] if len(sys.argv) > 3 else "docs/figures"
    data = compute(rotorad, mu)
    plot(data, out_dir)
    print(markdown(data))


if __name__ == "__main__":
    main()
