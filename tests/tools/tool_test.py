"""Shared by the Python tests of tools/: the Python modules they need (exit 77, ctest's skip,
without them), the periship binary from the command line, and a temp folder for the runs,
removed at the end unless PERISHIP_KEEP_TEST_FILES is set.

usage inside a test file:  binary = tool_test.start(); ...; tool_test.main()
"""
import atexit
import importlib
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

SOURCE = Path(__file__).resolve().parents[2]
TOOLS = SOURCE / "tools"
CASES = SOURCE / "cases"
SKIP = 77  # SKIP_RETURN_CODE of these tests in tests/CMakeLists.txt
PYTHON = sys.executable


def start(*more_modules):
    """Checks the modules the tools need (and `more_modules`), puts tools/ on the path, returns
    the periship binary."""
    try:
        for name in ("h5py", "matplotlib", "numpy", "yaml", *more_modules):
            importlib.import_module(name)
    except ImportError as e:
        print(f"skipped: {e} (tools/install_deps.sh installs python3-h5py, -numpy, -matplotlib, -yaml and -pil)")
        sys.exit(SKIP)
    if len(sys.argv) < 2 or not Path(sys.argv[1]).is_file():
        sys.exit(f"usage: {sys.argv[0]} PERISHIP_BINARY")
    sys.path.insert(0, str(TOOLS))
    return Path(sys.argv.pop(1))


def main():
    unittest.main(verbosity=2)


_temp = None


def temp_dir():
    """This process's temp folder."""
    global _temp
    if _temp is None:
        _temp = Path(tempfile.mkdtemp(prefix="periship_tools_"))
        if not os.environ.get("PERISHIP_KEEP_TEST_FILES"):
            atexit.register(shutil.rmtree, _temp, True)
    return _temp


def periship(binary, *args):
    """Runs periship with one thread; fails the test with its stderr when it exits non-zero."""
    result = subprocess.run([str(binary), *map(str, args)], capture_output=True, text=True,
                            env={**os.environ, "OMP_NUM_THREADS": "1"})
    if result.returncode != 0:
        raise AssertionError(f"periship {' '.join(map(str, args))} exited {result.returncode}:\n{result.stderr}")
    return result.stdout


def run_case(binary, case, name, *sets):
    """`periship run CASE --out TEMP/NAME --set ...` on one thread; returns the folder."""
    out = temp_dir() / name
    options = [a for s in sets for a in ("--set", s)]
    periship(binary, "run", CASES / case, "--out", out, "--quiet", "--threads", "1", "--overwrite", *options)
    return out
