#!/usr/bin/python3
"""The seed's figures 42-45: the UH-60A 8-state quasi-static body model at 1 and 100 kt, its
eigenvalues beside the seed's GEN HEL and model values, the F and G matrices, and on-axis Bode
plots.

Usage: figure42_body_model.py [ROTORAD] [OUT_DIR]
Runs `rotorad linearize uh60a --speed V --reduce body8 --json --bode ...` (the built-in case is
the seed's GEN HEL comparison condition), writes OUT_DIR/figure43_bode_1kt.png and
figure45_bode_100kt.png (default docs/figures) and prints the markdown section. As a module:
compute(), plot(), markdown() (used by scripts/validation_report.py). Needs Debian's
python3-matplotlib (run with /usr/bin/python3).
"""
import math
import sys

import figure_common
from figure_common import plt, run_json, pmap, savefig, table, image, root_text as ctext

PAIRS = [("longitudinal", "q"), ("lateral", "p"), ("collective", "w"), ("pedal", "r")]
# ../shared/docs/seed-notes.md: figure 42 (1 kt) and 44 (100 kt), GEN HEL vs the seed's model
SEED = {
    1: [("-0.0086+-0.6314j", "-0.1332+-0.4982j"), ("+0.1289+-0.4617j", "+0.2140+-0.4201j"),
        ("-0.2022+-0.0384j", "-0.2178+-0.0266j"), ("-0.9497", "-1.4162"), ("", "-5.747")],
    100: [("-0.4906+-1.634j", "-0.5887+-1.952j"), ("0.1295+-0.2229j", "0.0415+-0.1862j"), ("0.1216", "0.0428"),
          ("-3.560", "-5.000"), ("-0.2215", "-0.2119"), ("-1.872", "-2.108")],
}


SPEEDS = (1, 100)
CLOSE = 0.15  # a root "agrees" when it is within this fraction of |seed's model root| and has its sign


def linearize(rotorad, speed):
    args = [rotorad, "linearize", "uh60a", "--speed", str(speed), "--reduce", "body8", "--json",
            "--bode-range", "0.1", "30", "--bode-points", "300"]
    for i, o in PAIRS:
        args += ["--bode", f"{i}:{o}"]
    return run_json(args)


def parse_root(text):
    """'-0.1332+-0.4982j' -> complex(-0.1332, 0.4982); '-1.4162' -> complex(-1.4162, 0)."""
    if "+-" in text:
        re, im = text.rstrip("j").split("+-")
        return complex(float(re), float(im))
    return complex(float(text), 0.0)


def root_text(e):
    return ctext(complex(e["re"], e["im"]))


def matched(j, speed):
    """Each seed row with the rotorad root nearest to the seed's model root (one-to-one), then the rest."""
    free = [e for e in j["eigenvalues"] if e["im"] >= -1e-12]
    rows = []
    for gh, sm in SEED[speed]:
        target = parse_root(sm)
        best = min(free, key=lambda e: abs(complex(e["re"], abs(e["im"])) - target))
        free.remove(best)
        rows.append((gh, sm, best))
    return rows, free


def compute(rotorad, jobs=2):
    return {"models": dict(zip(SPEEDS, pmap(lambda v: linearize(rotorad, v), SPEEDS, jobs)))}


def plot(data, fig_dir):
    out = []
    for speed in SPEEDS:
        j = data["models"][speed]
        fig, axes = plt.subplots(2, len(PAIRS), figsize=(13, 5.5), sharex=True)
        for col, fr in enumerate(j["frequency_response"]):
            axes[0, col].semilogx(fr["omega"], fr["magnitude_db"])
            axes[1, col].semilogx(fr["omega"], fr["phase_deg"])
            axes[0, col].set_title(f"{fr['output']} / {fr['input']}")
            axes[1, col].set_xlabel("frequency (rad/s)")
            for a in axes[:, col]:
                a.grid(True, which="both", alpha=0.3)
        axes[0, 0].set_ylabel("magnitude (dB; deg/s, ft/s per in)")
        axes[1, 0].set_ylabel("phase (deg)")
        fig.suptitle(f"UH-60A 8-state quasi-static model, {speed} kt, on-axis responses")
        fig.tight_layout()
        out.append(savefig(fig, fig_dir, f"figure{43 if speed == 1 else 45}_bode_{speed}kt.png"))
    return out


def matrix_table(name, m, rows, cols):
    return table([name] + cols, [[r] + [f"{v:.4g}" for v in row] for r, row in zip(rows, m)])


def speed_section(j, speed):
    rows, free = matched(j, speed)
    cells = [[gh, sm, root_text(e), e["label"], f"{e['damping']:.3f}"] for gh, sm, e in rows]
    cells += [["", "", root_text(e), e["label"], f"{e['damping']:.3f}"] for e in free]
    states = [s["name"] for s in j["states"]]
    inputs = [s["name"] for s in j["inputs"]]
    return f"""### {speed} kt

{table(["GEN HEL (seed)", "seed's model", "rotorad (nearest to the seed's model)", "dominant", "damping"], cells)}

F (x' = F x + G u; x = {', '.join(states)} in ft/s, deg, deg/s; u in inches):

{matrix_table("F", j["A"], states, states)}

{matrix_table("G", j["B"], states, inputs)}
"""


