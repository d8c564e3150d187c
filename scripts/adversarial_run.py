#!/usr/bin/env python3
"""A seeded adversarial run of the rotorad command line (docs/reliability.md, round 3): every
numeric value of the built-in cases set to nan, inf, +1e308 and -1e308 (one at a time, `eval
--at-rest`), a seeded sample of those under a short trim, seeded random multi-key mutants, and
hostile command-line values. Each run is classified as a clean rejection (exit 2 with a message),
a result (exit 0, or exit 1 with a trim's NOT CONVERGED status), a crash (a signal), a hang (past
the time limit), an internal error, or a silent wrong result (exit 0 with a non-finite number in
the output). Prints the counts as a Markdown table and the first runs of every bad category.

usage: adversarial_run.py ROTORAD [--seed N] [--jobs N] [--sample N] [--mutants N]
"""
import argparse
import concurrent.futures
import random
import re
import subprocess
import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CASES = ["uh60a", "uh60a-ballin", "bousman", "flt-rotor"]
VALUES = ["nan", "inf", "1e308", "-1e308"]
NONFINITE = re.compile(r"(?<![A-Za-z_])(-?nan|-?inf)(?![A-Za-z_])", re.IGNORECASE)


def numeric_keys(table, prefix=""):
    """Every numeric leaf of a TOML table as a --set path (arrays by index)."""
    for key, value in table.items():
        path = f"{prefix}.{key}" if prefix else key
        if isinstance(value, bool):
            continue
        if isinstance(value, (int, float)):
            yield path
        elif isinstance(value, dict):
            yield from numeric_keys(value, path)
        elif isinstance(value, list):
            for i, v in enumerate(value):
                if isinstance(v, bool):
                    continue
                if isinstance(v, (int, float)):
                    yield f"{path}[{i}]"


def classify(args, returncode, output, timed_out):
    if timed_out:
        return "hang"
    if returncode < 0:
        return "crash"
    if "internal error" in output:
        return "internal error"
    if returncode == 2 and output.strip():  # a message (the loader's FILE: KEY: REASON, or the option's)
        return "clean rejection"
    if returncode == 0 or (returncode == 1 and "NOT CONVERGED" in output):
        if returncode == 0 and NONFINITE.search(output):
            return "silent wrong result"
        return "result"
    return "other failure"


def run(rotorad, args, timeout):
    try:
        p = subprocess.run([rotorad] + args, capture_output=True, text=True, timeout=timeout)
        out = p.stdout + p.stderr
        return args, classify(args, p.returncode, out, False), out[-400:]
    except subprocess.TimeoutExpired:
        return args, "hang", ""


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("rotorad")
    ap.add_argument("--seed", type=int, default=30)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--sample", type=int, default=300, help="single-key mutants also trimmed")
    ap.add_argument("--mutants", type=int, default=300, help="random multi-key mutants")
    ap.add_argument("--timeout", type=float, default=60.0)
    ap.add_argument("--list-results", action="store_true", help="also list the runs that gave a result")
    a = ap.parse_args()
    rng = random.Random(a.seed)
    runs = []
    keys = {}
    for case in CASES:
        text = (ROOT / "cases" / f"{case}.toml").read_text()
        keys[case] = list(numeric_keys(tomllib.loads(text)))
        for key in keys[case]:
            for v in VALUES:
                runs.append((["eval", case, "--at-rest", "--set", f"{key}={v}"], "single-key, eval at rest"))
    singles = [r for r in runs]
    for args, _ in rng.sample(singles, min(a.sample, len(singles))):
        runs.append((["trim", args[1], "--speed", "60", "--max-iterations", "20"] + args[3:], "single-key, trim"))
    for _ in range(a.mutants):
        case = rng.choice(CASES)
        chosen = rng.sample(keys[case], 3)
        sets = []
        for key in chosen:
            sets += ["--set", f"{key}={rng.choice(VALUES + ['0', '-1', '1e6', '1e-300'])}"]
        runs.append((["eval", case, "--at-rest"] + sets, "multi-key mutant, eval at rest"))
    hostile = ["0x10", "1e308", "-1e308", "nan", "inf", "", "1e-320", "10junk", "-0"]
    for v in hostile:
        runs.append((["trim", "uh60a", "--speed", v], "command line"))
        runs.append((["linearize", "bousman", "--speed", "0", "--azimuth", v], "command line"))
        runs.append((["periodic", "bousman", "--speed", "0", "--points", v], "command line"))
        runs.append((["simulate", "bousman", "--speed", "0", "--tf", v], "command line"))
    runs.append((["trim", "uh60a", "--speed", "60", "--hold", "torque=1"], "command line"))
    runs.append((["periodic", "uh60a", "--speed", "100", "--floquet", "--floquet-steps", "1000000000"], "command line"))
    runs.append((["trim", "uh60a", "--speed", "100", "--set", "trim.azimuth_points=100000000"], "command line"))
    counts = {}
    bad = {}
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        futures = {pool.submit(run, a.rotorad, args, a.timeout): group for args, group in runs}
        for f in concurrent.futures.as_completed(futures):
            args, cat, out = f.result()
            group = futures[f]
            counts.setdefault(group, {}).setdefault(cat, 0)
            counts[group][cat] += 1
            if cat != "clean rejection" and (cat != "result" or a.list_results):
                bad.setdefault(cat, []).append((args, out))
    cats = ["clean rejection", "result", "crash", "hang", "internal error", "silent wrong result", "other failure"]
    print(f"seed {a.seed}, {len(runs)} runs")
    print("| runs | " + " | ".join(cats) + " |")
    print("|---" * (len(cats) + 1) + "|")
    for group, c in counts.items():
        print(f"| {group}: {sum(c.values())} | " + " | ".join(str(c.get(k, 0)) for k in cats) + " |")
    for cat, items in bad.items():
        print(f"\n{cat}: {len(items)}")
        for args, out in items[: 200 if a.list_results else 5]:
            print("  rotorad " + " ".join(args))
            print("    " + out.strip().replace("\n", "\n    ")[-300:])
    return 0


if __name__ == "__main__":
    sys.exit(main())
