#!/usr/bin/python3
"""The seed's figures 27-31: Bousman's hingeless rotor on a pitch/roll gimbal in hover (air
resonance). Modal frequencies and the damping of the regressing lag, body pitch and body roll
modes against rotor speed at 0 and 9 deg blade pitch, and the regressing lag damping against blade
pitch at several rotor speeds.

Usage: figure27_air_resonance.py [ROTORAD] [OUT_DIR]
Runs `rotorad linearize bousman --set rotor.omega=W --hold pitch_0=P --json` over the grid
(nonrotating coordinates; the hover model is constant over azimuth), writes
OUT_DIR/figure27_frequencies.png, figure29_damping.png, figure30_pitch_sweep.png (default
docs/figures) and prints the markdown section. As a module: compute(), plot(), markdown() (used by
scripts/validation_report.py). Needs python3-matplotlib (/usr/bin/python3).
"""
import math
import sys

import figure_common
from figure_common import plt, run_json, pmap, savefig, table, image, RunError

RPMS = list(range(100, 1001, 20))
PITCHES = (0, 9)
SWEEP_RPMS = (620, 650, 700, 750, 800, 900)
SWEEP_PITCHES = [p / 2 for p in range(-8, 21)]
NAMES = [("regressing lag", "C3"), ("body pitch", "C0"), ("body roll", "C2")]
PNGS = ["figure27_frequencies.png", "figure29_damping.png", "figure30_pitch_sweep.png"]


def modes(rotorad, rpm, pitch_deg):
    omega = rpm * 2 * math.pi / 60
    try:
        j = run_json([rotorad, "linearize", "bousman", "--set", f"rotor.omega={omega!r}",
                      "--hold", f"pitch_0={pitch_deg}", "--json"])
    except RunError:
        return None
    return [e for e in j["eigenvalues"] if e["im"] > 1e-9]


def pick(ms, prefix):
    c = [e for e in ms if e["label"].startswith(prefix)]
    return min(c, key=lambda e: e["im"]) if c else None


def identified(ms):
    return {"regressing lag": pick(ms, "lag_1"), "body pitch": pick(ms, "theta_y"), "body roll": pick(ms, "theta_x")}


def compute(rotorad, jobs=2):
    grid = [(rpm, p) for p in PITCHES for rpm in RPMS]
    res = pmap(lambda a: modes(rotorad, *a), grid, jobs)
    data = {p: [] for p in PITCHES}
    failed = []
    for (rpm, p), ms in zip(grid, res):
        if ms is None:
            failed.append((rpm, p))
        else:
            data[p].append((rpm, ms, identified(ms)))
    sgrid = [(rpm, p) for rpm in SWEEP_RPMS for p in SWEEP_PITCHES]
    sres = pmap(lambda a: modes(rotorad, *a), sgrid, jobs)
    sweep = {rpm: [] for rpm in SWEEP_RPMS}
    for (rpm, p), ms in zip(sgrid, sres):
        lag = identified(ms)["regressing lag"] if ms else None
        if lag:
            sweep[rpm].append((p, lag["re"]))
        elif ms is None:
            failed.append((rpm, p))
    return {"grid": data, "sweep": sweep, "failed": failed}


