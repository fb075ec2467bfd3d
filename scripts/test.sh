#!/usr/bin/env bash
# Runs every test of the project and exits non-zero if any fails:
# formatting, clippy, the Rust tests, the bindgen check (once it exists),
# then builds the aerodynamic database (build/resources/aero.db), packages
# FoldingWing.fmu (which ships it) and Missile6Dof.fmu and runs the
# Python tests against them in .venv (tests/python/requirements.txt).
#
#   scripts/test.sh
set -uo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
cd "$REPO"

failed=()
passed=()

# step NAME COMMAND...: runs the command and records the outcome.
step() {
    local name=$1
    shift
    echo
    echo "==> $name: $*"
    if "$@"; then
        passed+=("$name")
        return 0
    fi
    echo "==> $name FAILED" >&2
    failed+=("$name")
    return 1
}

step "format" cargo fmt --all -- --check
step "clippy" cargo clippy --workspace --all-targets -- -D warnings
# The C API and co-simulation tests load the cdylibs (FoldingWing and
# Missile6Dof) that a plain build leaves in the target folder.
step "build the libraries (debug)" cargo build --workspace --lib
step "rust tests" cargo test --workspace
# The validations that are too slow in a debug build (every #[ignore]d test
# in the suite), optimized. Their versions with the aeroelastic model on
# (a million steps, 10,000 instance cycles: most of an hour) are left out
# here by pointing the tests at an empty resource folder; docs/robustness.md
# gives their commands. The quick versions run below, once the database is
# built.
step "slow validations (release)" env FOLDWING_RESOURCES="$REPO/build/no-resources" \
    cargo test --release --workspace -- --ignored
if [ -f fmu/bindgen/Cargo.toml ]; then
    step "bindgen check" cargo run --manifest-path fmu/bindgen/Cargo.toml -- --check
fi

fmu_ready=false
# One release build for both FMU libraries (FoldingWing and Missile6Dof).
if step "build the FMU libraries" cargo build --release --lib -p foldingwing -p missile6dof &&
    step "build the CLI (release)" cargo build --release --bin foldwing &&
    step "aerodynamic database" "$TARGET_DIR/release/foldwing" database --out build/resources/aero.db &&
    step "package the FMU" cargo run --quiet -p fmu -- "$TARGET_DIR/release/libfoldingwing.so" --out build/FoldingWing.fmu &&
    step "package the missile FMU" cargo run --quiet -p fmu -- --model missile6dof "$TARGET_DIR/release/libmissile6dof.so" --out build/Missile6Dof.fmu &&
    step "python environment" ensure_venv tests/python/requirements.txt; then
    fmu_ready=true
fi

# The hardening tests again with the out-of-plane aeroelastic model on (they
# find build/resources/aero.db; FOLDWING_REQUIRE_AERO makes its absence a
# failure instead of a skip), and the physics checks on the shipped
# database (the time domain against Pade, the frequency domain and the
# exact schedule; determinism with the model on; the modal reduction; the
# library's R^T V by parts), which the debug run above skips.
if $fmu_ready; then
    step "hardening with the aeroelastic model (release)" env FOLDWING_REQUIRE_AERO=1 \
        cargo test --release --test hostile_input --test threads --test memory --test long_runs --test allocations
    step "physics on the shipped database (release)" env FOLDWING_REQUIRE_AERO=1 \
        cargo test --release --test fmu_timedomain --test determinism --test modal_reduction
    step "library tests on the shipped database (release)" env FOLDWING_REQUIRE_AERO=1 \
        cargo test --release --lib rows_times_v_by_parts
fi

echo
echo "==> passed: ${passed[*]:-none}"
if [ ${#failed[@]} -gt 0 ]; then
    echo "==> failed so far: ${failed[*]}" >&2
fi

if $fmu_ready; then
    echo
    echo "==> python tests: pytest tests/python"
    "$VENV/bin/python" -m pytest tests/python -rfE
    status=$?
    if [ $status -eq 5 ]; then
        echo "==> python tests FAILED: pytest collected no tests" >&2
        failed+=("python tests")
    elif [ $status -ne 0 ]; then
        failed+=("python tests")
    fi
else
    echo "==> python tests not run: the FMU could not be built and packaged" >&2
    failed+=("python tests")
fi

if [ ${#failed[@]} -gt 0 ]; then
    echo "==> test.sh FAILED: ${failed[*]}" >&2
    exit 1
fi
