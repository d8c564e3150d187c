#!/usr/bin/python3
"""The seed's figure 33: UH-60A trim against airspeed, with and without the main-rotor wake on the
tail, controls in percent of travel and the pitch attitude.

Usage: figure33_trim_sweep.py [ROTORAD] [OUT_DIR]
1. `rotorad sweep uh60a --speed 0:5:150` with the built-in case (stabilator at 0 deg, roll and pitch
   adjusted), with and without the wake (`tail.wake.enabled=false`): the convergence check.
2. The seed's own trims at 25-kt steps: stabilator at 40 deg for 0-50 kt, 11.3 deg at 75 kt and
   4 deg for 100-150 kt; roll and pitch adjusted up to 50 kt, pitch and heading (roll fixed at 0)
   above, all with `rotorad trim`.
Writes OUT_DIR/figure33_trim.png (default docs/figures), the sweeps' CSV files beside it (without
the wall-time column, so that reruns give the same files) and prints the markdown section. As a
module: compute(), plot(), markdown() (used by scripts/validation_report.py). Needs Debian's
python3-matplotlib (run with /usr/bin/python3).
"""
import csv
import math
import os
import sys
import tempfile

from figure_common import plt, run, run_json, pmap, savefig, table, image

NO_WAKE = ["--set", "tail.wake.enabled=false"]
TAGS = [("wake", []), ("no wake", NO_WAKE)]
QUANTITIES = [("collective_percent", "collective (%)"), ("longitudinal_percent", "longitudinal (%)"),
              ("lateral_percent", "lateral (%)"), ("pedal_percent", "pedal (%)"), ("pitch_deg", "pitch attitude (deg)")]
PNG = "figure33_trim.png"
UNSTABLE_COLUMNS = ("wall_seconds",)


def truthy(v):
    return v in ("true", "1", "True", True)


def sweep(rotorad, fig_dir, tag, extra, speeds, jobs):
    name = f"figure33_sweep_{tag.replace(' ', '_')}.csv"
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, name)
        run([rotorad, "sweep", "uh60a", "--speed", speeds, "--jobs", str(jobs), "--restart", "--out", path] + extra,
            ok=(0, 1))
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    if not rows:
        raise RuntimeError(f"sweep {tag}: no rows")
    keep = [k for k in rows[0] if k not in UNSTABLE_COLUMNS]
    with open(os.path.join(fig_dir, name), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keep, extrasaction="ignore", lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
    return rows


def seed_point(rotorad, speed, extra):
    incidence = 40.0 if speed <= 50 else 11.3 if speed < 100 else 4.0
    args = [rotorad, "trim", "uh60a", "--speed", str(speed), "--json"] + extra
    for i in (0, 1):  # both stabilator halves
        args += ["--set", f"tail.surfaces[{i}].incidence={math.radians(incidence)!r}"]
    if speed > 50:
        args += ["--set", 'trim.fixed_dofs=["theta_y","theta_z"]']
    j = run_json(args, ok=(0, 1))
    row = {"speed_kt": speed, "converged": j["converged"], "incidence_deg": incidence,
           "pitch_deg": j["attitude"]["pitch_deg"], "residual_norm": j.get("residual_norm", float("nan"))}
    for p in j.get("pilot_controls", []):
        row[p["name"] + "_percent"] = p["percent"]
    return row


def compute(rotorad, fig_dir, speeds="0:5:150", seed_speeds=tuple(range(0, 151, 25)), jobs=2):
    os.makedirs(fig_dir, exist_ok=True)
    sweeps = {tag: sweep(rotorad, fig_dir, tag, extra, speeds, jobs) for tag, extra in TAGS}
    seed = {tag: pmap(lambda v, e=extra: seed_point(rotorad, v, e), seed_speeds, jobs) for tag, extra in TAGS}
    return {"speeds": speeds, "sweeps": sweeps, "seed": seed}


def plot(data, fig_dir):
    fig, axes = plt.subplots(len(QUANTITIES), 1, figsize=(6.5, 11), sharex=True)
    for ax, (key, label) in zip(axes, QUANTITIES):
        for (tag, rows), style in zip(data["sweeps"].items(), ["-", "--"]):
            ok = [r for r in rows if truthy(r["converged"])]
            ax.plot([float(r["speed_kt"]) for r in ok], [float(r[key]) for r in ok], style, color="C0",
                    label=f"built-in case, {tag}")
        for (tag, rows), marker in zip(data["seed"].items(), ["o", "s"]):
            ok = [r for r in rows if r["converged"]]
            ax.plot([r["speed_kt"] for r in ok], [r[key] for r in ok], marker, color="C1", fillstyle="none",
                    label=f"seed's stabilator settings, {tag}")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=7)
    axes[0].set_title("UH-60A trim, straight and level flight")
    axes[-1].set_xlabel("airspeed (kt)")
    fig.tight_layout()
    return [savefig(fig, fig_dir, PNG, dpi=110)]