def plot(data, fig_dir):
    grid = data["grid"]
    out = []
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
    for ax, pitch in zip(axes, PITCHES):
        for rpm, ms, _ in grid[pitch]:
            ax.plot([rpm] * len(ms), [e["im"] / (2 * math.pi) for e in ms], ".", color="0.6", ms=3)
        for name, color in NAMES:
            pts = [(rpm, idd[name]["im"] / (2 * math.pi)) for rpm, _, idd in grid[pitch] if idd[name]]
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "-", color=color, label=name)
        ax.set_title(f"blade pitch {pitch} deg")
        ax.set_xlabel("rotor speed (rpm)")
        ax.set_ylim(0, 20)
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel("modal frequency (Hz)")
    axes[0].legend(fontsize=8)
    fig.suptitle("Bousman rotor on a gimbal, hover: modal frequencies (nonrotating)")
    fig.tight_layout()
    out.append(savefig(fig, fig_dir, PNGS[0]))

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
    for ax, pitch in zip(axes, PITCHES):
        for name, color in NAMES:
            pts = [(rpm, idd[name]["re"]) for rpm, _, idd in grid[pitch] if idd[name]]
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
    out.append(savefig(fig, fig_dir, PNGS[1]))

    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for rpm, pts in data["sweep"].items():
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "-", label=f"{rpm} rpm")
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_xlabel("blade pitch (deg)")
    ax.set_ylabel("regressing lag real part (1/s)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("Bousman rotor, hover: regressing lag damping against blade pitch")
    fig.tight_layout()
    out.append(savefig(fig, fig_dir, PNGS[2]))
    return out


def modes_table(data):
    rows = []
    for pitch in PITCHES:
        for rpm, _, idd in data["grid"][pitch]:
            if rpm % 100 == 0:
                cells = []
                for name, _ in NAMES:
                    e = idd[name]
                    cells.append(f"{e['im'] / (2 * math.pi):.2f}, {e['re']:.3f}" if e else "-")
                rows.append([rpm, pitch] + cells)
    return table(["rotor speed (rpm)", "pitch (deg)", "regressing lag (Hz, 1/s)", "body pitch (Hz, 1/s)",
                  "body roll (Hz, 1/s)"], rows)


def facts(data):
    """The numbers the prose quotes, from the runs."""
    f = {}
    rows = data["grid"][0]
    lag = [(rpm, idd["regressing lag"]) for rpm, _, idd in rows if idd["regressing lag"]]
    f["rotating_lag_hz"] = lag[0][1]["im"] / (2 * math.pi) + lag[0][0] / 60.0
    f["lowest_rpm"] = lag[0][0]
    rpm_min, e_min = min(lag, key=lambda x: x[1]["im"])
    f["min_rpm"], f["min_hz"] = rpm_min, e_min["im"] / (2 * math.pi)
    # body frequencies (median over the grid) and the rotor speed where the rising regressing lag
    # frequency first reaches them
    for body in ("body pitch", "body roll"):
        hz = sorted(idd[body]["im"] / (2 * math.pi) for _, _, idd in rows if idd[body])
        f[body + " hz"] = hz[len(hz) // 2] if hz else float("nan")
        cross = None
        rising = [(rpm, e["im"] / (2 * math.pi)) for rpm, e in lag if rpm > rpm_min]
        for (r0, h0), (r1, h1) in zip(rising, rising[1:]):
            if h0 < f[body + " hz"] <= h1:
                cross = r0 + (r1 - r0) * (f[body + " hz"] - h0) / (h1 - h0)
                break
        f[body + " rpm"] = cross
    for pitch in PITCHES:
        pts = [(rpm, idd["regressing lag"]["re"]) for rpm, _, idd in data["grid"][pitch] if idd["regressing lag"]]
        unstable = [rpm for rpm, re in pts if re > 0]
        worst = max(pts, key=lambda x: x[1])
        f[f"unstable {pitch}"] = unstable
        f[f"worst {pitch}"] = worst
    return f


def rpm_ranges(rpms, step=20):
    if not rpms:
        return "none"
    out, start, prev = [], rpms[0], rpms[0]
    for r in rpms[1:] + [None]:
        if r is None or r != prev + step:
            out.append(f"{start}" if start == prev else f"{start}-{prev}")
            start = r
        prev = r if r is not None else prev
    return ", ".join(out)


def markdown(data, fig_rel="figures"):
    f = facts(data)
    u0, u9 = f["unstable 0"], f["unstable 9"]
    w0, w9 = f["worst 0"], f["worst 9"]
    if len(u9) > len(u0):
        widen = (f"More blade pitch widens the unstable range here ({len(u9)} against {len(u0)} grid points of "
                 "20 rpm), through flap-lag coupling.")
    elif len(u9) == len(u0):
        widen = "More blade pitch does not change the number of unstable 20-rpm grid points here."
    else:
        widen = (f"More blade pitch NARROWS the unstable range here ({len(u9)} against {len(u0)} grid points), "
                 "unlike Bousman's trend.")
    cross = []
    for body in ("body pitch", "body roll"):
        r = f[body + " rpm"]
        cross.append(f"the {body} mode (about {f[body + ' hz']:.1f} Hz) near {r:.0f} rpm" if r else
                     f"the {body} mode (about {f[body + ' hz']:.1f} Hz): no crossing found on the grid")
    stab = "stable" if w0[1] <= 0 and w9[1] <= 0 else "unstable"
    failed = (f" {len(data['failed'])} of the runs did not converge and are missing: "
              f"{', '.join(f'{r} rpm/{p} deg' for r, p in data['failed'][:10])}." if data["failed"] else "")
    return f"""## Figures 27-31: Bousman's rotor on a gimbal in hover (air resonance)

Module `scripts/figure27_air_resonance.py`: it linearizes the built-in `bousman` case
(seed Table 9) about its hover trim in nonrotating coordinates, from {RPMS[0]} to {RPMS[-1]} rpm in 20-rpm
steps. Each run uses `--set rotor.omega` and `--hold pitch_0` at 0 and 9 deg blade pitch. In
axisymmetric hover the nonrotating model is constant over azimuth, so the eigenvalues are exact
(`tests/test_linearizer.cpp`). The regressing lag, body pitch and body roll modes are picked by the
dominant state of each eigenvector (`lag_1c`/`lag_1s`, `theta_y`, `theta_x`). Near the
coalescences the dominant state can switch, so a mode is sometimes missing at a point ("-").{failed}

{image(fig_rel, PNGS[0], "figure 27")}
{image(fig_rel, PNGS[1], "figure 29")}
{image(fig_rel, PNGS[2], "figure 30")}

{modes_table(data)}

What agrees with the seed and Bousman's experiment:
- The regressing lag frequency falls from the rotating lag frequency ({f['rotating_lag_hz']:.1f} Hz at {f['lowest_rpm']} rpm,
  regressing lag + 1/rev; 6.7 Hz at rest from Table 9) as the rotor speed rises, to its smallest
  value on the grid, {f['min_hz']:.2f} Hz at {f['min_rpm']} rpm, where it passes through zero, and rises again.
- It then coalesces with {cross[0]} and with {cross[1]}.
- In that range its damping falls and becomes negative (air resonance): the least stable point is
  {w0[1]:+.2f} 1/s at {w0[0]} rpm and 0 deg pitch, {w9[1]:+.2f} 1/s at {w9[0]} rpm and 9 deg pitch. Unstable rotor speeds on
  the grid: {rpm_ranges(u0)} rpm (0 deg), {rpm_ranges(u9)} rpm (9 deg). Outside them the mode is stable.
- {widen}

What cannot be compared: the seed's curves and Bousman's measured points are not legible in
the OCR, so no numbers are set side by side. The body-mode identification near the coalescences
is automatic and may swap labels at single points.
"""


def main():
    figure_common.standalone(compute, plot, markdown)


if __name__ == "__main__":
    main()
