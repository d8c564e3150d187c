#!/usr/bin/python3
"""Beyond the seed: Floquet characteristic exponents of the periodic UH-60A linear model against the
eigenvalues of the constant-coefficient (averaged, A_0) model, against airspeed.

Usage: figure_floquet_vs_averaged.py [ROTORAD] [OUT_DIR]
Runs `rotorad periodic uh60a --speed V --floquet --json` and `rotorad linearize uh60a --speed V
--json` for V = 0, 25, ..., 150 kt (nonrotating coordinates, docs/periodic.md), writes
OUT_DIR/floquet_vs_averaged.png (default docs/figures) and prints the markdown section. As a
module: compute(), plot(), markdown() (used by scripts/validation_report.py). Needs Debian's
python3-matplotlib and numpy (run with /usr/bin/python3).
"""
import sys

import figure_common
from figure_common import plt, run_json, pmap, savefig, table, image, root_text

SPEEDS = tuple(range(0, 151, 25))
PNG = "floquet_vs_averaged.png"
LONGITUDINAL = ("theta_y", "theta_y_dot", "R_mx_dot", "R_mz_dot")
LATERAL = ("theta_x", "theta_x_dot", "theta_z", "theta_z_dot", "R_my_dot")
AMBIGUOUS = 0.5  # distance to the paired A_0 root over the distance to the next nearest one
HEADING = 1e-4   # |lambda| below this: the neutral heading root, left out


def is_body(label):
    return label in LONGITUDINAL or label in LATERAL


def point(rotorad, speed):
    p = run_json([rotorad, "periodic", "uh60a", "--speed", str(speed), "--floquet", "--json"])
    lin = run_json([rotorad, "linearize", "uh60a", "--speed", str(speed), "--json"])
    f = p["floquet"]
    a0 = [complex(e["re"], e["im"]) for e in lin["eigenvalues"]]
    labels = [e["label"] for e in lin["eigenvalues"]]
    cc = [complex(c["re"], c["im"]) for c in f["constant_coefficient"]]
    # the averaged model of `linearize` and the A_0 of `periodic` are the same matrix
    consistency = max(min(abs(z - w) for w in a0) for z in cc)
    a0max = max(abs(x) for row in p["A0"] for x in row)
    harm = max(abs(x) for name in p["matrix_names"] if name.startswith("A") and name != "A0" for row in p[name]
               for x in row)
    modes = []
    for e, c in zip(f["exponents"], f["constant_coefficient"]):
        if e["im"] < -1e-12:
            continue  # conjugate pairs: the upper one
        eta, lam = complex(e["re"], e["im"]), complex(c["re"], c["im"])
        k = min(range(len(a0)), key=lambda i: abs(a0[i] - lam))
        others = [abs(eta - w) for i, w in enumerate(a0) if i != k]
        d = abs(eta - lam)
        modes.append({"eta": eta, "lam": lam, "label": labels[k], "floquet_label": e["label"], "shift": e["shift"],
                      "d": d, "rel": d / max(abs(lam), HEADING), "ambiguity": d / min(others) if others else 0.0})
    return {"speed": speed, "modes": modes, "consistency": consistency, "harmonic_ratio": harm / a0max,
            "error_estimate": f["integration_error_estimate"], "steps": f["steps"], "converged": f["converged"],
            "period_s": p["period"]["seconds"]}


def compute(rotorad, speeds=SPEEDS, jobs=2):
    return {"points": pmap(lambda v: point(rotorad, v), speeds, jobs)}


def body_modes(pt):
    return [m for m in pt["modes"] if is_body(m["label"]) and abs(m["lam"]) > HEADING]


def kind(m):
    axis = "long." if m["label"] in LONGITUDINAL else "lat.-dir."
    return axis + (" osc." if abs(m["lam"].imag) > 1e-9 else " real")


