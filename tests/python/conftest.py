"""Shared fixtures of the Python module's tests: the CLI beside the module, small plans made once."""
import json
import os
import subprocess

import pytest

import cmdp

CLI = os.environ.get("CMDP_CLI", "cmdp")
SMALL = dict(samples=500, samples_per_action=4)  # a composite plan in about a second


def run_cli(*args, check=True):
    """Runs the cmdp CLI; its stdout parsed as JSON when --json is among the arguments."""
    r = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"cmdp {' '.join(map(str, args))} exited {r.returncode}: {r.stderr}")
    return json.loads(r.stdout) if "--json" in args and r.returncode == 0 else r


@pytest.fixture(scope="session")
def scene():
    return cmdp.Scene("peg_in_hole")


@pytest.fixture(scope="session")
def composite(scene):
    return cmdp.plan(scene, "composite", **SMALL)


@pytest.fixture(scope="session")
def composite_file(tmp_path_factory, composite):
    path = tmp_path_factory.mktemp("plans") / "composite.h5"
    composite.save(str(path))
    return path
