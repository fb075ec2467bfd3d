#!/usr/bin/env bash
# Runs a full simulation of the FMU's binary under valgrind memcheck, driven
# by the native master examples/native_master.rs, and fails on any memcheck
# error or any definitely or indirectly lost block.
#
#   scripts/valgrind.sh                  # the debug build of libfoldingwing.so
#   scripts/valgrind.sh build/FoldingWing.fmu 0.3
#   scripts/valgrind.sh --aero [STOP] [TOLERANCE] [MODES]
#
# --aero: with the out-of-plane aeroelastic model on. An unzipped FMU is
# laid out in build/valgrind-fmu from the release library (a debug build's
# 279 x 279 exponentials would take hours under valgrind) and
# build/resources/aero.db (scripts/deploy.sh, or `foldwing database --out
# build/resources/aero.db`), and run to STOP (default 0.3 s) with
# aeroelastic.schedule_tolerance = TOLERANCE (default 0.01, the FMU's before 0.03; each
# exponential takes a second or more under valgrind, and at the coarsest,
# 0.1, the run restored from an FMU state does not end where the first
# does: native_master then fails). MODES (`m` or `m+f`) sets
# aeroelastic.modes and aeroelastic.folded_modes (the modal reduction). A
# STOP past about 0.75 s also covers the switch to the modal step (500
# steps after the locks) and the held-input fast path after it.
#
# The report goes to the terminal and to build/valgrind.log.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

if ! command -v valgrind >/dev/null; then
    echo "valgrind is not installed (apt-get install valgrind)" >&2
    exit 2
fi
mkdir -p build
if [ "${1:-}" = "--aero" ]; then
    stop=${2:-0.3}
    tolerance=${3:-0.01}
    modes=${4:-0}
    if [ ! -f build/resources/aero.db ]; then
        echo "build/resources/aero.db is missing: cargo run --release -- database --out build/resources/aero.db" >&2
        exit 2
    fi
    cargo build --release --lib --example native_master
    fmu=build/valgrind-fmu
    rm -rf "$fmu"
    mkdir -p "$fmu/binaries/linux64" "$fmu/resources"
    cp modelDescription/modelDescription.xml "$fmu/"
    cp target/release/libfoldingwing.so "$fmu/binaries/linux64/FoldingWing.so"
    ln -s "$PWD/build/resources/aero.db" "$fmu/resources/aero.db"
    master=(target/release/examples/native_master "$fmu" "$stop" "$tolerance" "$modes")
else
    fmu=${1:-target/debug/libfoldingwing.so}
    stop=${2:-0.3}
    cargo build --lib --example native_master
    master=(target/debug/examples/native_master "$fmu" "$stop")
fi
# --errors-for-leak-kinds: a definite or indirect leak counts as an error;
# "still reachable" blocks (the Rust runtime's own, freed by the OS at exit)
# and "possibly lost" ones are listed but do not fail the run.
set +e
valgrind --tool=memcheck \
    --leak-check=full \
    --show-leak-kinds=definite,indirect,possible \
    --errors-for-leak-kinds=definite,indirect \
    --track-origins=yes \
    --error-exitcode=99 \
    --log-file=build/valgrind.log \
    "${master[@]}"
status=$?
set -e
grep -E "ERROR SUMMARY|definitely lost|indirectly lost|possibly lost|still reachable|in use at exit|total heap usage" build/valgrind.log
if [ $status -eq 0 ]; then
    echo "valgrind: no memcheck errors, no definite or indirect leaks (build/valgrind.log)"
else
    echo "valgrind: FAILED with status $status (build/valgrind.log)" >&2
fi
exit $status
