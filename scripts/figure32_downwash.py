#!/usr/bin/python3
"""The seed's figure 32: the flat-wake downwash 0.1 R below the disk, from the flat-wake model.

Usage: figure32_downwash.py DATA.csv [OUT_DIR]
DATA.csv is the output of build/flat_wake_profile (benchmarks/flat_wake_profile.cpp: r_over_R and
the downwash per unit C_T at psi = 0, 90, 180, 270 deg, 0.1 R below the disk; '#' lines are
comments and carry mu and C_T). Writes OUT_DIR/figure32_downwash.png (default docs/figures) and
prints the markdown section. As a module: compute(profile_exe, fig_dir) runs the profile program
and writes the CSV beside the figure; plot(), markdown() (used by scripts/validation_report.py).
Needs Debian's python3-matplotlib (run with /usr/bin/python3).
"""
import csv
import io
import math
import os
import re
import sys

from figure_common import plt, run, savefig, table, image

PNG = "figure32_downwash.png"
CSV = "figure32_downwash.csv"
COLS = [("psi000", "psi = 0 (aft)"), ("psi090", "90 (advancing)"), ("psi180", "180 (front)"),
        ("psi270", "270 (retreating)")]


def parse(text):
    comments, rows = [], []
    for line in io.StringIO(text):
        if line.startswith("#"):
            comments.append(line[1:].strip())
        elif line.strip():
            rows.append(line)
    tab = list(csv.DictReader(rows))
    cols = {k: [float(r[k]) for r in tab] for k in tab[0]}
    c = " ".join(comments)
    mu = re.search(r"mu = ([0-9.]+)", c)
    ct = re.search(r"C_T = ([0-9.]+)", c)
    return {"cols": cols, "mu": float(mu.group(1)) if mu else None, "ct": float(ct.group(1)) if ct else None}


def compute(profile_exe, fig_dir, jobs=2):
    text = run([profile_exe]).stdout
    os.makedirs(fig_dir, exist_ok=True)
    with open(os.path.join(fig_dir, CSV), "w") as f:
        f.write(text)
    return parse(text)


def plot(data, fig_dir):
    cols, mu, ct = data["cols"], data["mu"], data["ct"]
    r = cols["r_over_R"]
    neg = [-x for x in r]
    fig, axes = plt.subplots(2, 1, figsize=(7.5, 7.5), sharex=True)
    lines = [("fore-aft line: psi = 180 deg (front) at r<0 | psi = 0 deg (rear) at r>0",
              "psi180", "psi000", "front 180 deg", "rear 0 deg"),
             ("lateral line: psi = 90 deg (advancing) at r<0 | psi = 270 deg (retreating) at r>0",
              "psi090", "psi270", "advancing 90 deg", "retreating 270 deg")]
    for ax, (title, left, right, lname, rname) in zip(axes, lines):
        ax.plot(neg, cols[left], "C0-", label=lname)
        ax.plot(r, cols[right], "C3-", label=rname)
        ax.axhline(0.0, color="k", lw=0.5)
        if mu:
            ax.axhline(0.5 / mu, color="gray", ls="--", lw=0.8, label="momentum C_T/(2 mu)")
        for x in (-1.0, 1.0):
            ax.axvline(x, color="gray", ls=":", lw=0.8)
        ax.set_title(title, fontsize=9)
        ax.set_ylabel("downwash / (Omega R C_T), + down")
        ax.invert_yaxis()  # downwash drawn downward, as in the seed's figure
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="best")
        if ct:
            sec = ax.secondary_yaxis("right", functions=(lambda y: y * ct, lambda y: y / ct))
            sec.set_ylabel("v / (Omega R) at C_T = %g" % ct)
    axes[1].set_xlabel("signed r/R along the line (0.1 R below the disk)")
    fig.suptitle("Flat-wake downwash 0.1 R below the disk (seed figure 32)%s" % (f", mu = {mu:g}" if mu else ""),
                 fontsize=10)
    fig.tight_layout()
    return [savefig(fig, fig_dir, PNG, dpi=120)]


def profile_table(data):
    cols = data["cols"]
    rows = []
    for i, r in enumerate(cols["r_over_R"]):
        if abs(r * 10 - round(r * 10)) < 1e-9:  # every 0.1 R
            rows.append([f"{r:.1f}"] + [f"{cols[k][i]:.2f}" for k, _ in COLS])
    return table(["r/R"] + [h for _, h in COLS], rows, ["---:"] * (len(COLS) + 1))


def markdown(data, fig_rel="figures"):
    cols, mu, ct = data["cols"], data["mu"], data["ct"]
    r = cols["r_over_R"]

    def peak(k):
        i = max(range(len(r)), key=lambda j: cols[k][j])
        return cols[k][i], r[i]

    adv, ret = peak("psi090"), peak("psi270")
    stronger = "advancing" if adv[0] > ret[0] else "retreating"
    inside = [i for i, x in enumerate(r) if x > 1.0]
    upwash = [k for k in ("psi090", "psi270") if inside and min(cols[k][i] for i in inside) < 0]
    up_text = ("both tips show upwash outside the disk" if len(upwash) == 2 else
               "upwash outside the disk only on the " + ("advancing" if upwash == ["psi090"] else "retreating")
               + " side" if upwash else "neither tip shows upwash outside the disk")
    limit = 1.63 * math.sqrt(ct)
    return f"""## Figure 32: flat-wake downwash 0.1 R below the disk

Downwash per unit C_T, `v_z / (Omega R C_T)`, positive down, along radial lines at four
azimuths 0.1 R below a rotor in edgewise flow with the seed's circulation
`Gamma = 20 pi C_T r^2 (1 - r)`, C_T = {ct:g}. The advance ratio of the seed's experiment
(its ref. 5, p. 77) is not legible in the OCR; mu = {mu:g} is used, {'just inside' if mu > limit else 'OUTSIDE'} the flat-wake
limit 1.63 sqrt(C_T) = {limit:.3f}. For reference, uniform-inflow momentum theory gives
C_T / (2 mu) = {0.5 / mu:.2f} per unit C_T. Made by `build/flat_wake_profile`
(`benchmarks/flat_wake_profile.cpp`; data in `figures/{CSV}`) and the module
`scripts/figure32_downwash.py`.

{image(fig_rel, PNG, "figure 32 reproduction")}

{profile_table(data)}

What agrees with the seed's description: the downwash is asymmetric between the advancing
(90 deg) and retreating (270 deg) sides, which the seed names as the feature its flat-wake
model captures; here the {stronger} side is the stronger (peak {adv[0]:.1f} per C_T near r = {adv[1]:.2f}
on the advancing side, against {ret[0]:.1f} near r = {ret[1]:.2f} on the retreating side), and {up_text}.
The seed's experimental curves cannot be read from the OCR, so no quantitative comparison is possible;
the plot is the model's own result. The model itself is checked in `tests/test_flat_wake.cpp`
(momentum limits for a uniform disk, the factor 2 far downstream, symmetries, a brute-force
sum of cycloidal filaments) and `tests/test_downwash_tables.cpp`.
"""


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        data = parse(f.read())
    out_dir = sys.argv[2] if len(sys.argv) == 3 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..",
                                                                  "docs", "figures")
    plot(data, out_dir)
    print(markdown(data))


if __name__ == "__main__":
    main()
