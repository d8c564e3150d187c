"""Trim, sweep and the periodic model from Python against the CLI and against physics."""
import numpy as np
import pytest
import rotorad

from conftest import cli_json


def test_builtin_cases_and_case_attributes(uh60a):
    assert {"uh60a", "bousman", "flt-rotor"} <= set(rotorad.builtin_cases())
    assert uh60a.source == "builtin:uh60a"


def test_trim_equals_cli_trim(uh60a):
    t = rotorad.trim(uh60a, speed=100)
    j = cli_json("trim", "uh60a", "--speed", 100)
    assert t.converged and t.status == "converged" and j["converged"]
    assert t.residual_norm <= 1e-9
    assert dict(zip(t.unknown_names, t.unknowns)) == j["unknowns"]
    mine = t.to_dict()
    for d in (mine, j):
        d.pop("wall_seconds")
    assert mine == j
    assert t.attitude["pitch_deg"] == j["attitude"]["pitch_deg"]
    assert set(t.pilot_controls) == {"longitudinal", "lateral", "collective", "pedal"}
    assert t.controls_deg["pitch_0"] == pytest.approx(np.degrees(t.controls["pitch_0"]))


def test_ipopt_trim_through_the_plugin_matches_the_hybrid_method(uh60a):
    # Ipopt lives in librotorad_ipopt.so, which the module opens on its first Ipopt trim
    ipopt = rotorad.trim(uh60a, speed=100, solver="ipopt")
    hybrid = rotorad.trim(uh60a, speed=100)
    assert ipopt.converged and ipopt.residual_norm <= 1e-9
    assert ipopt.unknown_names == hybrid.unknown_names
    assert np.allclose(ipopt.unknowns, hybrid.unknowns, rtol=0, atol=1e-7)


def test_held_input_as_the_cli(uh60a):
    # the stabilator incidence is a model input the trim does not adjust: holding it at its
    # case value changes nothing, holding it elsewhere moves the trim exactly as `--hold` does
    free = rotorad.trim(uh60a, speed=100)
    same = rotorad.trim(uh60a, speed=100, hold={"i_TS1": 0.0})
    assert np.array_equal(same.unknowns, free.unknowns)
    t = rotorad.trim(uh60a, speed=100, hold={"i_TS1": -5.0})
    j = cli_json("trim", "uh60a", "--speed", 100, "--hold", "i_TS1=-5")
    assert t.converged and t.to_dict()["flight"]["hold"] == {"i_TS1": -5.0} == j["flight"]["hold"]
    assert t.attitude["pitch_deg"] == j["attitude"]["pitch_deg"] != free.attitude["pitch_deg"]


def test_sweep_continues_from_the_previous_point(uh60a):
    speeds = [60, 80, 100]
    points = rotorad.sweep(uh60a, speeds)
    assert [p.converged for p in points] == [True, True, True]
    # each point is the trim at its speed (the same as a trim started from the default guess)
    alone = rotorad.trim(uh60a, speed=80)
    assert np.allclose(points[1].unknowns, alone.unknowns, atol=1e-7)
    # continuation: the later points start close and need fewer evaluations than alone
    cold = rotorad.sweep(uh60a, speeds, continuation=False)
    assert sum(p.iterations for p in points) <= sum(p.iterations for p in cold)
    # a trim can start from another
    again = rotorad.trim(uh60a, speed=100, initial=points[-1])
    assert again.converged and again.iterations <= points[-1].iterations


def test_sweep_keeps_the_points_around_an_impossible_speed(uh60a):
    # the library's sweep: a speed whose flight condition is impossible is a point with its reason,
    # and the points before and after it are still computed (they used to be lost with an error)
    points = rotorad.sweep(uh60a, [60, -10, 80])
    assert [p.status for p in points] == ["converged", "no point", "converged"]
    assert "must be >= 0" in points[1].message
    assert points[1].to_dict()["flight"]["airspeed_kt"] == -10
    with pytest.raises(rotorad.OptionError) as e:
        rotorad.sweep(uh60a, [float("nan")])
    assert e.value.key == "speeds"


def test_periodic_equals_cli_periodic(uh60a):
    p = rotorad.periodic(uh60a, speed=100, harmonics=2)
    j = cli_json("periodic", "uh60a", "--speed", 100, "--harmonics", 2)
    assert p.harmonics == 2 and p.frame == "nonrotating"
    names = list(p.matrices)
    assert names[:5] == ["A0", "A1c", "A1s", "A2c", "A2s"]
    assert names == j["matrix_names"]
    for name, M in p.matrices.items():
        assert np.array_equal(M, np.array(j[name], dtype=float)), name
    mine = p.to_dict()
    for d in (mine, j):
        d.pop("wall_seconds")
    assert mine == j
    # the reconstruction at psi = 0 is the sum of the cosine harmonics
    at0 = p.at(0.0)
    m = p.matrices
    assert np.allclose(at0["A"], m["A0"] + m["A1c"] + m["A2c"], rtol=0, atol=1e-12 * np.max(np.abs(m["A0"])))


def test_floquet_multipliers_are_exponentials_of_the_exponents(uh60a):
    p = rotorad.periodic(uh60a, speed=100, harmonics=1, floquet=True)
    f = p.floquet
    assert f is not None
    mu = np.exp(f.exponents * f.period)
    assert np.allclose(mu, f.multipliers, rtol=1e-8, atol=1e-12)
    # the multipliers are the eigenvalues of the monodromy matrix
    ev = np.linalg.eigvals(f.monodromy)
    assert np.allclose(np.sort_complex(ev), np.sort_complex(f.multipliers), rtol=1e-7, atol=1e-10)