def seed_table(data):
    rows = []
    for tag, pts in data["seed"].items():
        for r in pts:
            if r["converged"]:
                rows.append([r["speed_kt"], f"{r['incidence_deg']:.1f}", tag, f"{r['collective_percent']:.1f}",
                             f"{r['longitudinal_percent']:.1f}", f"{r['lateral_percent']:.1f}",
                             f"{r['pedal_percent']:.1f}", f"{r['pitch_deg']:.2f}"])
            else:
                rows.append([r["speed_kt"], f"{r['incidence_deg']:.1f}", tag] + ["not converged"] * 5)
    return table(["airspeed (kt)", "stabilator (deg)", "wake", "collective (%)", "longitudinal (%)", "lateral (%)",
                  "pedal (%)", "pitch (deg)"], rows)


def facts(data):
    f = {}
    for tag, rows in data["sweeps"].items():
        ok = [r for r in rows if truthy(r["converged"])]
        f[tag] = {"n": len(rows), "ok": len(ok), "failed": [r["speed_kt"] for r in rows if not truthy(r["converged"])],
                  "max_res": max(float(r["residual_norm"]) for r in ok) if ok else float("nan"),
                  "rows": {float(r["speed_kt"]): r for r in ok}}
    w = f["wake"]["rows"]
    nw = f["no wake"]["rows"]
    sp = sorted(w)
    f["bucket_kt"] = min(sp, key=lambda v: float(w[v]["collective_percent"]))
    f["lon_first"], f["lon_last"] = float(w[sp[0]]["longitudinal_percent"]), float(w[sp[-1]]["longitudinal_percent"])
    f["v_first"], f["v_last"] = sp[0], sp[-1]
    f["pitch_last"] = float(w[sp[-1]]["pitch_deg"])
    both = [v for v in sp if v in nw]
    f["dcoll_max"] = max(abs(float(w[v]["collective_percent"]) - float(nw[v]["collective_percent"])) for v in both)
    full = [v for v in sp if float(w[v]["longitudinal_percent"]) >= 100.0]
    f["builtin_full_kt"] = full[0] if full else None
    f["hover_pedal"] = float(w[sp[0]]["pedal_percent"])
    f["hover_tr_deg"] = float(w[sp[0]]["theta_0TR_deg"])
    sw, sn = ({r["speed_kt"]: r for r in data["seed"][t] if r["converged"]} for t in ("wake", "no wake"))
    common = [v for v in sorted(sw) if v in sn]
    if common:
        dl = {v: sw[v]["longitudinal_percent"] - sn[v]["longitudinal_percent"] for v in common}
        dp = {v: sw[v]["pitch_deg"] - sn[v]["pitch_deg"] for v in common}
        vmax = max(common, key=lambda v: abs(dl[v]))
        f["seed_dlon"] = (vmax, dl[vmax], sw[vmax]["longitudinal_percent"], sn[vmax]["longitudinal_percent"],
                          sw[vmax]["pitch_deg"], sn[vmax]["pitch_deg"])
        f["seed_dpitch_max"] = max(abs(x) for x in dp.values())
        f["seed_dcoll_max"] = max(abs(sw[v]["collective_percent"] - sn[v]["collective_percent"]) for v in common)
    sfull = [v for v in sorted(sw) if sw[v]["longitudinal_percent"] >= 100.0]
    f["seed_full_kt"] = sfull[0] if sfull else None
    f["seed_failed"] = [(r["speed_kt"], t) for t in data["seed"] for r in data["seed"][t] if not r["converged"]]
    return f


