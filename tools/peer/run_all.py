#!/usr/bin/env python3
"""Runs every peer harness in this folder and rewrites its table in BENCHMARKS.md.

Run through `tools/bench.sh`, which makes the virtual environment with the pinned peers
(tools/peer/requirements.txt) and starts this script with its interpreter:

    tools/bench.sh [--only image,geom] [--dry-run] [--note TEXT] [--list]

Each section of BENCHMARKS.md that a harness fills sits between two markers,
`<!-- bench:KEY -->` and `<!-- /bench:KEY -->`, on lines of their own; only what is between
them is replaced, so the prose around them stays as written. The `machine` block at the top
says where and when the last run was made. A harness that fails (non-zero exit, or no markdown
table on its stdout) leaves its old table in place; the others still run, and this script exits
1 at the end. Tables are written as each harness finishes, so an interrupted run keeps what it
had measured.
"""
import argparse
import datetime
import os
import platform
import re
import stat
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
BENCHMARKS = os.path.join(ROOT, "BENCHMARKS.md")
MACHINE = "machine"


@dataclass
class Harness:
    """One table: `script` and `args` under tools/peer, after `prepare` (commands that write its
    inputs; `{dir}` in `args` and in `env`'s values is a fresh temporary directory, removed
    afterwards, and `env` is added to the environment of both)."""
    key: str
    script: str
    args: list = field(default_factory=list)
    prepare: list = field(default_factory=list)
    env: dict = field(default_factory=dict)

    def command(self, directory):
        return [sys.executable, os.path.join(HERE, self.script)] + [
            a.format(dir=directory) for a in self.args]

    def shown(self):
        """How the README of a table names the command that made it."""
        pre = "; ".join(" ".join(f"{k}=DIR" for k in self.env) + " " + " ".join(p)
                        for p in self.prepare)
        shown = list(self.args)
        if "--keep" in shown:  # where the inputs go: a temporary directory, not worth showing
            i = shown.index("--keep")
            del shown[i:i + 2]
        args = " ".join(a.replace("{dir}", "DIR") for a in shown)
        run = f"python3 tools/peer/{self.script}" + (f" {args}" if args else "")
        return f"`{pre.strip()}`, then `{run}`" if pre else f"`{run}`"


CARGO_RELEASE_TEST = ["cargo", "test", "-q", "--release", "-p", "visnav-detect", "--test"]
HARNESSES = [
    Harness("geom", "peer_geom.py"),
    Harness("calib", "peer_calib.py"),
    Harness("image", "peer_image.py", ["--keep", "{dir}"]),
    Harness("led", "peer_led.py", ["--keep", "{dir}"]),
    Harness("fiducial-sim", "peer_fiducial.py", ["--sim", "{dir}", "--markdown"],
            prepare=[CARGO_RELEASE_TEST + ["fiducial_sim", "dump"]],
            env={"VISNAV_FIDUCIAL_DUMP": "{dir}"}),
    Harness("fiducial", "peer_fiducial.py", ["--visnav", "--apriltag", "--markdown"]),
    Harness("steep", "peer_steep.py", ["--sweep", "{dir}", "--markdown"],
            prepare=[CARGO_RELEASE_TEST + ["fiducial_steep", "dump"]],
            env={"VISNAV_STEEP_DUMP": "{dir}"}),
    Harness("pnp", "peer_pnp.py"),
    Harness("sgm", "peer_sgm.py"),
    Harness("track", "peer_track.py", ["--keep", "{dir}"]),
    Harness("memory", "peer_memory.py", ["--keep", "{dir}"]),
]


class MarkerError(ValueError):
    """BENCHMARKS.md lacks a block's markers, or has them twice or out of order."""


def markers(key):
    return f"<!-- bench:{key} -->", f"<!-- /bench:{key} -->"


def find_block(text, key):
    """(start, end) of the text strictly between the two marker lines of `key`."""
    begin, end = markers(key)
    spans = []
    for marker in (begin, end):
        found = [m for m in re.finditer(rf"^{re.escape(marker)}[ \t]*$", text, re.M)]
        if len(found) != 1:
            raise MarkerError(f"{marker} appears {len(found)} times in BENCHMARKS.md (want once, "
                              "on a line of its own)")
        spans.append(found[0])
    if spans[0].end() > spans[1].start():
        raise MarkerError(f"{end} comes before {begin}")
    return spans[0].end() + 1, spans[1].start()


def rewrite(text, key, body):
    """`text` with the block of `key` holding `body` (and nothing else); the rest unchanged."""
    start, stop = find_block(text, key)
    body = body.strip("\n")
    return text[:start] + (body + "\n" if body else "") + text[stop:]


def block(text, key):
    start, stop = find_block(text, key)
    return text[start:stop]


def table_of(stdout):
    """The harness's output, trimmed, if it holds a markdown table (a `|---` rule); else None."""
    out = stdout.strip("\n")
    if not re.search(r"^\|[ :]*-{3}", out, re.M):
        return None
    return out


