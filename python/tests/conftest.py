"""Shared by the Python tests: the source tree, the command-line tool, and runs of it to compare with."""
import csv
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("GROUNDHOG_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
BINARY = os.environ.get("GROUNDHOG_BINARY", "groundhog")
OFFICE = SOURCE / "scenarios" / "office_week.yaml"
# A short run: two weekdays, no pictures.
SHORT = {"run.days": 2, "pictures.vmaps": "none", "pictures.learning_curve": False}


def cli_run(out, scenario=OFFICE, seed=3, overrides=SHORT):
    """`groundhog run` into `out`, as a user runs it; the folder."""
    command = [BINARY, "run", str(scenario), "--quiet", "--seed", str(seed), "--out", str(out)]
    for key, value in overrides.items():
        text = "true" if value is True else "false" if value is False else str(value)
        command += ["--set", f"{key}={text}"]
    subprocess.run(command, check=True)
    return pathlib.Path(out)


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="session")
def office_cli(tmp_path_factory):
    """The office week's first two weekdays, seed 3, as the command-line tool writes them."""
    return cli_run(tmp_path_factory.mktemp("cli") / "office")
