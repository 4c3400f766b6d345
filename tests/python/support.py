"""What the Python tests share: the module, the program to compare with, temporary folders."""
import json
import os
import subprocess
import tempfile

import hisnet  # noqa: F401  (PYTHONPATH=build/python, set by ctest)

HISNET_BIN = os.environ.get("HISNET_BIN", "hisnet")

# Element values of N17 `C | (R + I)` inside every range of docs/MODEL.md 4.1.
N17_VALUES = {"R": 1e8, "I": 1e5, "C": 2e-10}


def cli_json(*args):
    """Runs the program with --json and returns what it printed, parsed."""
    out = subprocess.run([HISNET_BIN, *args, "--json"], check=True, capture_output=True,
                         text=True)
    return json.loads(out.stdout)


def set_text(values):
    """--set NAME=VALUE,... with every value written so that it reads back to the same double."""
    return ",".join(f"{k}={v!r}" for k, v in values.items())


def temporary_folder():
    return tempfile.TemporaryDirectory(prefix="hisnet_python_test_")