def run_output(argv):
    try:
        return subprocess.run(argv, cwd=ROOT, capture_output=True, text=True,
                              check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return None


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def os_name():
    try:
        with open("/etc/os-release") as f:
            for line in f:
                if line.startswith("PRETTY_NAME="):
                    return f"{line.split('=', 1)[1].strip().strip(chr(34))}, Linux {platform.release()}"
    except OSError:
        pass
    return f"{platform.system()} {platform.release()}"


def versions():
    from importlib.metadata import PackageNotFoundError, version
    try:
        import cv2
        opencv = f"OpenCV {cv2.__version__}"
    except ImportError:
        opencv = "OpenCV missing"
    out = [f"Python {platform.python_version()}", opencv]
    for pkg in ("opencv-contrib-python-headless", "pupil-apriltags", "numpy"):
        try:
            out.append(f"{pkg} {version(pkg)}")
        except PackageNotFoundError:
            out.append(f"{pkg} missing")
    out.append(run_output(["rustc", "--version"]) or "rustc missing")
    return out


def load():
    try:
        return "%.2f" % os.getloadavg()[0]
    except OSError:
        return "unknown"


PARTIAL = "Partial runs since (`--only`):"


def machine_block(existing, started, load_start, ran, failed, note, partial):
    """The machine block after this run. A full run replaces it; a partial one (`--only`) keeps
    the last full run's lines and adds one of its own, so every table can be traced to the run
    and machine that wrote it (each table carries its date)."""
    now = datetime.datetime.now(datetime.timezone.utc)
    when = f"{started:%Y-%m-%d %H:%M}-{now:%H:%M} UTC"
    sections = ", ".join(ran) or "none"
    if failed:
        sections += f"; failed, old table kept: {', '.join(failed)}"
    machine = (f"{cpu_model()}, {os.cpu_count()} logical cores, {os_name()}; load average "
               f"{load_start} at the start, {load()} at the end" + (f" ({note})" if note else "")
               + "; " + ", ".join(versions()) + ".")
    if not partial:
        return f"Last full run of `tools/bench.sh`: {when}, sections {sections}.\n\nMachine: {machine}"
    lines = existing.strip("\n").splitlines()
    if PARTIAL not in lines:
        lines += ([""] if lines else []) + [PARTIAL, ""]
    lines.append(f"- {when}, sections {sections}. Machine: {machine}")
    return "\n".join(lines)


def run_harness(h, log):
    """The harness's table, or None after reporting why not. Inputs in a fresh directory."""
    with tempfile.TemporaryDirectory(prefix=f"visnav-bench-{h.key}-") as d:
        env = dict(os.environ)
        env.update({k: v.format(dir=d) for k, v in h.env.items()})
        for step in h.prepare:
            p = subprocess.run(step, cwd=ROOT, env=env, capture_output=True, text=True)
            if p.returncode != 0:
                log(f"  {' '.join(step)} failed ({p.returncode}):\n{tail(p.stderr + p.stdout)}")
                return None
        p = subprocess.run(h.command(d), cwd=ROOT, env=env, capture_output=True, text=True)
        if p.stderr.strip():
            log(tail(p.stderr, 20))
        if p.returncode != 0:
            log(f"  {h.script} failed ({p.returncode})")
            return None
        table = table_of(p.stdout)
        if table is None:
            log(f"  {h.script} printed no markdown table:\n{tail(p.stdout)}")
        return table


def tail(text, n=12):
    lines = text.strip().splitlines()
    return "\n".join("    " + line for line in lines[-n:])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--only", help="comma-separated keys (see --list); default: every harness")
    ap.add_argument("--dry-run", action="store_true", help="print the tables, write nothing")
    ap.add_argument("--note", help="added to the machine line, e.g. 'shared with a CI run'")
    ap.add_argument("--list", action="store_true", help="the keys and their commands")
    ap.add_argument("--file", default=BENCHMARKS, help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    if a.list:
        for h in HARNESSES:
            print(f"{h.key:13} {h.shown()}")
        return 0
    chosen = HARNESSES
    if a.only:
        keys = [k.strip() for k in a.only.split(",") if k.strip()]
        known = {h.key for h in HARNESSES}
        unknown = [k for k in keys if k not in known]
        if unknown:
            sys.exit(f"run_all: unknown key(s) {', '.join(unknown)}; known: {', '.join(sorted(known))}")
        chosen = [h for h in HARNESSES if h.key in keys]
    text = read(a.file)
    try:
        for key in [MACHINE] + [h.key for h in chosen]:
            find_block(text, key)
    except MarkerError as e:
        sys.exit(f"run_all: {e}")

    def log(msg):
        print(msg, file=sys.stderr, flush=True)

    started = datetime.datetime.now(datetime.timezone.utc)
    load_start = load()
    ran, failed = [], []
    for i, h in enumerate(chosen, 1):
        log(f"[{i}/{len(chosen)}] {h.key}: {h.shown()}")
        t0 = time.monotonic()
        table = run_harness(h, log)
        took = time.monotonic() - t0
        if table is None:
            failed.append(h.key)
            log(f"  FAILED after {took:.0f} s; the old table stays")
            continue
        ran.append(h.key)
        stamp = (f"_Written by `tools/bench.sh` on {datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d} "
                 f"({h.shown()}; machine at the top)._")
        body = f"{stamp}\n\n{table}"
        log(f"  ok, {took:.0f} s")
        if a.dry_run:
            print(f"<!-- bench:{h.key} -->\n{body}\n<!-- /bench:{h.key} -->\n")
            continue
        text = read(a.file)
        write_atomically(a.file, rewrite(text, h.key, body))
    machine = machine_block(block(read(a.file), MACHINE), started, load_start, ran, failed,
                            a.note, partial=bool(a.only))
    if a.dry_run:
        print(f"<!-- bench:{MACHINE} -->\n{machine}\n<!-- /bench:{MACHINE} -->")
    else:
        write_atomically(a.file, rewrite(read(a.file), MACHINE, machine))
    if failed:
        log(f"run_all: failed: {', '.join(failed)} (their old tables are kept)")
        return 1
    return 0


def read(path):
    with open(path) as f:
        return f.read()


def write_atomically(path, text):
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(os.path.abspath(path)), prefix=".bench-")
    with os.fdopen(fd, "w") as f:
        f.write(text)
    os.chmod(tmp, stat.S_IMODE(os.stat(path).st_mode))
    os.replace(tmp, path)


if __name__ == "__main__":
    sys.exit(main())
