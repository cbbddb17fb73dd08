"""Shared fixtures: the repository's paths, the real data beside the checkout, and the
`visnav` command line whose results the bindings must equal."""

import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]
REALDATA = ROOT.parent / "shared" / "realdata"


def _visnav_binary():
    """The `visnav` program: $VISNAV_BIN, else the release build, else the debug build."""
    env = os.environ.get("VISNAV_BIN")
    if env:
        return Path(env)
    target = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    for profile in ("release", "debug"):
        exe = target / profile / "visnav"
        if exe.is_file():
            return exe
    return None


@pytest.fixture(scope="session")
def realdata():
    if not REALDATA.is_dir():
        pytest.fail(f"{REALDATA} is missing: the tests read real data from ../shared/realdata")
    return REALDATA


@pytest.fixture(scope="session")
def cli():
    """Runs `visnav ARGS...` and returns its stdout; fails the test with stderr otherwise."""
    exe = _visnav_binary()
    if exe is None or not exe.is_file():
        pytest.fail("the visnav binary is needed to compare with the CLI: build it with "
                    "`cargo build --release -p visnav` or set VISNAV_BIN")

    def run(*args, ok=True):
        out = subprocess.run([str(exe), *map(str, args)], capture_output=True, text=True,
                             timeout=600)
        if ok and out.returncode != 0:
            pytest.fail(f"visnav {' '.join(map(str, args))} failed:\n{out.stderr}")
        return out

    return run


def json_lines(text):
    """Every JSON object of a stream of pretty-printed or one-per-line objects."""
    dec = json.JSONDecoder()
    out, i = [], 0
    text = text.strip()
    while i < len(text):
        obj, i = dec.raw_decode(text, i)
        out.append(obj)
        while i < len(text) and text[i].isspace():
            i += 1
    return out
