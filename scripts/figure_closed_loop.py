#!/usr/bin/python3
"""Beyond the seed: closed-loop simulation and linearization in the seed's block structure P, A, G,
S, C (figures 22-24): a pitch-rate damper around the UH-60A at 100 kt.

Usage: figure_closed_loop.py [ROTORAD] [OUT_DIR]
Runs `rotorad simulate uh60a --speed 100 --input longitudinal:step:1in@0.5 --tf 6 --points 301
--linear --set BLOCKS` with and without `--open-loop`, and `rotorad linearize uh60a --speed 100
--json` with `--set BLOCKS --closed-loop` and without blocks; writes
OUT_DIR/closed_loop_pitch_damper.png (default docs/figures) and prints the markdown section. As a
module: compute(), plot(), markdown() (used by scripts/validation_report.py). Needs Debian's
python3-matplotlib and numpy (run with /usr/bin/python3).
"""
import csv
import json
import os
import sys
import tempfile

import numpy as np

import figure_common
from figure_common import plt, run, run_json, pmap, savefig, table, image, root_text

SPEED = 100
T_STEP = 0.5
TF = 6.0
POINTS = 301
INPUT = f"longitudinal:step:1in@{T_STEP}"
GYRO_POLE = 50.0   # 1/s: a 20-ms first-order rate gyro
GAIN = -0.2        # rad of pitch_1s per rad/s of measured q
BLOCKS = (f'blocks=[{{role="S", name="pitch-rate gyro", inputs=["q"], A=[[{-GYRO_POLE!r}]], B=[[{GYRO_POLE!r}]], '
          f'C=[[1.0]]}}, {{role="C", name="pitch damper", outputs=["pitch_1s"], D=[[{GAIN!r}]]}}]')
PNG = "closed_loop_pitch_damper.png"
DEG = 57.29577951308232
LOW = 7.0          # 1/s: roots below this |lambda| are tabulated
HEADING = 1e-4     # |lambda| below this: the neutral heading root, left out
SEPARATION = 0.1   # nonlinear and linear "separate" when they differ by this fraction of the peak response
EARLY = 1.5        # s after the step: the window of the early gap


def simulate(rotorad, open_loop):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "s.csv")
        args = [rotorad, "simulate", "uh60a", "--speed", str(SPEED), "--input", INPUT, "--tf", f"{TF:g}",
                "--points", str(POINTS), "--linear", "--set", BLOCKS, "--out", out]
        if open_loop:
            args.append("--open-loop")
        run(args)
        with open(out, newline="") as f:
            rows = list(csv.DictReader(f))
        with open(os.path.splitext(out)[0] + ".json") as f:
            meta = json.load(f)
    cols = {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}
    return {"cols": cols, "meta": meta}


def linearize(rotorad, closed):
    args = [rotorad, "linearize", "uh60a", "--speed", str(SPEED), "--json"]
    if closed:
        args += ["--set", BLOCKS, "--closed-loop"]
    return run_json(args)


def expm(m):
    """Matrix exponential by scaling and squaring of a Taylor series (numpy only)."""
    norm = np.linalg.norm(m, 1)
    s = max(0, int(np.ceil(np.log2(norm / 0.5)))) if norm > 0.5 else 0
    x = m / 2.0 ** s
    e, term = np.eye(len(m)), np.eye(len(m))
    for k in range(1, 20):
        term = term @ x / k
        e = e + term
    for _ in range(s):
        e = e @ e
    return e


