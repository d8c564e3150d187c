"""Shared fixtures of the Python module's tests: the module from build/python (PYTHONPATH), the
command-line binary to compare with (ROTORAD_CLI, default build/rotorad), and the UH-60A case
and models that several tests use (computed once per session)."""
import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("ROTORAD_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
CLI = os.environ.get("ROTORAD_CLI", str(SOURCE_DIR / "build" / "rotorad"))

import rotorad  # noqa: E402  (after the paths, for the message below)


def run_cli(*args, check=True):
    """Runs `rotorad ARGS` and returns the completed process (text)."""
    p = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"rotorad {' '.join(map(str, args))} exited {p.returncode}: {p.stderr}")
    return p


def cli_json(*args):
    return json.loads(run_cli(*args, "--json").stdout)


@pytest.fixture(scope="session")
def uh60a():
    return rotorad.load_case("uh60a")


@pytest.fixture(scope="session")
def full_model(uh60a):
    """The full averaged nonrotating linear model at 100 kt (controls as inputs)."""
    return rotorad.linearize(uh60a, speed=100)


@pytest.fixture(scope="session")
def body8(uh60a):
    return rotorad.linearize(uh60a, speed=100, reduce="body8")
