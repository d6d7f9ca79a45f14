import os
import pathlib
import subprocess
import sys

import pytest

SOURCE = pathlib.Path(os.environ.get("MMBENCH_SOURCE_DIR",
                                     pathlib.Path(__file__).resolve().parents[2]))
LOW = str(SOURCE / "scenarios/paper/low_dynamic.yaml")
sys.path[:0] = [str(pathlib.Path(__file__).parent), str(SOURCE / "examples/python")]


@pytest.fixture(scope="session")
def mmbench_binary():
    path = os.environ.get("MMBENCH_BINARY")
    if not path or not os.path.exists(path):
        pytest.skip("MMBENCH_BINARY not set (ctest sets it)")
    return path


def cli(binary, *args):
    """Runs the mmbench executable; returns (exit code, stderr)."""
    r = subprocess.run([binary, *map(str, args)], capture_output=True, text=True)
    return r.returncode, r.stderr


def fresh_python(code):
    """Runs `code` in a new interpreter, no Python controller registered (their sections are part
    of every scenario's hash); returns its stdout."""
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r.stdout