def linear_step(lin, t, du):
    """Exact (zero-order-hold) response of the linearize JSON model to the input du from T_STEP on,
    sampled at t (equally spaced, T_STEP on the grid). Returns states and outputs (deviations)."""
    a, b = np.array(lin["A"]), np.array(lin["B"])
    c, d = np.array(lin["C"]), np.array(lin["D"])
    n, m = b.shape
    dt = t[1] - t[0]
    aug = np.zeros((n + m, n + m))
    aug[:n, :n], aug[:n, n:] = a * dt, b * dt
    e = expm(aug)
    ad, bd = e[:n, :n], e[:n, n:]
    x, xs, us = np.zeros(n), [], []
    for tk in t:
        xs.append(x)
        us.append(du if tk > T_STEP + 1e-9 else np.zeros(m))  # the sample at T_STEP: before the step
        x = ad @ x + bd @ (du if tk > T_STEP - 1e-9 else np.zeros(m))
    xs, us = np.array(xs), np.array(us)
    return {"states": {s["name"]: xs[:, i] for i, s in enumerate(lin["states"])},
            "outputs": {o["name"]: v for o, v in zip(lin["outputs"], (xs @ c.T + us @ d.T).T)}}


def roots(lin):
    return [(complex(e["re"], e["im"]), e["label"]) for e in lin["eigenvalues"]]


def pair_roots(ol, cl):
    """One-to-one pairing of open- and closed-loop roots, nearest first; returns (pairs, unpaired
    closed-loop roots) with pairs as (open, closed)."""
    d = np.abs(np.array([z for z, _ in ol])[:, None] - np.array([z for z, _ in cl])[None, :])
    used_o, used_c, pairs = set(), set(), []
    for flat in np.argsort(d, axis=None, kind="stable"):
        i, j = divmod(int(flat), len(cl))
        if i in used_o or j in used_c:
            continue
        used_o.add(i)
        used_c.add(j)
        pairs.append((ol[i], cl[j]))
    return pairs, [cl[j] for j in range(len(cl)) if j not in used_c]


def gap(cols, lin_q):
    """Nonlinear against linear q: (peak |q - q0|, max |q - lin_q| overall, within EARLY s of the step,
    first time after the step at which they differ by SEPARATION of the peak or None); rad/s, s."""
    t, q = cols["t"], cols["q"]
    peak = float(np.max(np.abs(q - q[0])))
    g = np.abs(q - lin_q)
    early = t <= T_STEP + EARLY + 1e-9
    sep = [tk for tk, gk in zip(t, g) if tk > T_STEP and gk > SEPARATION * peak]
    return {"peak": peak, "max": float(np.max(g)), "t_max": float(t[np.argmax(g)]), "early": float(np.max(g[early])),
            "sep": (sep[0] - T_STEP) if sep else None}


def compute(rotorad, jobs=2):
    jobs_list = [("sim", True), ("sim", False), ("lin", True), ("lin", False)]  # (kind, closed loop)
    res = pmap(lambda a: simulate(rotorad, open_loop=not a[1]) if a[0] == "sim" else linearize(rotorad, a[1]),
               jobs_list, jobs)
    sim_cl, sim_ol, lin_cl, lin_ol = res
    out = {"sim": {"closed": sim_cl, "open": sim_ol}, "lin": {"closed": lin_cl, "open": lin_ol}}
    t = sim_cl["cols"]["t"]
    resp = {}
    for loop in ("closed", "open"):
        lin, cols = out["lin"][loop], out["sim"][loop]["cols"]
        prefix = "command_{}_deg" if loop == "closed" else "d_{}_deg"
        du = np.array([cols[prefix.format(i["name"])][-1] for i in lin["inputs"]]) / DEG
        r = linear_step(lin, t, du)
        lq = cols["linear_q"]
        resp[loop] = {"linear": r, "du": du,
                      "gap": gap(cols, lq), "gap_exact": gap(cols, cols["q"][0] + r["outputs"]["q"]),
                      "lin_vs_lin": float(np.max(np.abs(lq - cols["q"][0] - r["outputs"]["q"])))}
    out["resp"] = resp
    pairs, extra = pair_roots(roots(lin_ol), roots(lin_cl))
    out["pairs"] = sorted(pairs, key=lambda p: (abs(p[0][0]), -p[0][0].imag))
    out["extra"] = extra
    return out


