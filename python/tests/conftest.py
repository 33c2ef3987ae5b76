"""What the module's tests share: the built `uavbench` program and reading its outputs.

ctest runs these (python.pytest) with PYTHONPATH=build/python and
UAVBENCH_CLI=build/uavbench, so that the CLI they compare against is the
build's own.
"""

import csv
import json
import os
import subprocess

import pytest


def cli_program():
    program = os.environ.get("UAVBENCH_CLI")
    if not program:
        pytest.fail("UAVBENCH_CLI is not set: run the tests through ctest (python.pytest), or set it to build/uavbench")
    return program


class Cli:
    """Runs `uavbench ARGS...` as a user would."""

    def run(self, *arguments, check=True):
        done = subprocess.run([cli_program(), *map(str, arguments)], capture_output=True, text=True, stdin=subprocess.DEVNULL)
        if check and done.returncode not in (0, 4):
            raise AssertionError(f"uavbench {' '.join(map(str, arguments))} exited {done.returncode}: {done.stderr}")
        return done

    def json(self, *arguments):
        """The one JSON line a command prints on stdout."""
        return json.loads(self.run(*arguments).stdout)

    def error(self, *arguments):
        """The one-line message of a refused command, without the "uavbench: error: " prefix."""
        done = self.run(*arguments, check=False)
        assert done.returncode == 2, f"expected exit 2, got {done.returncode}: {done.stderr}"
        line = done.stderr.strip().splitlines()[-1]
        prefix = "uavbench: error: "
        assert line.startswith(prefix), line
        return line[len(prefix):]


@pytest.fixture(scope="session")
def cli():
    return Cli()


def read_csv_rows(file):
    """Rows of a CSV as dicts of floats (the CLI writes max_digits10 digits: they round-trip)."""
    with open(file, newline="") as handle:
        return [{key: float(value) for key, value in row.items()} for row in csv.DictReader(handle)]


def read_json(file):
    with open(file) as handle:
        return json.load(handle)
