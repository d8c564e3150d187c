"""A scipy.signal step response of the exported linear model matches `rotorad simulate --linear`
(the CLI integrates the same averaged nonrotating model, tightly, from trim)."""
import csv

import numpy as np
import pytest
import rotorad
import scipy.signal

from conftest import run_cli

STEP_DEG = 0.5
STEP_AT = 0.5  # s, on the output grid (tf 2 s, 401 points)


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    header, data = rows[0], np.array(rows[1:], dtype=float)
    return {name: data[:, i] for i, name in enumerate(header)}


@pytest.mark.parametrize("control", ["pitch_0", "pitch_1s"])
def test_scipy_step_response_matches_cli_simulate_linear(full_model, tmp_path, control):
    out = tmp_path / "step.csv"
    run_cli("simulate", "uh60a", "--speed", 100, "--input", f"{control}:step:{STEP_DEG}deg@{STEP_AT}",
            "--tf", 2, "--points", 401, "--linear", "--out", out)
    cli = read_csv(out)
    t = cli["t"]
    linear_names = [n[len("linear_"):] for n in cli if n.startswith("linear_")]
    assert {"u_cg", "w_cg", "p", "q", "r"} <= set(linear_names)

    # the exported model's response to the same step: scipy.signal.step of the input column,
    # delayed (its input is held constant, so the discretisation is exact)
    lin = full_model
    j = lin.inputs.index(control)
    sys = scipy.signal.StateSpace(lin.A, lin.B[:, [j]], lin.C, lin.D[:, [j]])
    after = t >= STEP_AT - 1e-12
    T = t[after] - t[after][0]
    T[0] = 0.0
    _, y_step = scipy.signal.step(sys, T=T)
    amplitude = np.radians(STEP_DEG)
    for name in linear_names:
        k = lin.outputs.index(name)
        expected = np.zeros_like(t)
        expected[after] = amplitude * y_step[:, k]
        got = cli["linear_" + name] - cli["linear_" + name][0]  # the trim value is the first row
        scale = max(np.max(np.abs(expected)), 1e-12)
        # the CLI's Dormand-Prince at 1e-9 against scipy's exact discretisation
        assert np.max(np.abs(got - expected)) <= 1e-5 * scale + 1e-12, name
    # and the response is not trivially zero
    assert np.max(np.abs(cli["linear_q"] - cli["linear_q"][0])) > 1e-4


@pytest.mark.skipif(not hasattr(rotorad, "simulate"), reason="analysis::simulate is not in this build")
def test_module_simulate_matches_cli(uh60a, tmp_path):
    spec = f"pitch_1s:step:{STEP_DEG}deg@{STEP_AT}"
    out = tmp_path / "sim.csv"
    run_cli("simulate", "uh60a", "--speed", 100, "--input", spec, "--tf", 2, "--points", 401, "--linear", "--out", out)
    cli = read_csv(out)
    s = rotorad.simulate(uh60a, speed=100, inputs=[spec], tf=2.0, points=401, linear=True)
    assert np.array_equal(s.t, cli["t"])
    for i, name in enumerate(s.output_names):
        assert np.array_equal(s.outputs[:, i], cli[name]), name
    for i, name in enumerate(s.linear_output_names):
        assert np.array_equal(s.linear_outputs[:, i], cli["linear_" + name]), name