def plot(data, fig_dir):
    t = data["sim"]["closed"]["cols"]["t"]
    fig, axes = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
    styles = {"open": "C0", "closed": "C3"}
    for loop in ("open", "closed"):
        cols, r = data["sim"][loop]["cols"], data["resp"][loop]["linear"]
        c, name = styles[loop], f"{loop} loop"
        axes[0].plot(t, DEG * cols["q"], color=c, label=f"{name}, nonlinear")
        axes[0].plot(t, DEG * (cols["q"][0] + r["outputs"]["q"]), "--", color=c, label=f"{name}, linear")
        axes[1].plot(t, DEG * cols["theta_y"], color=c)
        axes[1].plot(t, DEG * (cols["theta_y"][0] + r["states"]["theta_y"]), "--", color=c)
        axes[2].plot(t, cols["d_pitch_1s_deg"], color=c)
        g = r["outputs"].get("pitch_1s")
        if g is None:  # open loop: G's control is the command
            g = np.where(t > T_STEP + 1e-9, data["resp"][loop]["du"][1], 0.0)
        axes[2].plot(t, DEG * g, "--", color=c)
    axes[2].plot(t, data["sim"]["closed"]["cols"]["command_pitch_1s_deg"], ":", color="k", label="pilot command")
    axes[0].set_ylabel("q (deg/s)")
    axes[1].set_ylabel("theta_y, pitch attitude (deg)")
    axes[2].set_ylabel("pitch_1s at G, change (deg)")
    axes[2].set_xlabel("time (s)")
    for ax in axes:
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=8)
    axes[2].legend(fontsize=8)
    fig.suptitle(f"UH-60A, {SPEED} kt, 1-in longitudinal step at t = {T_STEP:g} s: pitch-rate damper\n"
                 f"(S: rate gyro {GYRO_POLE:g}/(s + {GYRO_POLE:g}) on q; C: pitch_1s = {GAIN:g} q_measured)")
    fig.tight_layout()
    return savefig(fig, fig_dir, PNG, dpi=90)


def freq_damp(z):
    w = abs(z)
    return w, (-z.real / w if w > 0 else 1.0)


def root_cells(root):
    z, label = root
    w, zeta = freq_damp(z)
    return [label, root_text(z), f"{w:.4f}", f"{zeta:.3f}"]