def plot(data, fig_dir):
    pts = data["points"]
    fig, axes = plt.subplots(3, 1, figsize=(7.5, 10), sharex=True)
    first = True
    for pt in pts:
        bm = body_modes(pt)
        v = pt["speed"]
        for m in bm:
            c = "C0" if m["label"] in LONGITUDINAL else "C3"
            axes[0].plot(v - 1.5, m["lam"].real, "o", color=c, fillstyle="none")
            axes[0].plot(v + 1.5, m["eta"].real, "x", color=c)
            axes[1].plot(v - 1.5, abs(m["lam"].imag), "o", color=c, fillstyle="none")
            axes[1].plot(v + 1.5, abs(m["eta"].imag), "x", color=c)
        body_rel = [m["rel"] for m in bm]
        rotor_rel = [m["rel"] for m in pt["modes"] if not is_body(m["label"])]
        axes[2].semilogy([v], [max(body_rel)], "s", color="k", label="body modes, largest" if first else None)
        axes[2].semilogy([v], [sorted(body_rel)[len(body_rel) // 2]], "^", color="0.5",
                         label="body modes, median" if first else None)
        axes[2].semilogy([v], [max(rotor_rel)], "o", color="C2", fillstyle="none",
                         label="rotor and inflow modes, largest" if first else None)
        axes[2].semilogy([v], [pt["harmonic_ratio"]], "d", color="C1",
                         label="max |A_n| / max |A_0|, n >= 1" if first else None)
        first = False
    axes[0].plot([], [], "o", color="C0", fillstyle="none", label="A_0 eigenvalue, longitudinal label")
    axes[0].plot([], [], "x", color="C0", label="Floquet exponent, longitudinal label")
    axes[0].plot([], [], "o", color="C3", fillstyle="none", label="A_0 eigenvalue, lateral-directional label")
    axes[0].plot([], [], "x", color="C3", label="Floquet exponent, lateral-directional label")
    axes[0].axhline(0.0, color="k", lw=0.6)
    axes[0].set_ylabel("real part (1/s)")
    axes[0].set_yscale("symlog", linthresh=0.1)
    axes[0].legend(fontsize=7)
    axes[1].set_ylabel("imaginary part (rad/s)")
    axes[2].set_ylabel("|eta - lambda| / |lambda|")
    axes[2].legend(fontsize=7)
    axes[2].set_xlabel("airspeed (kt)")
    for a in axes:
        a.grid(True, which="both", alpha=0.3)
    axes[0].set_title("UH-60A body modes: Floquet exponents (x), A_0 eigenvalues (o)")
    fig.tight_layout()
    return [savefig(fig, fig_dir, PNG)]


def modes_table(data):
    rows = []
    for pt in data["points"]:
        for m in sorted(body_modes(pt), key=lambda m: abs(m["lam"])):
            flags = []
            if m["floquet_label"] != m["label"]:
                flags.append(f"Floquet label {m['floquet_label']}")
            if m["ambiguity"] > AMBIGUOUS:
                flags.append(f"ambiguous ({m['ambiguity']:.2f})")
            if m["shift"]:
                flags.append(f"shift {m['shift']:+d}")
            rows.append([pt["speed"], m["label"], kind(m), root_text(m["lam"]), root_text(m["eta"]),
                         f"{m['d']:.2e}", f"{100 * m['rel']:.2f}", ", ".join(flags) or "-"])
    return table(["V (kt)", "A_0 label", "kind", "A_0 eigenvalue", "Floquet exponent", "abs. diff. (1/s)",
                  "rel. diff. (%)", "notes"], rows)


def summary_table(data):
    rows = []
    for pt in data["points"]:
        bm = body_modes(pt)
        worst = max(bm, key=lambda m: m["rel"])
        rotor = max((m for m in pt["modes"] if not is_body(m["label"])), key=lambda m: m["rel"])
        rows.append([pt["speed"], f"{pt['harmonic_ratio']:.3f}", f"{max(m['d'] for m in bm):.2e}",
                     f"{100 * worst['rel']:.2f} ({worst['label']}, {root_text(worst['lam'], 3)})",
                     f"{100 * rotor['rel']:.2f} ({rotor['label']})", pt["steps"], f"{pt['error_estimate']:.0e}",
                     f"{pt['consistency']:.0e}"])
    return table(["V (kt)", "max abs A_n / max abs A_0", "body: max abs. diff. (1/s)", "body: max rel. diff. (%)",
                  "rotor/inflow: max rel. diff. (%)", "Floquet steps", "error estimate",
                  "linearize vs A_0 eig."], rows)


def markdown(data, fig_rel="figures"):
    pts = data["points"]
    worst = {pt["speed"]: max(m["rel"] for m in body_modes(pt)) for pt in pts}
    first_1pct = next((v for v, r in worst.items() if r > 0.01), None)
    hover = pts[0]
    last = pts[-1]
    ambiguous = sum(1 for pt in pts for m in body_modes(pt) if m["ambiguity"] > AMBIGUOUS)
    relabel = sum(1 for pt in pts for m in body_modes(pt) if m["floquet_label"] != m["label"])
    sign_flip = [(pt["speed"], m) for pt in pts for m in body_modes(pt)
                 if (m["lam"].real > 0) != (m["eta"].real > 0) and abs(m["lam"].real) > 1e-9]
    flip_text = ("; ".join(f"{v} kt {m['label']} {root_text(m['lam'])} against {root_text(m['eta'])}" for v, m in sign_flip)
                 if sign_flip else "none")
    # the near-neutral roots, where a small absolute change is a large relative one
    neutral = [(pt["speed"], m) for pt in pts for m in body_modes(pt) if abs(m["lam"]) < 0.05]
    first_abs = next((pt["speed"] for pt in pts if max(m["d"] for m in body_modes(pt)) > 0.01), None)
    rotor = max(((pt["speed"], m) for pt in pts for m in pt["modes"] if not is_body(m["label"])),
                key=lambda x: x[1]["rel"])
    body_max = max(((pt["speed"], m) for pt in pts for m in body_modes(pt)), key=lambda x: x[1]["rel"])
    if rotor[1]["rel"] >= body_max[1]["rel"]:
        rotor_text = (f"The rotor and inflow modes differ by as much or more: up to {100 * rotor[1]['rel']:.1f} % "
                      f"({rotor[1]['label']}, {rotor[0]} kt).")
    else:
        rotor_text = (f"The rotor and inflow modes differ by less in relative terms: at most "
                      f"{100 * rotor[1]['rel']:.1f} % ({rotor[1]['label']} at {rotor[0]} kt), against "
                      f"{100 * body_max[1]['rel']:.1f} % for the body root {root_text(body_max[1]['lam'])} at {body_max[0]} kt; "
                      "the large relative body differences are those of roots near zero.")
    at100 = next((pt for pt in pts if pt["speed"] == 100), None)
    name_text = ""
    if at100:
        osc = sorted((m for m in body_modes(at100) if abs(m["lam"].imag) > 1e-9), key=lambda m: abs(m["lam"]))
        if len(osc) >= 2:
            name_text = (f" At 100 kt the lowest-frequency oscillatory body root, {root_text(osc[0]['lam'])} "
                         f"(label {osc[0]['label']}), is the phugoid and the next, {root_text(osc[1]['lam'])} (label "
                         f"{osc[1]['label']}), the dutch roll of the 8-state model of figure 44; the phugoid's dominant "
                         "state is the heading there, so its kind reads lateral-directional: the label alone is a "
                         "poor classifier, and no mode names are assigned automatically.")
    neutral_text = ", ".join(f"{v} kt {root_text(m['lam'], 4)} -> {root_text(m['eta'], 4)}" for v, m in neutral)
    return f"""## Beyond the seed: Floquet exponents against the averaged model, UH-60A, 0-150 kt

The seed linearizes about the trim and averages the periodic coefficients over the rotor period
(A_0, eq. 227); rotorad can also keep the periodicity and compute the Floquet characteristic
exponents of x' = A(psi) x (docs/periodic.md). Module `scripts/figure_floquet_vs_averaged.py`: for
V = {', '.join(str(p['speed']) for p in pts)} kt it runs `rotorad periodic uh60a --speed V --floquet --json` (nonrotating
coordinates, adaptive Lobatto IIIA integration to 1e-10, 2 harmonics on 20 azimuths) and
`rotorad linearize uh60a --speed V --json` (the averaged model, 20 azimuths), with the built-in case's
trim. Each exponent is paired with an A_0 eigenvalue by rotorad's frequency-ambiguity rule
(nearest first, shifted by i k w_f; docs/periodic.md section 3). Body modes are the roots whose
A_0 eigenvector's dominant state (the `label` of `rotorad linearize --json`) is a fuselage state:
longitudinal for theta_y, its rate, R_mx' and R_mz'; lateral-directional for theta_x, theta_z,
their rates and R_my'. The neutral heading root is left out.

{image(fig_rel, PNG, "Floquet exponents against averaged-model eigenvalues")}

Summary per airspeed (relative differences |eta - lambda| / |lambda|; the last column is the
largest distance between the eigenvalues of `rotorad linearize` and the A_0 eigenvalues of
`rotorad periodic`, which are the same matrix):

{summary_table(data)}

Every body root:

{modes_table(data)}

What the runs show:
- The periodic part of the model grows with speed: the largest first- and second-harmonic entry is
  {hover['harmonic_ratio']:.3f} of the largest A_0 entry in hover (cyclic pitch and the tilted shaft make it periodic
  even there) and {last['harmonic_ratio']:.3f} at {last['speed']} kt.
- With it the Floquet exponents move away from the averaged eigenvalues: the largest relative
  difference over the body modes is {100 * worst[hover['speed']]:.2f} % in hover and {100 * worst[last['speed']]:.1f} % at {last['speed']} kt. It
  first exceeds 1 % at {f'{first_1pct} kt' if first_1pct is not None else 'none of the speeds'}, and the largest absolute difference first exceeds 0.01 1/s at
  {f'{first_abs} kt' if first_abs is not None else 'none of the speeds'}. Below the first of these speeds the averaged model's body roots agree with the
  periodic ones to better than 1 %; from there on periodicity starts to matter, first for the
  near-neutral roots (|lambda| < 0.05 1/s), which change most in relative terms: {neutral_text or 'none'}.
  Roots whose stability changes between the two methods: {flip_text}.
- {rotor_text}

Mode matching and its ambiguities: the pairing is by distance in the complex plane, not by mode
shape. The notes column flags {ambiguous} body root(s) whose exponent is more than {AMBIGUOUS:g} of the way to the
next nearest A_0 eigenvalue ("ambiguous (ratio)"), and {relabel} whose Floquet eigenvector (at psi = 0) has a
different dominant state than the A_0 eigenvector ("Floquet label"): at the higher speeds the body
modes mix with the regressing flap and lag modes, and a dominant-state label then names only the
largest component. The body/rotor split itself depends on that label, so a root can enter or leave
the body list between speeds. The kind column (longitudinal or lateral-directional, oscillatory or
real) is from the label only.{name_text}
"""


def main():
    figure_common.standalone(compute, plot, markdown)


if __name__ == "__main__":
    main()
