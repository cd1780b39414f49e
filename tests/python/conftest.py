"""Shared inputs of the binding's tests: the phantom and its left-cheek outline, planner-cli, and a
folder for its outputs (CTest sets PLANNER_CLI, PLANNER_SOURCE_DIR and PLANNER_TEST_OUT)."""
import json
import os
import subprocess
from pathlib import Path

import pytest

import surgery_planner as sp

SOURCE = Path(os.environ.get("PLANNER_SOURCE_DIR", Path(__file__).resolve().parents[2]))
PHANTOM = SOURCE / "resources/models/phantom-head.ply"
CHEEK = SOURCE / "resources/models/phantom-left-cheek.mrk.json"


@pytest.fixture(scope="session")
def out_dir(tmp_path_factory):
    given = os.environ.get("PLANNER_TEST_OUT")
    return Path(given) if given else tmp_path_factory.mktemp("python-binding")


@pytest.fixture(scope="session")
def phantom():
    """(V, F, markers) of the phantom as planner-cli --units mm reads it."""
    V, F = sp.load_model(PHANTOM, units="mm")
    return V, F, sp.load_markers(CHEEK)


@pytest.fixture(scope="session")
def array_run(phantom):
    """The binding's 10 cm³ run on the phantom's left cheek, markers as an array (shared: ~0.3 s each)."""
    V, F, markers = phantom
    return sp.fat_grafting(V, F, markers, 10)


def run_cli(*args):
    """planner-cli's exit code, stdout and stderr."""
    cli = os.environ.get("PLANNER_CLI")
    if not cli:
        pytest.skip("PLANNER_CLI is not set (CTest sets it)")
    done = subprocess.run([cli, *map(str, args)], capture_output=True, text=True, timeout=120)
    return done.returncode, done.stdout, done.stderr


def cli_error(*args):
    """The message planner-cli refuses a fat-grafting run with (its last stderr line, without the prefix)."""
    code, _, err = run_cli("run", "fat-grafting", "--model", PHANTOM, "--units", "mm", *args)
    assert code != 0, err
    line = [l for l in err.splitlines() if l.startswith("planner-cli: ")][-1]
    return line[len("planner-cli: "):]


@pytest.fixture(scope="session")
def cli_report(out_dir):
    """report.json of planner-cli's 10 cm³ run on the phantom's left cheek."""
    folder = out_dir / "cli-phantom"
    code, _, err = run_cli("run", "fat-grafting", "--model", PHANTOM, "--units", "mm", "--markers", CHEEK,
                           "--volume-cm3", "10", "--out", folder)
    assert code == 0, err
    return json.loads((folder / "report.json").read_text()), folder
