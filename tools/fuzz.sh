#!/usr/bin/env bash
# Coverage-guided fuzzing on stable Rust: builds the AFL++ harness in fuzz/ (cargo-afl) and runs
# each visnav-fuzz target for a bounded time from its committed corpus
# (crates/visnav-fuzz/corpus/<target>/). Fails if any target found a crash, and prints the
# crashing inputs (hex) so they can be committed under crates/visnav-fuzz/regressions/.
#
# Usage: tools/fuzz.sh [SECONDS_PER_TARGET [TARGET...]]   (default 40 s, every target)
# The same bodies run over the corpus in `cargo test -p visnav-fuzz`, without AFL.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
seconds=${1:-40}
shift || true
if [ "$#" -gt 0 ]; then
    targets=("$@")
else
    targets=()
    for d in crates/visnav-fuzz/corpus/*/; do targets+=("$(basename "$d")"); done
fi

# cargo-afl builds AFL++ from the source it bundles (needs only make and a C compiler).
if ! command -v cargo-afl >/dev/null 2>&1; then
    cargo install cargo-afl --version 0.18.2 --locked
fi
# AFL's runtime is built once per rustc; "already built" is not an error.
if ! log=$(cargo afl config --build 2>&1); then
    if ! grep -q "already built" <<<"$log"; then
        echo "$log" >&2
        exit 1
    fi
fi

export CARGO_TARGET_DIR=${VISNAV_FUZZ_TARGET_DIR:-$root/fuzz/target}
(cd fuzz && cargo afl build --release --locked)
bin=$CARGO_TARGET_DIR/release/visnav-fuzz-afl

# A CI machine: no CPU-frequency governor to check, no free core to bind, crashes not sent to
# a core-dump handler the way AFL wants, no terminal.
export AFL_SKIP_CPUFREQ=1 AFL_NO_AFFINITY=1 AFL_I_DONT_CARE_ABOUT_MISSING_CRASHES=1 AFL_NO_UI=1

mkdir -p "$root/fuzz/out"
status=0
printf '%-12s %12s %10s %8s %8s\n' target executions "execs/s" paths crashes
for t in "${targets[@]}"; do
    out=$root/fuzz/out/$t
    rm -rf "$out"
    # -V: stop after that many seconds; -t 1000+: an input over 1 s is a hang, not a crash,
    # and is skipped.
    # timeout: a bound on the bound, should afl-fuzz itself stall.
    if ! timeout $((seconds + 180)) cargo afl fuzz -V "$seconds" -t 1000+ \
        -i "crates/visnav-fuzz/corpus/$t" -o "$out" -- "$bin" "$t" >"$out.log" 2>&1; then
        echo "fuzz: afl-fuzz failed on $t:" >&2
        tail -30 "$out.log" >&2
        status=1
        continue
    fi
    stats=$out/default/fuzzer_stats
    field() { awk -F' *: *' -v k="$1" '$1 == k { print $2 }' "$stats"; }
    crashes=$(field saved_crashes)
    printf '%-12s %12s %10s %8s %8s\n' "$t" "$(field execs_done)" "$(field execs_per_sec)" \
        "$(field corpus_count)" "$crashes"
    if [ "${crashes:-0}" != 0 ]; then
        status=1
        for f in "$out"/default/crashes/id:*; do
            echo "crash in $t: $f" >&2
            head -c 640 "$f" | od -An -tx1 -v >&2
        done
    fi
done
exit $status
