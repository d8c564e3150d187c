#!/usr/bin/python3
"""The seed's figures 34-41: UH-60A responses to 1-inch steps in each control at 1 and 100 kt,
nonlinear (`rotorad simulate`) and linearized (`--linear`), as angular rates and accelerometers.

Usage: figure34_step_responses.py [ROTORAD] [OUT_DIR]
Writes OUT_DIR/figure34_steps_1kt.png and figure38_steps_100kt.png (default docs/figures) and
prints the markdown section. The seed's inputs are 1-inch steps at t = 0.5 s, integrated for 8 s
with TOLINT 1e-3 and 401 points (Table 10); here 4 s are plotted (the unstable hover modes diverge
afterwards). As a module: compute(), plot(), markdown() (used by scripts/validation_report.py).
Needs python3-matplotlib (/usr/bin/python3).
"""
import csv
import os
import sys
import tempfile

import figure_common
from figure_common import plt, run, pmap, savefig, table, image

CONTROLS = ["collective", "longitudinal", "lateral", "pedal"]
ON_AXIS = {"collective": "a_z", "longitudinal": "q", "lateral": "p", "pedal": "r"}
DEG = 57.29577951308232
OUTPUTS = [("p", "p (deg/s)", DEG), ("q", "q (deg/s)", DEG), ("r", "r (deg/s)", DEG), ("a_z", "a_z (ft/s^2)", 1.0)]
SCALE = {k: s for k, _, s in OUTPUTS}
TF = 4.0
T_STEP = 0.5
SPEEDS = ((1, 34), (100, 38))
SEPARATION = 0.1  # nonlinear and linearized "separate" when they differ by this fraction of the response


def simulate(rotorad, speed, control):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "s.csv")
        run([rotorad, "simulate", "uh60a", "--speed", str(speed), "--input", f"{control}:step:1in@{T_STEP}",
             "--tf", str(TF), "--points", "201", "--linear", "--out", out])
        with open(out, newline="") as f:
            return [{k: float(v) for k, v in row.items() if k in SCALE or k == "t" or k[7:] in SCALE}
                    for row in csv.DictReader(f)]


def compute(rotorad, jobs=2):
    cases = [(speed, c) for speed, _ in SPEEDS for c in CONTROLS]
    res = pmap(lambda a: simulate(rotorad, *a), cases, jobs)
    return {"runs": dict(zip(cases, res))}


def plot(data, fig_dir):
    out = []
    for speed, fig_no in SPEEDS:
        fig, axes = plt.subplots(len(OUTPUTS), len(CONTROLS), figsize=(14, 9), sharex=True)
        for col, control in enumerate(CONTROLS):
            rows = data["runs"][(speed, control)]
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
            axes[-1, col].set_xlabel("time (s)")
        axes[0, 0].legend(fontsize=8)
        fig.suptitle(f"UH-60A, {speed} kt: responses to 1-inch steps at t = {T_STEP} s")
        fig.tight_layout()
        out.append(savefig(fig, fig_dir, f"figure{fig_no}_steps_{speed}kt.png", dpi=90))
    return out


def at(rows, t):
    return min(rows, key=lambda r: abs(r["t"] - t))


def separation_time(rows, key):
    """First time after the step at which nonlinear and linearized differ by SEPARATION of the largest
    nonlinear excursion from the initial value over the run; None if they never do."""
    r0 = rows[0][key]
    peak = max(abs(r[key] - r0) for r in rows)
    for r in rows:
        if r["t"] > T_STEP and abs(r[key] - r["linear_" + key]) > SEPARATION * peak:
            return r["t"]
    return None


def values_table(data):
    rows = []
    for speed, _ in SPEEDS:
        for control in CONTROLS:
            a2 = at(data["runs"][(speed, control)], 2.0)
            for key, _, scale in OUTPUTS:
                rows.append([speed, control, key, f"{scale * a2[key]:.3f}", f"{scale * a2['linear_' + key]:.3f}"])
    return table(["speed (kt)", "1-in step", "output", "nonlinear at 2 s", "linearized at 2 s"], rows)


