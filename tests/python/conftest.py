"""Shared by the armcap module's tests: the repository's files and the armcap program beside the
module, whose --json output every analysis is compared with."""

import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
ROBOTS = ROOT / "robots"
TASKS = ROBOTS / "tasks"


def program():
    """The armcap program of the same build (ARMCAP_CLI, else build/armcap)."""
    return os.environ.get("ARMCAP_CLI", str(ROOT / "build" / "armcap"))


def run_program(*args, cwd=ROOT):
    """Runs `armcap ARGS` (no --json: a sweep's lines are JSON already); returns its exit code."""
    return subprocess.run([program(), *map(str, args)], cwd=cwd, capture_output=True,
                          check=False).returncode


def run_cli(*args, cwd=ROOT):
    """Runs `armcap --json ARGS` and returns (exit code, the JSON document it printed)."""
    done = subprocess.run([program(), "--json", *map(str, args)], cwd=cwd, capture_output=True,
                          text=True, check=False)
    return done.returncode, json.loads(done.stdout) if done.stdout.strip() else None


def cli_json(*args, cwd=ROOT):
    """The document of a run that must succeed."""
    code, doc = run_cli(*args, cwd=cwd)
    assert code == 0, doc
    return doc


@pytest.fixture(autouse=True)
def in_the_repository(monkeypatch):
    """Paths as the program's examples give them, relative to the repository."""
    monkeypatch.chdir(ROOT)


@pytest.fixture(scope="session")
def armcap():
    import armcap as module
    return module


@pytest.fixture(scope="session")
def sainsmart(armcap):
    return armcap.load_robot(str(ROBOTS / "sainsmart_s5.json"))


@pytest.fixture(scope="session")
def so101(armcap):
    return armcap.load_robot(str(ROBOTS / "so101.json"))
