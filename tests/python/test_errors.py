"""Bad input raises the library's errors as Python exceptions with the CLI's message, file, key
and reason; valid input that gives no result raises OperationFailed / TrimNotConverged."""
import pathlib

import pytest
import rotorad

from conftest import run_cli


def test_case_error_is_a_value_error_with_file_key_reason():
    assert issubclass(rotorad.CaseError, ValueError)
    assert issubclass(rotorad.OptionError, rotorad.CaseError)
    assert issubclass(rotorad.OperationFailed, RuntimeError)
    assert issubclass(rotorad.TrimNotConverged, rotorad.OperationFailed)


def test_bad_override_raises_with_the_cli_message():
    with pytest.raises(rotorad.CaseError) as e:
        rotorad.load_case("uh60a", {"rotor.omega": -3.0})
    assert e.value.file == "builtin:uh60a"
    assert e.value.key == "rotor.omega"
    assert e.value.reason
    assert str(e.value) == f"{e.value.file}: {e.value.key}: {e.value.reason}"
    # the CLI says the same, with exit status 2
    p = run_cli("info", "uh60a", "--set", "rotor.omega=-3.0", check=False)
    assert p.returncode == 2
    assert str(e.value) in p.stderr


def test_overrides_as_strings_or_dict_are_the_same():
    import numpy as np

    a = rotorad.trim(rotorad.load_case("uh60a", ["rotor.omega=26.0"]), speed=100)
    b = rotorad.trim(rotorad.load_case("uh60a", {"rotor.omega": 26.0}), speed=100)
    default = rotorad.trim(rotorad.load_case("uh60a"), speed=100)
    assert a.converged and b.converged
    assert np.array_equal(a.unknowns, b.unknowns)
    assert not np.array_equal(a.unknowns, default.unknowns)


def test_unknown_case_file(tmp_path):
    missing = tmp_path / "nowhere.toml"
    with pytest.raises(rotorad.CaseError) as e:
        rotorad.load_case(str(missing))
    assert str(missing) in str(e.value)


def test_bad_toml_names_the_file_and_key(tmp_path):
    text = rotorad_case_text("uh60a").replace("final_time = 8.0", "final_time = -8.0")
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(rotorad.CaseError) as e:
        rotorad.load_case(str(path))
    assert e.value.file == str(path)
    assert e.value.key == "integration.final_time"


def rotorad_case_text(name):
    return (pathlib.Path(__file__).resolve().parents[2] / "cases" / f"{name}.toml").read_text()


def test_unknown_keyword_is_an_option_error(uh60a):
    with pytest.raises(rotorad.OptionError) as e:
        rotorad.trim(uh60a, speed=100, sped=3)
    assert e.value.file == "options"
    assert e.value.key == "sped"


def test_bad_option_values(uh60a):
    with pytest.raises(rotorad.OptionError) as e:
        rotorad.trim(uh60a, speed="fast")
    assert e.value.key == "speed" and "expected a number" in e.value.reason
    with pytest.raises(rotorad.OptionError) as e:
        rotorad.linearize(uh60a, speed=100, reduce="body9")
    assert e.value.key == "reduce" and "body8" in e.value.reason
    with pytest.raises(rotorad.OptionError) as e:
        rotorad.trim(uh60a, speed=100, hold={"no_such_input": 1.0})
    assert e.value.key == "hold"


def test_trim_not_converged_carries_the_trim(uh60a):
    # a tolerance no solver can reach: the trim ends not converged, the linear model is refused
    t = rotorad.trim(uh60a, speed=100, tolerance=1e-30, max_iterations=20)
    assert not t.converged
    assert t.status != "converged"
    with pytest.raises(rotorad.TrimNotConverged) as e:
        rotorad.linearize(uh60a, speed=100, tolerance=1e-30, max_iterations=20)
    assert "no linear model" in str(e.value)
    assert isinstance(e.value.trim, rotorad.Trim)
    assert not e.value.trim.converged
    assert e.value.trim.to_dict()["converged"] is False


def test_bad_starting_point(uh60a):
    import numpy as np

    with pytest.raises(rotorad.OptionError) as e:
        rotorad.trim(uh60a, speed=100, initial=np.zeros(3))
    assert e.value.key == "initial" and "unknowns" in e.value.reason
    with pytest.raises(rotorad.OptionError) as e:
        rotorad.trim(uh60a, speed=100, initial="not a trim")
    assert e.value.key == "initial"


def test_an_operation_needs_a_case():
    with pytest.raises(TypeError):
        rotorad.trim("uh60a", speed=100)


def test_bare_instances_are_refused_not_a_crash(uh60a):
    # Case.__new__(Case) made an instance with no value: its first use killed the interpreter
    for cls in (rotorad.Case, rotorad.Trim, rotorad.LinearModel, rotorad.PeriodicModel, rotorad.Sensitivity):
        with pytest.raises(TypeError) as e:
            cls.__new__(cls)
        assert "made by rotorad's functions" in str(e.value)
    # the module still makes its own instances
    assert rotorad.trim(uh60a, speed=100).converged


def test_argument_conversion_errors_name_the_argument(uh60a):
    # "Unable to cast Python instance to C++ type", naming nothing, for integers beyond a C int
    with pytest.raises(rotorad.OptionError) as e:
        rotorad.trim(uh60a, speed=100, max_iterations=2**70)
    assert e.value.key == "max_iterations" and "integer" in e.value.reason
    with pytest.raises(rotorad.OptionError) as e:
        rotorad.periodic(uh60a, speed=100, points=10**12)
    assert e.value.key == "points"
    # None is not the default: speed=None was a hover
    with pytest.raises(rotorad.OptionError) as e:
        rotorad.trim(uh60a, speed=None)
    assert e.value.key == "speed" and "None" in e.value.reason


def test_work_multipliers_have_bounds_checked_before_the_work(uh60a):
    # periodic(points=10**8) and sweep(range(0, 10**9)) ran past any sensible time or memory
    with pytest.raises(rotorad.OptionError) as e:
        rotorad.periodic(uh60a, speed=100, points=100000)
    assert e.value.key == "points" and "3600" in e.value.reason
    with pytest.raises(rotorad.OptionError) as e:
        rotorad.periodic(uh60a, speed=100, floquet=True, floquet_steps=1000000000)
    assert e.value.key == "floquet_steps"
    with pytest.raises(rotorad.OptionError) as e:
        rotorad.sweep(uh60a, range(0, 10**9))
    assert e.value.key == "speeds" and "10000" in e.value.reason
    with pytest.raises(rotorad.CaseError) as e:
        rotorad.load_case("uh60a", {"trim.azimuth_points": 100000000})
    assert e.value.key == "trim.azimuth_points"
