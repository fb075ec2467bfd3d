#!/usr/bin/env bash
# Builds FoldingWing.fmu and runs the default deployment (no inputs, 0 to
# 0.3 s: the built-in charge fires at 4.2 ms and the wing opens).
#
#   scripts/deploy.sh        # -> build/FoldingWing.fmu, build/deploy.csv, build/deploy.png
#
# Needs cargo and, unless the foldwing CLI has a `deploy` command, Python 3
# with pip (the packages go into .venv).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
cd "$REPO"

echo "==> building the FMU's shared library and the CLI (release)"
cargo build --release --lib --bin foldwing

echo "==> aerodynamic database build/resources/aero.db (a few minutes, docs/timedomain.md)"
"$TARGET_DIR/release/foldwing" database --out build/resources/aero.db

echo "==> packaging build/FoldingWing.fmu"
cargo run --release --quiet -p fmu -- "$TARGET_DIR/release/libfoldingwing.so" --out build/FoldingWing.fmu

echo "==> default deployment"
if help=$("$TARGET_DIR/release/foldwing" deploy --help 2>/dev/null); then
    if grep -q -- '--fmu' <<<"$help"; then
        "$TARGET_DIR/release/foldwing" deploy --fmu build/FoldingWing.fmu --out build/
    else
        "$TARGET_DIR/release/foldwing" deploy --out build/
    fi
else
    ensure_venv examples/requirements.txt
    "$VENV/bin/python" examples/deploy.py --fmu build/FoldingWing.fmu --out build/
fi
