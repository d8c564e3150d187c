#!/usr/bin/python3
"""Beyond the seed: accuracy of the finite-difference linear model against the exact (AD) one,
against the difference step: the V-shaped truncation / round-off curve.

Usage: figure_ad_vs_fd.py [ROTORAD] [OUT_DIR]
Runs `rotorad linearize uh60a --speed 100 --json` with `--derivatives ad` and with
`--derivatives fd --set linearization.perturbation=H` for H = 1e-1 ... 1e-10 (central differences,
step H (1 + |x_j|) per column), writes OUT_DIR/ad_vs_fd.png (default docs/figures) and prints the
markdown section. As a module: compute(), plot(), markdown() (used by scripts/validation_report.py).
Needs Debian's python3-matplotlib and numpy (run with /usr/bin/python3).
"""
import math
import os
import re
import sys

import numpy as np

import figure_common
from figure_common import plt, run_json, pmap, savefig, table, image

SPEED = 100
STEPS = tuple(10.0 ** -k for k in range(1, 11))
PNG = "ad_vs_fd.png"
EIG_FLOOR = 1e-2  # 1/s: eigenvalue differences relative to max(|lambda|, this)
EPS = np.finfo(float).eps
RESULTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "benchmarks", "LINEAR_RESULTS.md")


def linearize(rotorad, step):
    args = [rotorad, "linearize", "uh60a", "--speed", str(SPEED), "--json"]
    if step is None:
        args += ["--derivatives", "ad"]
    else:
        args += ["--derivatives", "fd", "--set", f"linearization.perturbation={step!r}"]
    j = run_json(args)
    return {"A": np.array(j["A"]), "B": np.array(j["B"]),
            "eig": np.array([complex(e["re"], e["im"]) for e in j["eigenvalues"]]),
            "wall_seconds": j.get("wall_seconds"), "derivatives": j["derivatives"],
            "trim_residual": j["trim"]["residual_norm"]}


def column_relative(m0, m1):
    """max over entries of |m1 - m0| divided by the largest |entry| of m0's column (a column is one
    perturbed variable, whose units it carries)."""
    n = np.max(np.abs(m0), axis=0)
    n[n == 0] = 1.0
    return float(np.max(np.abs(m1 - m0) / n))


def eig_relative(l0, l1):
    """Pairs the eigenvalues one-to-one, nearest first, and returns the largest |dl| / max(|l|, floor)."""
    d = np.abs(l0[:, None] - l1[None, :])
    used0, used1, worst = set(), set(), 0.0
    for flat in np.argsort(d, axis=None):
        i, j = divmod(int(flat), len(l1))
        if i in used0 or j in used1:
            continue
        used0.add(i)
        used1.add(j)
        worst = max(worst, d[i, j] / max(abs(l0[i]), EIG_FLOOR))
    return float(worst)


def compute(rotorad, steps=STEPS, jobs=2):
    runs = pmap(lambda h: linearize(rotorad, h), [None] + list(steps), jobs)
    ad, fds = runs[0], runs[1:]
    rows = []
    for h, fd in zip(steps, fds):
        rows.append({"h": h, "A": column_relative(ad["A"], fd["A"]), "B": column_relative(ad["B"], fd["B"]),
                     "eig": eig_relative(ad["eig"], fd["eig"]), "wall_seconds": fd["wall_seconds"]})
    return {"rows": rows, "ad_wall_seconds": ad["wall_seconds"], "n": ad["A"].shape[0], "m": ad["B"].shape[1]}


def plot(data, fig_dir):
    rows = data["rows"]
    h = np.array([r["h"] for r in rows])
    fig, ax = plt.subplots(figsize=(7, 5))
    ax.loglog(h, [r["A"] for r in rows], "o-", label="A, column-relative")
    ax.loglog(h, [r["B"] for r in rows], "s-", label="B, column-relative")
    ax.loglog(h, [r["eig"] for r in rows], "^-", label=f"eigenvalues, |dl| / max(|l|, {EIG_FLOOR:g})")
    best = min(rows, key=lambda r: r["A"])
    ax.loglog(h, best["A"] * (h / best["h"]) ** 2, ":", color="0.5", label="slope h^2 (truncation)")
    ax.loglog(h, best["A"] * best["h"] / h, "--", color="0.5", label="slope 1/h (round-off)")
    ax.axvline(EPS ** (1 / 3), color="k", lw=0.6, ls="-.", label="eps^(1/3)")
    ax.set_ylim(1e-11, 1e2)
    ax.set_xlabel("relative difference step h (linearization.perturbation)")
    ax.set_ylabel("max relative difference from the AD model")
    ax.set_title(f"UH-60A, {SPEED} kt: central differences against exact AD Jacobians")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    return [savefig(fig, fig_dir, PNG)]