def markdown(data, fig_rel="figures"):
    f = facts(data)
    conv = []
    for tag in ("wake", "no wake"):
        s = f[tag]
        conv.append(f"{s['ok']} of the {s['n']} points {'with' if tag == 'wake' else 'without'} the wake" + (f" (failed at {', '.join(s['failed'])} kt)" if s["failed"] else ""))
    max_res = max(f["wake"]["max_res"], f["no wake"]["max_res"])
    seed_failed = (" Seed-schedule points that did not converge: " +
                   ", ".join(f"{v} kt ({t})" for v, t in f["seed_failed"]) + "." if f["seed_failed"] else "")
    fwd = "forward" if f["lon_last"] > f["lon_first"] else "AFT (not forward)"
    nose = "nose-down" if f["pitch_last"] < 0 else "NOT nose-down"
    bucket = f["bucket_kt"]
    agree = (f"the collective bucket (minimum at {bucket:.0f} kt in the built-in sweep), the {fwd} movement of the "
             f"longitudinal stick with speed ({f['lon_first']:.1f} % at {f['v_first']:.0f} kt to {f['lon_last']:.1f} % at "
             f"{f['v_last']:.0f} kt), the {nose} pitch attitude at {f['v_last']:.0f} kt ({f['pitch_last']:.2f} deg), and that the "
             f"wake hardly changes the collective (the seed: \"hardly changed\"; here at most {f['dcoll_max']:.1f} % of travel "
             "in the built-in sweep" + (f", {f['seed_dcoll_max']:.1f} % at the seed-schedule points)" if "seed_dcoll_max" in f else ")"))
    bullets = []
    if "seed_dlon" in f:
        v, dl, lw, ln, pw, pn = f["seed_dlon"]
        bullets.append(
            f"The wake changes the longitudinal stick and the pitch attitude a lot (up to {abs(dl):.1f} % of travel and "
            f"{f['seed_dpitch_max']:.1f} deg at the seed-schedule points, e.g. {lw:.1f} % against {ln:.1f} % and {pw:.1f} deg "
            f"against {pn:.1f} deg at {v} kt): rotorad's flat wake is built from first principles (section 3.20; Baskin's "
            "kernels were not available), and its downwash on the stabilator drives the pitching moment.")
    if f["seed_full_kt"] is not None or f["builtin_full_kt"] is not None:
        where = []
        if f["seed_full_kt"] is not None:
            where.append(f"at {f['seed_full_kt']} kt with the seed's stabilator settings")
        if f["builtin_full_kt"] is not None:
            where.append(f"at {f['builtin_full_kt']:.0f} kt with the built-in 0 deg")
        bullets.append(
            "The longitudinal stick reaches full forward travel " + " and ".join(where) + ": either the notional "
            "mixer's longitudinal bias differs from the seed's mixer, or the fuselage pitching-moment table (notional, "
            "GenHel-style, not Hilbert's TM-85890 data of the seed) is too nose-up.")
    if f["hover_pedal"] < 15:
        bullets.append(
            f"The pedal sits at {f['hover_pedal']:.1f} % of travel in hover: the tail-rotor collective needed is "
            f"{f['hover_tr_deg']:.1f} deg at the root; the notional mixer's tail-rotor reference (`pitch_bias_deg = 5` in "
            "the notional data is not applied, docs/model.md 3.21) or the tail-rotor model's blockage and thrust loss "
            "may account for it.")
    bullets.append("The seed's figure-33 flight-test and GEN HEL curves are not legible in the OCR, so no numbers of "
                   "the seed are compared here.")
    seed_part = f"""The seed-schedule points:{seed_failed}

{seed_table(data)}
""" if any(data["seed"].values()) else "No seed-schedule points were run.\n"
    return f"""## Figure 33: UH-60A trim against airspeed, with and without the wake on the tail

Module `scripts/figure33_trim_sweep.py`: it runs `rotorad sweep uh60a --speed {data['speeds']}
--jobs 2` with the built-in case (stabilator at 0 deg, roll and pitch adjusted, Table 10's
selection: all six fuselage equations, flap, lag and inflow, nhTRM = 3), with and without the
main-rotor wake on the tail (`--set tail.wake.enabled=false`), and then the seed's own trims at
25-kt steps: stabilator at 40 deg for 0-50 kt, 11.3 deg at 75 kt and 4 deg for 100-150 kt, roll
and pitch adjusted up to 50 kt, pitch and heading (roll fixed at 0) above. Controls are in percent
of travel through the notional mixer (`[mixer]` in `cases/uh60a.toml`). The sweeps are in
`figures/figure33_sweep_wake.csv` and `figures/figure33_sweep_no_wake.csv`.

{image(fig_rel, PNG, "figure 33")}

Convergence: {' and '.join(conv)} converge (max |F| <= {max_res:.0e}), continuation from the
neighbouring point. {seed_part}
What agrees with the seed: {agree}.
What does not, and the likely reasons (nothing is tuned):
""" + "\n".join(f"- {b}" for b in bullets) + "\n"


def main():
    rotorad = sys.argv[1] if len(sys.argv) > 1 else "build/rotorad"
    out_dir = sys.argv[2] if len(sys.argv) > 2 else "docs/figures"
    data = compute(rotorad, out_dir)
    plot(data, out_dir)
    print(markdown(data))


if __name__ == "__main__":
    main()
