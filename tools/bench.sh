#!/usr/bin/env bash
# Every peer benchmark in one command: VisNav against OpenCV (and AprilTag 3) on the same inputs,
# in the same run, and the tables of BENCHMARKS.md rewritten with the results and the machine.
#
#   tools/bench.sh                  # every harness under tools/peer (5 minutes on 2 cores once built)
#   tools/bench.sh --only image,led # some of them (tools/bench.sh --list names them)
#   tools/bench.sh --dry-run        # print the tables, write nothing
#   tools/bench.sh --note 'shared with a CI run'   # said in the machine line
#
# Makes (once) and reuses a virtual environment with the peers pinned in
# tools/peer/requirements.txt, at target/peer-venv (VISNAV_PEER_VENV overrides), reinstalling
# when the pins change, then hands over to tools/peer/run_all.py (its docstring tells how the
# tables are replaced). Needs python3 with venv, cargo, and GNU time (/usr/bin/time) for the
# peak-memory table. Not run by CI: it takes too long.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
venv="${VISNAV_PEER_VENV:-$root/target/peer-venv}"
requirements="$root/tools/peer/requirements.txt"
if [ ! -x "$venv/bin/python" ]; then
    echo "bench.sh: making the virtual environment $venv" >&2
    python3 -m venv "$venv"
fi
if ! cmp -s "$requirements" "$venv/.visnav-requirements"; then
    echo "bench.sh: installing the pinned peers into $venv" >&2
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check -r "$requirements"
    cp "$requirements" "$venv/.visnav-requirements"
fi
cd "$root"
exec "$venv/bin/python" "$root/tools/peer/run_all.py" "$@"