def benchmark_rows():
    """The A_0 timing row and the header line of benchmarks/LINEAR_RESULTS.md, if present."""
    try:
        with open(RESULTS) as f:
            text = f.read()
    except OSError:
        return None, None
    head = re.search(r"^Measured by .*? on (.*?);", text, re.M)
    row = re.search(r"^\| averaged over (\d+) azimuths \(A0\) \| ([0-9.]+) \| ([0-9.]+) \| ([0-9.]+)x \|", text, re.M)
    return (head.group(1) if head else None), row


def markdown(data, fig_rel="figures"):
    rows = data["rows"]
    cells = [[f"{r['h']:.0e}", f"{r['A']:.2e}", f"{r['B']:.2e}", f"{r['eig']:.2e}"] for r in rows]
    best = min(rows, key=lambda r: r["A"])
    best_eig = min(rows, key=lambda r: r["eig"])
    by_h = {round(math.log10(r["h"])): r for r in rows}
    kb = round(math.log10(best["h"]))
    off = [(k, by_h[k]["A"] / best["A"]) for k in (kb - 2, kb + 2) if k in by_h]
    off_text = ("; two decades off the optimum the error is " +
                " and ".join(f"{f:.0e} times larger (h = 1e{k})" for k, f in off)) if off else ""
    jump = [(k, by_h[k + 1]["A"] / by_h[k]["A"]) for k in sorted(by_h) if k + 1 in by_h and k >= kb]
    k_j, f_j = max(jump, key=lambda x: x[1]) if jump else (None, None)
    jump_text = (f" Between h = 1e{k_j} and 1e{k_j + 1} the A error grows by a factor {f_j:.0f}, much faster than the "
                 "h^2 of a smooth function (100 per decade): a likely reason is the jumps of A where blade sections "
                 "enter or leave reverse flow (docs/periodic.md), which a wide difference stencil straddles."
                 if f_j and f_j > 300 else "")
    default = next((r for r in rows if abs(r["h"] - 1e-5) < 1e-20), None)
    head, bench = benchmark_rows()
    if bench:
        timing = (f"Wall time (from `benchmarks/LINEAR_RESULTS.md`, measured by `scripts/run_benchmarks.sh` on {head}; the "
                  f"same model averaged over {bench.group(1)} azimuths; not re-measured here so that the page stays the "
                  f"same between runs): AD {bench.group(2)} ms, central differences {bench.group(3)} ms, {bench.group(4)}x. "
                  "The step size does not change the cost of central differences (two residuals per column).")
    else:
        timing = "benchmarks/LINEAR_RESULTS.md is missing, so no wall times are quoted."
    default_text = (f" The case's default step 1e-5 gives {default['A']:.1e} for A and {default['eig']:.1e} for the "
                    "eigenvalues." if default else "")
    return f"""## Beyond the seed: exact (AD) against finite-difference linear models

The seed builds its linear model with central differences (perturbations of 1e-5 to 1e-6, Table 9
and 10). rotorad's default is the exact Jacobian by forward-mode AD. Module
`scripts/figure_ad_vs_fd.py`: `rotorad linearize uh60a --speed {SPEED} --json --derivatives ad`, and
`--derivatives fd --set linearization.perturbation=h` for h = {rows[0]['h']:.0e} to {rows[-1]['h']:.0e} (central differences with the
step h (1 + |x_j|) for column j; the same trim, the same averaging over 20 azimuths; {data['n']} states,
{data['m']} inputs). The difference of an FD matrix from the AD one is measured column by column,
relative to the largest entry of the AD column (a column belongs to one perturbed variable and
carries its units), and the largest over all columns is shown; eigenvalues are paired one-to-one,
nearest first, and measured relative to max(|lambda|, {EIG_FLOOR:g} 1/s).

{image(fig_rel, PNG, "AD against finite differences")}

{table(["step h", "A: max column-relative diff.", "B: max column-relative diff.", "eigenvalues: max relative diff."], cells)}

What it shows: the classic V. For large steps the truncation error of central differences falls
like h^2; for small steps round-off grows like eps/h. The best step for A is h = {best['h']:.0e}
({best['A']:.1e}; eps^(1/3) = {EPS ** (1 / 3):.0e} is the textbook optimum), for the eigenvalues
h = {best_eig['h']:.0e} ({best_eig['eig']:.1e}).{default_text} Even at its best the FD model is not exact{off_text};
the AD model has no step to choose.{jump_text}

{timing}
"""


def main():
    data = figure_common.standalone(compute, plot, markdown)
    print(f"(this run: AD {data['ad_wall_seconds']} s, FD {[r['wall_seconds'] for r in data['rows']]} s)",
          file=sys.stderr)


if __name__ == "__main__":
    main()