def markdown(data, fig_rel="figures"):
    low = [p for p in data["pairs"] if HEADING < abs(p[0][0]) < LOW and p[0][0].imag >= 0]
    rows = [root_cells(o) + root_cells(c) + [f"{abs(c[0] - o[0]):.4f}"] for o, c in low]
    extra = [c for c in data["extra"] if c[0].imag >= 0]
    for c in extra:
        rows.append(["-", "-", "-", "-"] + root_cells(c) + ["-"])
    roots_table = table(["open: label", "open: root (1/s)", "omega (rad/s)", "zeta",
                         "closed: label", "closed: root (1/s)", "omega (rad/s)", "zeta", "shift (1/s)"], rows)

    osc = [p for p in low if p[0][0].imag > 1e-6]
    phug_o, phug_c = min(osc, key=lambda p: abs(p[0][0]))
    (w_po, z_po), (w_pc, z_pc) = freq_damp(phug_o[0]), freq_damp(phug_c[0])
    moved = max((p for p in low if p[0] is not phug_o), key=lambda p: abs(p[1][0] - p[0][0]))
    (w_mo, z_mo), (w_mc, z_mc) = freq_damp(moved[0][0]), freq_damp(moved[1][0])
    theta_y_labels = [z for z, lab in roots(data["lin"]["open"]) if lab == "theta_y"]
    label_text = ("no root has the label theta_y at this speed" if not theta_y_labels else
                  f"{len(theta_y_labels)} root(s) have the label theta_y")
    max_re = {k: max(z.real for z, _ in roots(data["lin"][k])) for k in ("open", "closed")}
    unstable = [c for o, c in low if c[0].real > 0]
    unstable_open = [o for o, c in low if c[0].real > 0]
    stab_text = (f"The closed loop is not stable either: the largest real part is {max_re['open']:.4f} 1/s open loop "
                 f"and {max_re['closed']:.4f} 1/s closed loop" +
                 (f" (the real root {root_text(unstable[0][0])}, label {unstable[0][1]}, which the pitch damper "
                  f"moves by {abs(unstable[0][0] - unstable_open[0][0]):.4f} 1/s)." if unstable else "."))
    heading_text = (", the heading, as in the Floquet section: the label alone does not say \"longitudinal\""
                    if phug_o[1] == "theta_z" else "")
    gyro = min(extra, key=lambda c: abs(c[0].real + GYRO_POLE)) if extra else None
    gyro_text = (f"The gyro adds the real root {root_text(gyro[0])} (label {gyro[1]}): its pole at -{GYRO_POLE:g} 1/s, "
                 "moved by the loop." if gyro else "")

    gap_rows = []
    for loop in ("open", "closed"):
        g, ge = data["resp"][loop]["gap"], data["resp"][loop]["gap_exact"]
        sep = f"{g['sep']:.2f}" if g["sep"] is not None else f"> {TF - T_STEP:.1f}"
        gap_rows.append([f"{loop} loop", f"{DEG * g['peak']:.3f}", f"{DEG * g['early']:.3f}",
                         f"{100 * g['early'] / g['peak']:.1f}", f"{DEG * g['max']:.3f}", f"{100 * g['max'] / g['peak']:.1f}",
                         f"{g['t_max']:.2f}", f"{100 * ge['max'] / ge['peak']:.1f}", sep])
    gap_table = table(["run", "peak abs q change (deg/s)", f"max gap, first {EARLY:g} s (deg/s)", "(% of peak)",
                       "max gap, whole run (deg/s)", "(% of peak)", "at t (s)", "(% of peak, exact linear)",
                       f"{100 * SEPARATION:.0f} % separation after the step (s)"], gap_rows)
    gc, go = data["resp"]["closed"]["gap"], data["resp"]["open"]["gap"]
    sim_cl, sim_ol = data["sim"]["closed"]["cols"], data["sim"]["open"]["cols"]
    th = {k: DEG * (data["sim"][k]["cols"]["theta_y"][-1] - data["sim"][k]["cols"]["theta_y"][0]) for k in ("open", "closed")}
    fb_end = sim_cl["d_pitch_1s_deg"][-1] - sim_cl["command_pitch_1s_deg"][-1]
    lin_vs_lin = max(data["resp"][k]["lin_vs_lin"] for k in ("open", "closed"))
    ic = data["sim"]["closed"]["meta"]["initial_conditions"]
    cl_lin = data["lin"]["closed"]
    n_ol, n_cl = len(data["lin"]["open"]["states"]), len(cl_lin["states"])
    sep_text = (f"they first differ by {100 * SEPARATION:.0f} % of the peak {gc['sep']:.2f} s after the step "
                f"(open loop: " + (f"{go['sep']:.2f} s" if go["sep"] is not None else "not within the run") + ")"
                if gc["sep"] is not None else
                f"they stay within {100 * SEPARATION:.0f} % of the peak over the whole run")
    return f"""## Beyond the seed: closed-loop simulation and linearization (the seed's figures 22-24)

The seed places the helicopter (block G) in a block diagram with precompensation P, actuators A,
sensors S and feedback C (figures 22-24, `docs/model.md` 3.24), and its concluding remarks ask
for a linearization of the whole block system. rotorad simulates the closed loop and linearizes it
exactly (`sim::closed_loop_model`). Module `scripts/figure_closed_loop.py`: a pitch-rate damper on
the UH-60A at {SPEED} kt, given on the command line of the built-in case,
```
--set '{BLOCKS}'
```
S is a 20-ms first-order rate gyro on the body pitch rate q (rad/s); C commands
pitch_1s = {GAIN:g} rad per rad/s of measured q (the sign of the feedback is C's: u_A = y_P + y_C);
P and A are the identity. The gain and the gyro lag are an example chosen for this page, not the
UH-60A's SAS. Runs: `rotorad simulate uh60a --speed {SPEED} --input {INPUT} --tf {TF:g} --points
{POINTS} --linear --set BLOCKS` (closed loop, nonlinear and the closed-loop linear model), the same
with `--open-loop`, and `rotorad linearize uh60a --speed {SPEED} --json --set BLOCKS --closed-loop`
({n_cl} states: G's {n_ol} and the gyro's) against `rotorad linearize uh60a --speed {SPEED} --json`
without blocks. The initial conditions of figure 23 are trivial here (q = 0 in trim, so the gyro
state is {ic['block_states'][0]:g} and the commands are the trim controls; the Newton solve takes
{ic['iterations']} iterations).

The linear curves of the plot are the exact (zero-order-hold) step responses of the `linearize`
models, which also give theta_y and the closed-loop pitch_1s at G; the `linear_q` column of
`simulate --linear`, integrated at the seed's TOLINT = 1e-3, differs from them by at most
{DEG * lin_vs_lin:.3f} deg/s (the integration error; the same model). The pitch_1s at G is the pilot's command plus
the feedback (the CSV's `d_pitch_1s_deg`; `command_pitch_1s_deg` is the command).

{image(fig_rel, PNG, "pitch-rate damper: open and closed loop")}

Roots below {LOW:g} 1/s (conjugate pairs by their upper root; the neutral heading root left out),
open loop against closed loop, paired one-to-one by distance, nearest first; labels are the
dominant states of `rotorad linearize --json`:

{roots_table}

Nonlinear against linear pitch rate q (the nonlinear q carries the 4/rev vibration; "exact
linear" is the zero-order-hold response, the other columns use the CSV's `linear_q`):

{gap_table}

What the runs show:
- The damper roughly {'doubles' if 1.6 < z_pc / z_po < 2.5 else 'changes'} the phugoid's damping ratio: the lowest-frequency
  oscillatory pair goes from {root_text(phug_o[0])} (zeta {z_po:.3f}, {w_po:.4f} rad/s) to
  {root_text(phug_c[0])} (zeta {z_pc:.3f}, {w_pc:.4f} rad/s), a factor {z_pc / z_po:.2f} in zeta. Its label is
  {phug_o[1]} open and {phug_c[1]} closed loop{heading_text}.
- The pair the damper moves most otherwise is {root_text(moved[0][0])} (label {moved[0][1]}, zeta {z_mo:.3f})
  -> {root_text(moved[1][0])} (label {moved[1][1]}, zeta {z_mc:.3f}), by {abs(moved[1][0] - moved[0][0]):.3f} 1/s: the pitch
  (short-period-like) mode. Its labels are {moved[0][1]} and then {moved[1][1]} (the pitch motion is coupled with
  the rotor's flapping and, closed loop, with the gyro); {label_text}, so the short period cannot be named from labels, only from what the pitch-rate
  feedback moves. {gyro_text}
- {stab_text}
- The response: the peak pitch-rate change falls from {DEG * go['peak']:.2f} to {DEG * gc['peak']:.2f} deg/s and the
  pitch attitude change at {TF:g} s from {th['open']:.1f} to {th['closed']:.1f} deg; the feedback takes
  {fb_end:+.3f} deg of the {sim_cl['command_pitch_1s_deg'][-1]:.3f} deg command back out of pitch_1s at the end of the run.
- The closed-loop linear model predicts the nonlinear closed loop at first: within {EARLY:g} s of the step
  the gap in q is {DEG * gc['early']:.3f} deg/s, {100 * gc['early'] / gc['peak']:.1f} % of the peak response, and
  {sep_text}. Over the whole run the largest gap is {DEG * gc['max']:.3f} deg/s
  ({100 * gc['max'] / gc['peak']:.1f} % of the peak, at {gc['t_max']:.2f} s), against {DEG * go['max']:.3f} deg/s
  ({100 * go['max'] / go['peak']:.1f} %) open loop. A 1-inch step at {SPEED} kt is not a small input: the attitude
  changes by {abs(th['closed']):.0f} deg or more, and the models part as the motion grows, less in the closed loop
  because the damper keeps it smaller.
"""


def main():
    figure_common.standalone(compute, plot, markdown)


if __name__ == "__main__":
    main()
