"""What the package's tests share: the repository's files and the command line to compare with.

The suite runs against the installed wheel (``cargo xtask test`` installs it into a venv of its
own), never the source folder beside it: run it with the venv's ``pytest`` (not ``python -m
pytest`` from ``python/``, which would put the folder on ``sys.path``); the first check below
refuses the folder."""

import json
import os
import pathlib
import subprocess

import pytest

import stereoflight

REPO = pathlib.Path(__file__).resolve().parents[2]
LOGS = REPO / "tests" / "logs"
VECTORS = REPO / "tests" / "vectors"


def pytest_sessionstart(session):
    here = pathlib.Path(stereoflight.__file__).resolve()
    if REPO / "python" in here.parents:
        raise pytest.UsageError(f"stereoflight was imported from the source folder ({here}), not the installed wheel")


def every_log():
    """Every flight log the repository keeps for its tests."""
    return sorted(p for p in LOGS.rglob("*") if p.suffix in (".ulg", ".csv"))


def vectors(name):
    with open(VECTORS / name, encoding="utf-8") as f:
        return json.load(f)["cases"]


@pytest.fixture(scope="session")
def cli():
    """The ``stereoflight`` binary: $STEREOFLIGHT_BIN, else the suite's build."""
    path = os.environ.get("STEREOFLIGHT_BIN") or str(REPO / "target" / "ci" / "stereoflight")
    if not os.path.exists(path):
        pytest.fail(f"the stereoflight binary is not at {path}: build it (cargo build --profile ci) or set STEREOFLIGHT_BIN")
    return path


def run_cli(cli, *args):
    done = subprocess.run([cli, *map(str, args)], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return done.stdout
