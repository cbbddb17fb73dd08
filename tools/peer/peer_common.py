"""Timing and path helpers shared by the peer harnesses in this folder (imported by each script; Python
puts a script's own folder on the import path)."""
import os
import time


def best_ns(fn, repeats, calls):
    """Best time per call over `repeats` rounds of `calls` calls, nanoseconds."""
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter_ns()
        for _ in range(calls):
            fn()
        best = min(best, (time.perf_counter_ns() - t0) / calls)
    return best


def median_ns(fn, budget_s, min_repeats, warmup):
    """Median time of single calls, sampled for at least `budget_s` and `min_repeats` calls
    after `warmup` calls, nanoseconds."""
    for _ in range(warmup):
        fn()
    samples = []
    start = time.perf_counter()
    while (time.perf_counter() - start < budget_s or len(samples) < min_repeats) \
            and len(samples) < 100000:
        t = time.perf_counter_ns()
        fn()
        samples.append(time.perf_counter_ns() - t)
    samples.sort()
    return samples[len(samples) // 2]


def fmt_ns(ns):
    """`12.3 us` from 1 us up, `850 ns` below."""
    return f"{ns / 1000:.1f} us" if ns >= 1000 else f"{ns:.0f} ns"


def fmt_us(ns):
    """Always in microseconds: `0.9 µs`."""
    return f"{ns / 1000:.1f} µs"


def target_dir(root):
    """Cargo's target directory for a cargo run in `root`: $CARGO_TARGET_DIR when set (a
    relative one is relative to `root`, where the harnesses run cargo), else `root/target`."""
    return os.path.join(root, os.environ.get("CARGO_TARGET_DIR") or "target")