def comparisons(data):
    """(agrees, differs): one sentence per seed root, classified by distance and sign."""
    agree, differ = [], []
    for speed in SPEEDS:
        rows, _ = matched(data["models"][speed], speed)
        for gh, sm, e in rows:
            z = complex(e["re"], abs(e["im"]))
            t = parse_root(sm)
            rel = abs(z - t) / abs(t)
            same_sign = (z.real > 0) == (t.real > 0)
            g = parse_root(gh) if gh else None
            rel_g = abs(z - g) / abs(g) if g else None
            same_sign_g = g is not None and (z.real > 0) == (g.real > 0)
            kind = ""
            if (abs(t.imag) > 1e-12) != (abs(z.imag) > 1e-9):
                kind = (" (the seed's root is complex and rotorad's real)" if abs(t.imag) > 1e-12 else
                        " (the seed's root is real and rotorad's complex)")
            apart = f"{100 * rel:.0f} % from the seed's model" + ("" if same_sign else " with OPPOSITE stability")
            if g:
                apart += f", {100 * rel_g:.0f} % from GEN HEL" + ("" if same_sign_g else " with OPPOSITE stability")
            gh_text = f", GEN HEL {gh}" if gh else ""
            sentence = (f"{speed} kt, {e['label']}-dominated root: {ctext(z)} against the seed's model {sm}{gh_text} "
                        f"({apart}){kind}.")
            ok = (rel <= CLOSE and same_sign) or (g is not None and rel_g <= CLOSE and same_sign_g)
            (agree if ok else differ).append(sentence)
    return agree, differ


def kinematics(data):
    """F(u, theta) against -g cos(Theta) pi/180 and F(w, q) against U pi/180, from the models."""
    out = []
    for speed in SPEEDS:
        j = data["models"][speed]
        st = [s["name"] for s in j["states"]]
        F = j["A"]
        pitch = math.radians(j["trim"]["attitude"]["pitch_deg"]) if "attitude" in j.get("trim", {}) else 0.0
        g = 32.1
        ut = F[st.index("u")][st.index("theta")]
        ref = -g * math.cos(pitch) * math.pi / 180
        out.append(f"{speed} kt: F(u, theta) = {ut:.4f} against -g cos(Theta) pi/180 = {ref:.4f} "
                   f"({abs(ut / ref - 1) * 100:.2g} % apart)")
        if speed > 10:
            wq = F[st.index("w")][st.index("q")]
            u_ref = speed * 1.6878098571011957 * math.pi / 180
            out.append(f"{speed} kt: F(w, q) = {wq:.4f} against V pi/180 = {u_ref:.4f} ({abs(wq / u_ref - 1) * 100:.2g} % apart; "
                       "F(w, q) is U0 + Z_q, so the difference is the heave force due to pitch rate, Z_q, from the "
                       "quasi-static rotor and the tail, and V - U0; it is not purely kinematic)")
    return out


def markdown(data, fig_rel="figures"):
    agree, differ = comparisons(data)
    kin = kinematics(data)
    nl = "\n"
    return f"""## Figures 42-45: the 8-state quasi-static body model at 1 and 100 kt

Module `scripts/figure42_body_model.py`: it runs `rotorad linearize uh60a --speed V --reduce
body8` for V = 1 and 100 kt. The built-in case is the seed's GEN HEL comparison condition (Omega 27
rad/s, c.g. at ST 29.583 ft, WL 20.683 ft, M_F 492.13 slug, stabilator at 0 deg). The model is
linearized in nonrotating coordinates with the exact AD Jacobian, averaged over the fundamental
period with MPTLIN = 20 Gauss points (the seed's A_0, eq. 227). The rotor (flap and lag of four
blades) and the inflow are then made quasi-static (eq. 233-238), and the result is transformed to
x = (u, w, q, theta, v, p, phi, r) in ft/s, deg and deg/s with the heading removed (eq. 239-240).
The inputs are the stick and pedal positions in inches, through the notional mixer. The seed's
values come from `../shared/docs/seed-notes.md`. Each rotorad root is the one nearest to the
seed's model root (one-to-one, nearest first in the seed's order; near-equal distances can pair a
different root).

{speed_section(data["models"][1], 1)}
{speed_section(data["models"][100], 100)}
Bode plots of the on-axis responses (figures 43 and 45):

{image(fig_rel, "figure43_bode_1kt.png", "figure 43")}
{image(fig_rel, "figure45_bode_100kt.png", "figure 45")}

A root is counted as agreeing below when it lies within {100 * CLOSE:.0f} % (of the reference root's magnitude)
of the seed's model root or of GEN HEL's, with the same sign of the real part.

What agrees:
{nl.join("- " + a for a in agree) if agree else "- none of the roots by this measure."}
- The kinematic entries (F(u, theta) is -g cos(Theta) exactly; F(w, q) holds U0): {"; ".join(kin)}.

What does not agree, and likely reasons:
{nl.join("- " + d for d in differ) if differ else "- every root agrees by this measure."}
- All of these depend on the fuselage and empennage aerodynamics, which are notional stand-ins
  here (GenHel-style tables, the first-principles flat wake). The seed used Hilbert's data.
  Nothing has been tuned.
"""


def main():
    figure_common.standalone(compute, plot, markdown)


if __name__ == "__main__":
    main()
