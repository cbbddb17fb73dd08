#!/usr/bin/env bash
# The layering rule of ../shared/DESIGN.md, checked the way rerun checks its crate graph:
# algorithm crates never depend on a transport, an async runtime, a GUI or a device crate,
# and visnav crates only depend on crates below them in DESIGN.md's table.
set -euo pipefail
cd "$(dirname "$0")/.."

forbidden='^(zenoh|tokio|async-std|smol|serialport|v4l|rerun|mcap|eframe|egui|winit|wgpu|mavlink)$'
algorithm_crates=(visnav-geom visnav-image visnav-detect visnav-pose visnav-calib visnav-track visnav-terrain visnav-control visnav-sim)

# What each visnav crate may depend on (DESIGN.md's crate table).
declare -A allowed=(
    [visnav-geom]=""
    [visnav-image]=""
    [visnav-detect]="visnav-geom visnav-image"
    [visnav-pose]="visnav-geom"
    [visnav-calib]="visnav-geom visnav-image visnav-detect visnav-pose"
    [visnav-track]="visnav-geom visnav-image"
    [visnav-terrain]="visnav-geom visnav-image"
    [visnav-control]="visnav-geom"
    [visnav-sim]="visnav-geom visnav-image"
    [visnav-io]="visnav-geom visnav-image"
    [visnav-bus]="visnav-geom visnav-io"
    # The fuzz bodies (crates/visnav-fuzz) call the readers and detectors; nothing depends on it.
    [visnav-fuzz]="visnav-image visnav-io visnav-bus visnav-sim visnav-detect"
    # The Python bindings (the `visnav` package) bind the library crates; nothing depends on them.
    [visnav-py]="visnav-geom visnav-image visnav-io visnav-sim visnav-detect visnav-pose visnav-calib visnav-track visnav-missions"
    [visnav-missions]="visnav-geom visnav-image visnav-io visnav-sim visnav-detect visnav-pose visnav-calib visnav-track visnav-terrain visnav-control visnav-bus"
)
# Crates that are libraries under the command line: never argument parsing, terminal progress
# or the program crate itself.
cli_only='^(clap|indicatif|visnav)$'
library_crates=(visnav-missions)

status=0
members=$(cargo metadata --no-deps --format-version 1 | python3 -c 'import json,sys; print(" ".join(p["name"] for p in json.load(sys.stdin)["packages"]))')
for crate in $members; do
    [ "$crate" = visnav ] && continue
    deps=$(cargo tree -p "$crate" -e normal --prefix none --format '{p}' | awk '{print $1}' | sort -u)
    direct=$(cargo tree -p "$crate" -e normal --depth 1 --prefix none --format '{p}' | awk '{print $1}' | sort -u)
    for dep in $direct; do
        [ "$dep" = "$crate" ] && continue
        if [[ "$dep" == visnav* ]]; then
            if [[ " ${allowed[$crate]-} " != *" $dep "* ]]; then
                echo "crate graph: $crate must not depend on $dep (DESIGN.md crate table)" >&2
                status=1
            fi
        fi
    done
    for alg in "${algorithm_crates[@]}"; do
        if [ "$crate" = "$alg" ]; then
            bad=$(printf '%s\n' $deps | grep -E "$forbidden" || true)
            if [ -n "$bad" ]; then
                echo "crate graph: algorithm crate $crate depends on $(echo $bad)" >&2
                status=1
            fi
        fi
    done
done
for lib in "${library_crates[@]}"; do
    deps=$(cargo tree -p "$lib" -e normal --prefix none --format '{p}' | awk '{print $1}' | sort -u)
    bad=$(printf '%s\n' $deps | grep -E "$cli_only" || true)
    if [ -n "$bad" ]; then
        echo "crate graph: $lib depends on $(echo $bad) (command-line crates stay in crates/visnav)" >&2
        status=1
    fi
done

# No mission uses another: a mission folder names no other mission's module.
missions_src=crates/visnav-missions/src
missions=$(find "$missions_src" -mindepth 1 -maxdepth 1 -type d ! -name common -printf '%f\n' | sort)
for m in $missions; do
    for other in $missions; do
        [ "$m" = "$other" ] && continue
        hits=$(grep -rnE "crate::${other}\b|visnav_missions::${other}\b|super::super::${other}\b" "$missions_src/$m" || true)
        if [ -n "$hits" ]; then
            echo "crate graph: mission $m uses mission $other:" >&2
            echo "$hits" >&2
            status=1
        fi
    done
done
# common/ serves the missions and uses none of them.
for m in $missions; do
    hits=$(grep -rnE "crate::${m}\b" "$missions_src/common" || true)
    if [ -n "$hits" ]; then
        echo "crate graph: common/ uses mission $m:" >&2
        echo "$hits" >&2
        status=1
    fi
done

[ $status -eq 0 ] && echo "crate graph ok: $members"
exit $status
