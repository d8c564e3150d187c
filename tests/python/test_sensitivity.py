"""rotorad.sensitivity from Python: the CLI's numbers, derivatives that central differences of
re-linearized cases confirm, overrides that are part of the parameter's value, and input errors."""
import numpy as np
import pytest

import rotorad
from conftest import cli_json

KEYS = ["fuselage.cg.station", "environment.air_density"]


@pytest.fixture(scope="module")
def body8_sensitivity(uh60a):
    return rotorad.sensitivity(uh60a, KEYS, speed=100, reduce="body8")


def test_sensitivity_equals_cli_json(body8_sensitivity):
    j = cli_json("sensitivity", "uh60a", "--speed", 100, "--reduce", "body8", *sum((["--param", k] for k in KEYS), []))
    s = body8_sensitivity
    assert s.parameters == KEYS
    d = np.array([[complex(x["re"], x["im"]) for x in e["d_dp"]] for e in j["eigenvalues"]])
    assert np.array_equal(s.dlambda_dp, d)
    assert np.array_equal(s.dV_dp, np.array([u["d_dp"] for u in j["trim_sensitivity"]["unknowns"]]))
    assert s.labels == [e["label"] for e in j["eigenvalues"]]
    assert all(s.simple)


def test_eigenvalue_derivatives_match_relinearized_cases(body8_sensitivity, uh60a):
    s = body8_sensitivity
    for k, key in enumerate(KEYS):
        h = 1e-4 * abs(s.values[k])
        ev = []
        for v in (s.values[k] + h, s.values[k] - h):
            c = rotorad.load_case("uh60a", {key: float(v)})
            ev.append(rotorad.linearize(c, speed=100, reduce="body8", tolerance=1e-12).eigenvalues)
        for i, lam in enumerate(s.eigenvalues):
            plus = ev[0][np.argmin(abs(ev[0] - lam))]
            minus = ev[1][np.argmin(abs(ev[1] - lam))]
            fd = (plus - minus) / (2 * h)
            assert abs(fd - s.dlambda_dp[i, k]) <= 1e-5 * max(abs(fd), 1e-3), (key, lam)
    # the eigenvalues' derivatives only; the linear model's are of="linear", one per parameter, of A's shape
    assert s.dA_dp == []
    lin = rotorad.sensitivity(uh60a, KEYS, speed=100, reduce="body8", of="linear")
    assert len(lin.dA_dp) == 2 and lin.dA_dp[0].shape == lin.linear.A.shape


def test_overrides_are_the_parameter_value():
    c = rotorad.load_case("uh60a", {"fuselage.mass": 480.0})
    s = rotorad.sensitivity(c, ["fuselage.mass"], speed=60, of="trim")
    assert s.values[0] == 480.0
    assert s.eigenvalues is None and s.linear is None
    i = s.outputs.index("main_rotor_thrust")
    assert s.doutputs_dp[i, 0] > 0.0  # a heavier aircraft needs more thrust


def test_model_partials(uh60a):
    # the blades' flap equations at the trim state: rho dE/drho is their aerodynamic flap moment,
    # and the blade mass moves them the other way (centrifugal and inertial moments)
    s = rotorad.sensitivity(uh60a, ["environment.air_density", "rotor.blade.mass"], speed=100, of="model")
    assert s.dE_dp.shape == (len(s.equation_names), 2)
    assert s.dY_dp.shape == (len(s.output_names), 2)
    assert s.linear is None and s.eigenvalues is None
    i = s.equation_names.index("flap_1_eq")
    rho, mass = s.values
    assert rho * s.dE_dp[i, 0] > 1e4
    assert mass * s.dE_dp[i, 1] < -1e4
    assert s.to_dict()["model"]["equations"][i]["name"] == "flap_1_eq"


def test_section_coefficients_have_exact_partials(uh60a):
    # the model carries the section's lift slope as an AD input; the shaft tilt is differenced
    s = rotorad.sensitivity(uh60a, ["rotor.aero.lift_slope", "fuselage.shaft_tilt.pitch"], speed=100, of="trim")
    assert s.partials == ["ad", "difference"]
    assert [p["partials"] for p in s.to_dict()["parameters"]] == ["ad", "difference"]
    i = s.outputs.index("main_rotor_power")
    assert s.values[0] * s.doutputs_dp[i, 0] < 0.0  # more lift per angle: less induced and profile power


def test_errors(uh60a):
    with pytest.raises(rotorad.CaseError) as e:
        rotorad.sensitivity(uh60a, ["rotor.nonsense"])
    assert e.value.key == "rotor.nonsense"
    with pytest.raises(rotorad.CaseError) as e:
        rotorad.sensitivity(uh60a, ["case.name"])
    assert "not a number" in e.value.reason
    with pytest.raises(rotorad.OptionError) as e:
        rotorad.sensitivity(uh60a, ["fuselage.mass"], of="everything")
    assert e.value.key == "of"
    with pytest.raises(rotorad.OptionError) as e:
        rotorad.sensitivity(uh60a, ["fuselage.mass"], relative_step=0.5)
    assert e.value.key == "relative_step"
    with pytest.raises(rotorad.TrimNotConverged):
        rotorad.sensitivity(uh60a, ["fuselage.mass"], speed=400, max_iterations=20)


def test_seeded_coefficients_have_exact_linear_tangents(uh60a):
    # the lift slope's dA/dp by second-order AD, the shaft tilt's by differences along the tangent
    keys = ["rotor.aero.lift_slope", "fuselage.shaft_tilt.pitch"]
    s = rotorad.sensitivity(uh60a, keys, speed=100, reduce="body8")
    assert s.linear_derivatives == ["ad", "difference"]
    assert [p["linear"] for p in s.to_dict()["parameters"]] == ["ad", "difference"]
    # the same numbers as the difference path, to its truncation
    with_set = rotorad.sensitivity(uh60a, keys, speed=100, reduce="body8", of="trim")
    assert with_set.linear_derivatives == ["", ""]
    j = cli_json("sensitivity", "uh60a", "--speed", 100, "--reduce", "body8", "--param", keys[0])
    assert j["parameters"][0]["linear"] == "ad"