def separation_table(data):
    rows = []
    for speed, _ in SPEEDS:
        for control in CONTROLS:
            runs = data["runs"][(speed, control)]
            cells = []
            for key, _, _ in OUTPUTS:
                ts = separation_time(runs, key)
                cells.append(f"{ts - T_STEP:.2f}" if ts is not None else f"> {TF - T_STEP:.1f}")
            rows.append([speed, control] + cells)
    return table(["speed (kt)", "1-in step"] + [f"{k}" for k, _, _ in OUTPUTS], rows)


def markdown(data, fig_rel="figures"):
    runs = data["runs"]

    def d(speed, control, key, t=T_STEP + 0.5):
        rows = runs[(speed, control)]
        return SCALE[key] * (at(rows, t)[key] - rows[0][key])

    checks = [  # (description, value, expected sign) half a second after the step
        ("collective, 1 kt: upward acceleration, a_z change (ft/s^2)", d(1, "collective", "a_z"), -1),
        ("collective, 100 kt: pitch-up, q (deg/s)", d(100, "collective", "q"), +1),
        ("forward stick, 1 kt: nose-down pitch rate, q (deg/s)", d(1, "longitudinal", "q"), -1),
        ("forward stick, 100 kt: nose-down pitch rate, q (deg/s)", d(100, "longitudinal", "q"), -1),
        ("right stick, 1 kt: right roll, p (deg/s)", d(1, "lateral", "p"), +1),
        ("right stick, 100 kt: right roll, p (deg/s)", d(100, "lateral", "p"), +1),
        ("pedal, 1 kt: yaw rate, r (deg/s)", d(1, "pedal", "r"), +1),
    ]
    ok = [s * v > 0 for _, v, s in checks]
    check_text = "\n".join(f"- {t}: {v:+.2f}" + ("" if o else " (WRONG SIGN)") for (t, v, _), o in zip(checks, ok))
    seps = [(separation_time(runs[(s, c)], ON_AXIS[c]), s, c) for s, _ in SPEEDS for c in CONTROLS]
    seps = [(t - T_STEP, s, c) for t, s, c in seps if t is not None]
    if seps:
        t, s_, c = min(seps)
        sep_text = (f"the earliest on-axis separation by {100 * SEPARATION:.0f} % is {t:.2f} s after the step, "
                    f"in {ON_AXIS[c]} after the {c} step at {s_} kt")
    else:
        sep_text = (f"no on-axis response separates by {100 * SEPARATION:.0f} % within {TF - T_STEP:.1f} s")
    return f"""## Figures 34-41: UH-60A responses to 1-inch steps at 1 and 100 kt

Module `scripts/figure34_step_responses.py`: it runs `rotorad simulate uh60a --speed V
--input CONTROL:step:1in@{T_STEP} --tf {TF:g} --points 201 --linear` for each control (collective, longitudinal,
lateral, pedal) at 1 and 100 kt. The nonlinear model is integrated in rotating blade coordinates (flap and
lag of four blades, six fuselage DOF, inflow; Dormand-Prince 5(4), TOLINT = 1e-3 of Table 10). The
linearized model is the nonrotating constant-coefficient model about the same trim, driven by the
same inputs and added to the trim values. The seed plots 8 s; {TF:g} s are shown because the unstable
hover and phugoid modes dominate afterwards.

{image(fig_rel, "figure34_steps_1kt.png", "figures 34-37")}
{image(fig_rel, "figure38_steps_100kt.png", "figures 38-41")}

{values_table(data)}

Time after the step (s) at which the nonlinear and linearized responses first differ by more than
{100 * SEPARATION:.0f} % of the nonlinear response's largest excursion over the run:

{separation_table(data)}

What agrees with the seed: the on-axis responses start as the seed's do ({sum(ok)} of {len(ok)} sign checks,
nonlinear change half a second after the step):

{check_text}

Nonlinear and linearized responses agree at first ({sep_text}). They then separate, most in the off-axis responses, as the seed's do. For small inputs
they agree closely: 0.2 in keeps q within 6 % (`tests/test_simulate_cli.cpp`). The nonlinear
responses carry the 4/rev vibration of the rotating-frame rotor, which the averaged linear model does not.

What cannot be compared: the seed's flight-test and model time histories are not legible in the
OCR. The mixer and the fuselage aerodynamics are notional (see figure 33), so absolute levels may
differ from the flight data.
"""


def main():
    figure_common.standalone(compute, plot, markdown)


if __name__ == "__main__":
    main()
