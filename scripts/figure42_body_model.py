#!/usr/bin/python3
"""The seed's figures 42-45: the UH-60A 8-state quasi-static body model at 1 and 100 kt, its
eigenvalues beside the seed's GEN HEL and model values, the F and G matrices, and on-axis Bode
plots.

Usage: figure42_body_model.py [ROTORAD] [OUT_DIR]
Runs `rotorad linearize uh60a --speed V --reduce body8 --json --bode ...` (the built-in case is
the seed's GEN HEL comparison condition), writes OUT_DIR/figure43_bode_1kt.png and
figure45_bode_100kt.png (default docs/figures) and markdown tables on stdout. Needs Debian's
python3-matplotlib (run with /usr/bin/python3).
"""
import json
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

rotorad = sys.argv[1] if len(sys.argv) > 1 else "build/rotorad"
out_dir = sys.argv[2] if len(sys.argv) > 2 else "docs/figures"
PAIRS = [("longitudinal", "q"), ("lateral", "p"), ("collective", "w"), ("pedal", "r")]
# ../shared/docs/seed-notes.md: figure 42 (1 kt) and 44 (100 kt), GEN HEL vs the seed's model
SEED = {
    1: [("-0.0086+-0.6314j", "-0.1332+-0.4982j"), ("+0.1289+-0.4617j", "+0.2140+-0.4201j"),
        ("-0.2022+-0.0384j", "-0.2178+-0.0266j"), ("-0.9497", "-1.4162"), ("", "-5.747")],
    100: [("-0.4906+-1.634j", "-0.5887+-1.952j"), ("0.1295+-0.2229j", "0.0415+-0.1862j"), ("0.1216", "0.0428"),
          ("-3.560", "-5.000"), ("-0.2215", "-0.2119"), ("-1.872", "-2.108")],
}


def linearize(speed):
    args = [rotorad, "linearize", "uh60a", "--speed", str(speed), "--reduce", "body8", "--json",
            "--bode-range", "0.1", "30", "--bode-points", "300"]
    for i, o in PAIRS:
        args += ["--bode", f"{i}:{o}"]
    r = subprocess.run(args, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"{' '.join(args)} failed:\n{r.stderr}")
    return json.loads(r.stdout)


def parse_root(text):
    """'-0.1332+-0.4982j' -> complex(-0.1332, 0.4982); '-1.4162' -> complex(-1.4162, 0)."""
    if "+-" in text:
        re, im = text.rstrip("j").split("+-")
        return complex(float(re), float(im))
    return complex(float(text), 0.0)


def root_text(e):
    re, im = e["re"], e["im"]
    return f"{re:.4f}" if abs(im) < 1e-9 else f"{re:.4f}+-{abs(im):.4f}j"


def matrix_table(name, m, rows, cols):
    print(f"{name} | " + " | ".join(cols))
    print("|---" * (len(cols) + 1) + "|")
    for r, row in zip(rows, m):
        print(f"| {r} | " + " | ".join(f"{v:.4g}" for v in row) + " |")
    print()


for speed in (1, 100):
    j = linearize(speed)
    roots = [e for e in j["eigenvalues"] if e["im"] >= -1e-12]
    print(f"### {speed} kt\n")
    print("| GEN HEL (seed) | seed's model | rotorad (nearest to the seed's model) | dominant | damping |")
    print("|---|---|---|---|---|")
    free = list(roots)
    for gh, sm in SEED[speed]:
        target = parse_root(sm)
        best = min(free, key=lambda e: abs(complex(e["re"], abs(e["im"])) - target))
        free.remove(best)
        print(f"| {gh} | {sm} | {root_text(best)} | {best['label']} | {best['damping']:.3f} |")
    for e in free:
        print(f"|  |  | {root_text(e)} | {e['label']} | {e['damping']:.3f} |")
    print()
    states = [s["name"] for s in j["states"]]
    inputs = [s["name"] for s in j["inputs"]]
    print(f"F (x' = F x + G u; x = {', '.join(states)} in ft/s, deg, deg/s; u in inches):\n")
    matrix_table("| F", j["A"], states, states)
    matrix_table("| G", j["B"], states, inputs)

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
    fig.savefig(f"{out_dir}/figure{43 if speed == 1 else 45}_bode_{speed}kt.png", dpi=100)
